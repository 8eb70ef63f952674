// The Gaussian sums over one geodesic chart per cluster of source faces (see gaussian_sums.h).
//
// A cluster is a set of faces within fraction·r of its seed (source_clusters.h). One chart from
// the seed's barycenter, reaching r_max + reach, covers the ball B_r(m) of every member m (by the
// triangle inequality). The distance from member m to a face f' is then the chart distance between
// their barycenters, and the part of f' inside B_r(m) is f' ∩ disk(U_m, r) measured in the chart
// (exact circle/triangle clipping), scaled to f''s true area. On a developable surface the chart is
// an isometry and this equals one geodesic ball per face (tested); on curved surfaces the
// difference is O((reach / R_curvature)²) relative in the distances.

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "disk_clip.h"
#include "front_propagation.h"
#include "gaussian_sums.h"
#include "lq/normals/geodesic_chart.h"
#include "lq/util/parallel_tasks.h"
#include "source_clusters.h"

namespace lq {
namespace detail {

namespace {

// exp(x) for x <= 0, to about 1e-11 relative (far below what a filter weight needs), without
// libm (the inner loop calls it once per face pair): x = k ln2 + f with |f| <= ln2/2 (ln2 split in
// two for an exact reduction), exp(f) by its Taylor polynomial of degree 9, 2^k through the
// exponent bits. 0 below -700.
inline double exp_nonpositive(double x) {
  if (!(x > -700)) return 0.0;
  const long long k = static_cast<long long>(x * 1.4426950408889634 - 0.5);  // round(x / ln2)
  const double kd = static_cast<double>(k);
  const double f = (x - kd * 6.93147180369123816490e-01) - kd * 1.90821492927058770002e-10;
  const double f2 = f * f;
  // Even and odd halves of the polynomial, evaluated side by side (shorter dependency chain).
  const double even = 1 + f2 * (0.5 + f2 * (1.0 / 24 + f2 * (1.0 / 720 + f2 * (1.0 / 40320))));
  const double odd = 1 + f2 * (1.0 / 6 + f2 * (1.0 / 120 + f2 * (1.0 / 5040 + f2 * (1.0 / 362880))));
  const double p = even + f * odd;
  const unsigned long long bits = static_cast<unsigned long long>(k + 1023) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

constexpr double kTearRatio = 1.5;
// Below this many faces in an average ball (π r² / mean face area), charts do not pay: building a
// chart costs as much as the few exact balls of its members (measurements: docs/RESULTS.md).
constexpr double kMinBallFaces = 20;

// The faces of one chart, as flat arrays for the inner loop over members.
struct ChartArrays {
  std::vector<double> ux, uy, rho, area, nx, ny, nz;
  std::vector<double> corners;  // 6 per face: corner chart positions
  std::vector<char> unreliable;  // the chart is torn here, or the surface has a boundary here
  void clear() {
    for (auto* v : {&ux, &uy, &rho, &area, &nx, &ny, &nz, &corners}) v->clear();
    unreliable.clear();
  }
};

// A uniform grid over the chart (cells of about r/2), so that a member visits only the faces near
// its disk: faces are sorted by cell (counting sort, stable, so the order is deterministic).
struct ChartGrid {
  double x0 = 0, y0 = 0, inv_cell = 1;
  int nx = 1, ny = 1;
  std::vector<int> start, order, cell_of, fill;
  void build(const ChartArrays& a, double cell_size) {
    const int n = static_cast<int>(a.ux.size());
    double x1 = -front::kInf, y1 = -front::kInf;
    x0 = y0 = front::kInf;
    for (int i = 0; i < n; ++i) {
      x0 = std::min(x0, a.ux[i]);
      y0 = std::min(y0, a.uy[i]);
      x1 = std::max(x1, a.ux[i]);
      y1 = std::max(y1, a.uy[i]);
    }
    inv_cell = 1.0 / cell_size;
    // At most 256 cells a side: beyond that a cell is far smaller than a kernel anyway.
    nx = std::max(1, std::min(256, static_cast<int>((x1 - x0) * inv_cell) + 1));
    ny = std::max(1, std::min(256, static_cast<int>((y1 - y0) * inv_cell) + 1));
    start.assign(static_cast<size_t>(nx) * ny + 1, 0);
    cell_of.resize(n);
    for (int i = 0; i < n; ++i) {
      cell_of[i] = cell(a.ux[i], a.uy[i]);
      ++start[cell_of[i] + 1];
    }
    for (size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    fill.assign(start.begin(), start.end() - 1);
    order.resize(n);
    for (int i = 0; i < n; ++i) order[fill[cell_of[i]]++] = i;
  }
  int col(double x) const { return std::max(0, std::min(nx - 1, static_cast<int>((x - x0) * inv_cell))); }
  int row(double y) const { return std::max(0, std::min(ny - 1, static_cast<int>((y - y0) * inv_cell))); }
  int cell(double x, double y) const { return row(y) * nx + col(x); }
};

struct Worker {
  GeodesicChart chart;
  std::unique_ptr<GeodesicBall> ball;  // fallback for a member the chart missed (never expected)
  std::vector<int> where;              // local face -> index in ChartArrays, valid if stamped
  std::vector<unsigned> where_stamp;
  unsigned stamp = 0;
  long long exact_members = 0;  // members whose ball had to be computed exactly
  ChartArrays a;
  ChartGrid grid;
  explicit Worker(const GeodesicBallMesh& gm) : chart(gm), where(gm.num_faces()),
                                                where_stamp(gm.num_faces(), 0) {}
};

// Where a chart cannot stand in for geodesic balls: at a tear, where fronts that went around a
// thin part, a cone or a hole meet again and a face's corners come from different sides (its chart
// edges are far from its true edges); and at a boundary, where straight chart lines cut across
// holes and concave rims that geodesics go around. A chart edge more than 1.5 times longer or
// shorter than the true edge marks a tear (on developable surfaces the ratio is 1; the threshold
// trades accuracy for speed: a tighter one sends several times more faces to the exact path for a
// small gain in the angle difference, see docs/RESULTS.md).
bool unreliable_face(const GeodesicBallMesh::Data& d, const ChartFace& cf) {
  const front::FaceCold& C = d.cold[cf.local];
  if (C.nb[0] < 0 || C.nb[1] < 0 || C.nb[2] < 0) return true;
  const front::FaceHot& H = d.hot[cf.local];
  if (H.degenerate) return false;
  for (int k = 0; k < 3; ++k) {
    const int l = k == 2 ? 0 : k + 1;
    const double e = std::sqrt(front::sq(cf.u[l][0] - cf.u[k][0]) + front::sq(cf.u[l][1] - cf.u[k][1]));
    if (!(e <= kTearRatio * H.elen[k] && e * kTearRatio >= H.elen[k])) return true;
  }
  return false;
}

// Does the circle of radius² r2 around the origin cross an edge of the triangle p (no corner inside)?
bool disk_meets_an_edge(const double p[3][2], const double d2[3], double r2) {
  for (int k = 0; k < 3; ++k) {
    const int l = k == 2 ? 0 : k + 1;
    const double dx = p[l][0] - p[k][0], dy = p[l][1] - p[k][1];
    const double A = dx * dx + dy * dy, B = p[k][0] * dx + p[k][1] * dy;
    if (B < 0 && B > -A && d2[k] - B * B / A < r2) return true;
  }
  return false;
}


// Load the faces of one chart into the flat arrays of w (barycenter, radius around it, area,
// normal, corners, reliability) and stamp where each face went; returns the largest radius.
double load_chart(Worker& w, const GeodesicBallMesh::Data& d, const std::vector<ChartFace>& faces,
                  const std::vector<double>& n3) {
  if (++w.stamp == 0) {
    std::fill(w.where_stamp.begin(), w.where_stamp.end(), 0u);
    w.stamp = 1;
  }
  ChartArrays& a = w.a;
  a.clear();
  for (const ChartFace& cf : faces) {
    const double gx = (cf.u[0][0] + cf.u[1][0] + cf.u[2][0]) / 3.0;
    const double gy = (cf.u[0][1] + cf.u[1][1] + cf.u[2][1]) / 3.0;
    double rho = 0;
    for (int k = 0; k < 3; ++k)
      rho = std::max(rho, front::sq(cf.u[k][0] - gx) + front::sq(cf.u[k][1] - gy));
    rho = std::sqrt(rho);
    w.where[cf.local] = static_cast<int>(a.ux.size());
    w.where_stamp[cf.local] = w.stamp;
    a.ux.push_back(gx);
    a.uy.push_back(gy);
    a.rho.push_back(rho);
    a.area.push_back(d.hot[cf.local].degenerate ? 0.0 : d.cold[cf.local].area);
    const double* n = &n3[3 * static_cast<size_t>(cf.local)];
    a.nx.push_back(n[0]);
    a.ny.push_back(n[1]);
    a.nz.push_back(n[2]);
    for (int k = 0; k < 3; ++k) {
      a.corners.push_back(cf.u[k][0]);
      a.corners.push_back(cf.u[k][1]);
    }
    a.unreliable.push_back(unreliable_face(d, cf));
  }
  double rho_max = 0;
  for (double x : a.rho) rho_max = std::max(rho_max, x);
  return rho_max;
}

// The area of chart face i inside the disk of radius r around (cx, cy), at squared distance D2
// of its barycenter, scaled to the face's true area. False when the face does not count (outside
// the disk, or collapsed in the chart).
bool area_in_disk(const ChartArrays& a, int i, double cx, double cy, double r, double D2,
                  double& area) {
  const double rho = a.rho[i], r2 = r * r;
  area = a.area[i];
  if (rho <= r && D2 <= (r - rho) * (r - rho)) return true;  // the whole face is inside
  // Near the rim: clip the chart triangle by the disk, scale to the true area.
  const double* u = &a.corners[6 * static_cast<size_t>(i)];
  double p[3][2], d2[3];
  int n_in = 0;
  for (int k = 0; k < 3; ++k) {
    p[k][0] = u[2 * k] - cx;
    p[k][1] = u[2 * k + 1] - cy;
    d2[k] = p[k][0] * p[k][0] + p[k][1] * p[k][1];
    n_in += d2[k] <= r2;
  }
  // No corner inside: the disk reaches the face only if it crosses an edge or lies inside the
  // face (which needs an inradius >= r, so rho > r).
  if (n_in == 0 && rho <= r && !disk_meets_an_edge(p, d2, r2)) return false;
  if (n_in == 3) return true;
  const double signed2 = front::cross2(p[1][0] - p[0][0], p[1][1] - p[0][1], p[2][0] - p[0][0],
                                       p[2][1] - p[0][1]);
  const double chart_area = 0.5 * std::abs(signed2);
  if (!(chart_area > 1e-12 * area)) return false;  // collapsed in the chart: no shape
  double inside;
  if (!(signed2 > 0 && n_in > 0 && rim_clip_area(p, d2, n_in, r2, inside))) {
    const double o[2] = {0, 0};
    inside = triangle_disk_area(p[0], p[1], p[2], o, r);
  }
  area *= std::min(1.0, inside / chart_area);
  return area > 0;
}

// The Gaussian sum of one member over the chart faces near its disk (through the grid).
struct MemberSum {
  double x = 0, y = 0, z = 0;
  int count = 0;
  bool unreliable = false;  // the disk reaches a tear or a boundary of the chart
};

MemberSum member_sum(const ChartArrays& a, const ChartGrid& grid, double rho_max, int im,
                     double r, double sigma) {
  const double cx = a.ux[im], cy = a.uy[im];
  const double inv = -0.5 / (sigma * sigma);
  MemberSum s;
  const double reach = r + rho_max;
  const int c0 = grid.col(cx - reach), c1 = grid.col(cx + reach);
  const int r0 = grid.row(cy - reach), r1 = grid.row(cy + reach);
  const double cell = 1.0 / grid.inv_cell;
  for (int row = r0; row <= r1; ++row) {
    // The columns of this row that the disk of radius `reach` can reach.
    const double ylo = grid.y0 + row * cell, yhi = ylo + cell;
    const double dy = cy < ylo ? ylo - cy : cy > yhi ? cy - yhi : 0.0;
    const double half = std::sqrt(std::max(0.0, reach * reach - dy * dy));
    const int ca = std::max(c0, grid.col(cx - half)), cb = std::min(c1, grid.col(cx + half));
    for (int slot = grid.start[row * grid.nx + ca]; slot < grid.start[row * grid.nx + cb + 1];
         ++slot) {
      const int i = grid.order[slot];
      const double dx = a.ux[i] - cx, dy = a.uy[i] - cy;
      const double D2 = dx * dx + dy * dy;
      const double rho = a.rho[i];
      if (D2 > (r + rho) * (r + rho)) continue;
      if (a.unreliable[i]) {
        s.unreliable = true;
        return s;
      }
      if (a.area[i] == 0) continue;
      double area;
      if (!area_in_disk(a, i, cx, cy, r, D2, area)) continue;
      const double wgt = exp_nonpositive(D2 * inv) * area;
      s.x += wgt * a.nx[i];
      s.y += wgt * a.ny[i];
      s.z += wgt * a.nz[i];
      ++s.count;
    }
  }
  return s;
}

}  // namespace

bool charts_pay(const Eigen::VectorXd& area, const Eigen::VectorXd& sigma, double radius_factor) {
  // Small balls (a few dozen faces) gain nothing from sharing charts: one ball per face is as fast.
  double mean_r2 = 0;
  int active = 0;
  for (Eigen::Index f = 0; f < sigma.size(); ++f)
    if (sigma[f] > 0) {
      mean_r2 += radius_factor * radius_factor * sigma[f] * sigma[f];
      ++active;
    }
  return active > 0 && area.size() > 0 &&
         M_PI * (mean_r2 / active) >= kMinBallFaces * (area.sum() / area.size());
}

GaussianSums clustered_gaussian_sums(const TriMesh& mesh, const Eigen::MatrixX3d& N,
                                     const Eigen::VectorXd& sigma, double radius_factor,
                                     double cluster_fraction, int threads,
                                     const Progress& progress) {
  const int nf = static_cast<int>(mesh.n_faces());
  const GeodesicBallMesh gm(mesh, threads);
  const GeodesicBallMesh::Data& d = gm.data();
  const std::vector<int>& order = gm.face_order();
  // Everything per face in the local (Morton) order.
  std::vector<double> n3(3 * static_cast<size_t>(nf)), radius(nf), sig(nf);
  for (int i = 0; i < nf; ++i) {
    for (int k = 0; k < 3; ++k) n3[3 * i + k] = N(order[i], k);
    sig[i] = sigma[order[i]];
    radius[i] = radius_factor * sig[i];
  }
  const SourceClusters clusters = cluster_sources(d, radius, cluster_fraction, threads);

  std::vector<double> out(3 * static_cast<size_t>(nf), 0.0);  // local order
  std::vector<int> ball_size(nf, 0);
  for (int i = 0; i < nf; ++i)
    if (!(sig[i] > 0))
      for (int k = 0; k < 3; ++k) out[3 * i + k] = n3[3 * i + k];

  std::vector<Worker> workers;
  workers.reserve(threads);
  for (int t = 0; t < threads; ++t) workers.emplace_back(gm);

  auto exact_member = [&](Worker& w, int m) {  // one geodesic ball, as exact_gaussian.cpp
    if (!w.ball) w.ball = std::make_unique<GeodesicBall>(gm);
    const auto& b = w.ball->compute(order[m], radius[m]);
    ball_sum(b, sig[m], n3, &out[3 * static_cast<size_t>(m)]);
    ball_size[m] = static_cast<int>(b.size());
  };

  auto run_cluster = [&](int worker, int c) {
    Worker& w = workers[worker];
    const int* mem = &clusters.members[clusters.start[c]];
    const int n_mem = clusters.start[c + 1] - clusters.start[c];
    double r_max = 0;
    for (int i = 0; i < n_mem; ++i) r_max = std::max(r_max, radius[mem[i]]);
    const std::vector<ChartFace>& faces = w.chart.compute(order[mem[0]], r_max + clusters.reach[c]);
    const double rho_max = load_chart(w, d, faces, n3);
    w.grid.build(w.a, 0.25 * r_max);
    for (int mi = 0; mi < n_mem; ++mi) {
      const int m = mem[mi];
      if (w.where_stamp[m] != w.stamp) {
        exact_member(w, m);
        continue;
      }
      const MemberSum s = member_sum(w.a, w.grid, rho_max, w.where[m], radius[m], sig[m]);
      if (s.unreliable) {  // this member's ball reaches a tear or a boundary of the chart
        exact_member(w, m);
        ++w.exact_members;
        continue;
      }
      out[3 * m] = s.x;
      out[3 * m + 1] = s.y;
      out[3 * m + 2] = s.z;
      ball_size[m] = s.count;
    }
  };

  parallel_tasks(clusters.size(), threads, run_cluster,
                 [&](int c) {
                   return static_cast<long long>(clusters.start[c + 1] - clusters.start[c]);
                 },
                 progress, "filtering normals");

  GaussianSums res;
  int counted = 0;
  res.mean_ball_faces = mean_ball_faces(ball_size, sig.data(), nf, &counted);
  for (const Worker& w : workers) res.exact_faces += w.exact_members;
  res.mean_cluster_faces = clusters.size() ? static_cast<double>(counted) / clusters.size() : 0.0;
  res.sums.resize(nf, 3);
  for (int i = 0; i < nf; ++i)
    for (int k = 0; k < 3; ++k) res.sums(order[i], k) = out[3 * i + k];
  return res;
}

}  // namespace detail
}  // namespace lq
