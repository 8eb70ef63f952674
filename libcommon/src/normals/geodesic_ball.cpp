#include "lq/normals/geodesic_ball.h"

#include "disk_clip.h"
#include "front_propagation.h"
#include "morton_order.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numeric>
#include <string>

#include <Eigen/Geometry>

#include "lq/util/errors.h"
#include "lq/util/parallel_tasks.h"

namespace lq {

namespace {

using front::cross2;
using front::FaceCold;
using front::FaceHot;
using front::kInf;
using front::sq;

// Area of the part of a triangle where the linear interpolant of (phi0, phi1, phi2) is negative.
double linear_clip_area(const double* p, const double phi[3]) {
  double poly[4][2];
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const int l = (k + 1) % 3;
    if (phi[k] <= 0) {
      poly[n][0] = p[2 * k];
      poly[n][1] = p[2 * k + 1];
      ++n;
    }
    if ((phi[k] <= 0) != (phi[l] <= 0)) {
      const double t = phi[k] / (phi[k] - phi[l]);
      poly[n][0] = p[2 * k] + t * (p[2 * l] - p[2 * k]);
      poly[n][1] = p[2 * k + 1] + t * (p[2 * l + 1] - p[2 * k + 1]);
      ++n;
    }
  }
  double a = 0;
  for (int k = 0; k < n; ++k) {
    const int l = (k + 1) % n;
    a += cross2(poly[k][0], poly[k][1], poly[l][0], poly[l][1]);
  }
  return 0.5 * std::abs(a);
}

}  // namespace

using detail::rim_clip_area;
using detail::theta_minus_sin;

namespace {

// The boundary of triangle ∩ disk (disk at the origin, radius² r2), walked edge by edge: the
// corners inside and the crossings of the edges with the circle, in order, make a polygon; every
// arc from an exit crossing to the next entry crossing adds one circular segment.
struct DiskBoundaryWalk {
  double r2;
  double poly[9][2];
  int n = 0;
  double exit_pt[2] = {0, 0}, first_entry[2] = {0, 0};
  bool pending_exit = false, have_first_entry = false, any_cross = false;
  double segments = 0;

  explicit DiskBoundaryWalk(double radius2) : r2(radius2) {}
  void corner(const double* p) {
    poly[n][0] = p[0];
    poly[n][1] = p[1];
    ++n;
  }
  void cross(double x, double y) {
    poly[n][0] = x;
    poly[n][1] = y;
    ++n;
    any_cross = true;
  }
  void enter(double x, double y) {
    if (pending_exit) {
      segments += theta_minus_sin(exit_pt[0], exit_pt[1], x, y, r2);
      pending_exit = false;
    } else if (!have_first_entry) {
      first_entry[0] = x;
      first_entry[1] = y;
      have_first_entry = true;
    }
  }
  void exit(double x, double y) {
    exit_pt[0] = x;
    exit_pt[1] = y;
    pending_exit = true;
  }
  // Edge p -> q; d2p = |p|², in_p and in_q: whether p and q are inside the disk.
  void edge(const double* p, const double* q, double d2p, bool in_p, bool in_q) {
    if (in_p) {
      corner(p);
      if (in_q) return;  // the whole edge is inside
    }
    // |p + t (q - p)|² = r²: A t² + 2 B t + C = 0.
    const double dx = q[0] - p[0], dy = q[1] - p[1];
    const double A = dx * dx + dy * dy;
    if (!(A > 0)) return;
    const double B = p[0] * dx + p[1] * dy;
    const double C = d2p - r2;
    if (in_p != in_q) {  // one crossing: an exit if p is inside, else an entry
      const double root = std::sqrt(std::max(0.0, B * B - A * C));
      const double t = in_p ? (-B + root) / A : (-B - root) / A;
      const double x = p[0] + t * dx, y = p[1] + t * dy;
      cross(x, y);
      if (in_p)
        exit(x, y);
      else
        enter(x, y);
      return;
    }
    // Both ends outside: two crossings when the nearest point of the edge is inside the disk.
    if (!(B < 0 && B > -A)) return;
    const double disc = B * B - A * C;
    if (disc <= 0) return;
    const double root = std::sqrt(disc);
    const double t1 = (-B - root) / A, t2 = (-B + root) / A;
    const double x1 = p[0] + t1 * dx, y1 = p[1] + t1 * dy;
    cross(x1, y1);
    enter(x1, y1);
    const double x2 = p[0] + t2 * dx, y2 = p[1] + t2 * dy;
    cross(x2, y2);
    exit(x2, y2);
  }
  // The area of the region once every edge was walked (at least one crossing).
  double area() {
    if (pending_exit && have_first_entry)  // the arc that wraps around the start of the walk
      segments += theta_minus_sin(exit_pt[0], exit_pt[1], first_entry[0], first_entry[1], r2);
    double area2 = 0;
    for (int k = 0; k < n; ++k) {
      const int l = (k + 1) % n;
      area2 += cross2(poly[k][0], poly[k][1], poly[l][0], poly[l][1]);
    }
    return 0.5 * area2 + 0.5 * r2 * segments;
  }
};

// Is the origin inside the counter-clockwise triangle P?
bool origin_inside(const double P[3][2]) {
  bool inside = true;
  for (int k = 0; k < 3; ++k) {
    const double* p = P[k];
    const double* q = P[(k + 1) % 3];
    if (cross2(q[0] - p[0], q[1] - p[1], -p[0], -p[1]) < 0) inside = false;
  }
  return inside;
}

}  // namespace

double triangle_disk_area(const double a[2], const double b[2], const double c[2],
                          const double center[2], double radius) {
  if (!(radius > 0)) return 0;
  double P[3][2] = {{a[0] - center[0], a[1] - center[1]},
                    {b[0] - center[0], b[1] - center[1]},
                    {c[0] - center[0], c[1] - center[1]}};
  const double signed2 = cross2(P[1][0] - P[0][0], P[1][1] - P[0][1], P[2][0] - P[0][0],
                                P[2][1] - P[0][1]);
  if (signed2 < 0) std::swap(P[1], P[2]);  // counter-clockwise from here on
  const double r2 = radius * radius;
  bool in[3];
  double d2[3];
  for (int k = 0; k < 3; ++k) {
    d2[k] = sq(P[k][0]) + sq(P[k][1]);
    in[k] = d2[k] <= r2;
  }
  const int n_in = in[0] + in[1] + in[2];
  if (n_in == 3) return 0.5 * std::abs(signed2);
  if (n_in > 0) {
    double area;
    if (rim_clip_area(P, d2, n_in, r2, area)) return std::min(area, 0.5 * std::abs(signed2));
  }
  DiskBoundaryWalk walk(r2);
  for (int k = 0; k < 3; ++k) {
    const int l = k == 2 ? 0 : k + 1;
    walk.edge(P[k], P[l], d2[k], in[k], in[l]);
  }
  if (!walk.any_cross) {
    if (in[0] || in[1] || in[2]) return 0.5 * std::abs(signed2);  // touching only: all inside
    // No corner inside and no crossing: the disk is inside the triangle or outside it.
    return origin_inside(P) ? M_PI * r2 : 0.0;
  }
  return std::min(walk.area(), 0.5 * std::abs(signed2));
}

using Data = GeodesicBallMesh::Data;

namespace {

constexpr int kFaceBlock = 1 << 14;

// Every face on its own: blocks of faces in parallel, the same result for any thread count.
void for_face_blocks(int nf, int threads, const std::function<void(int)>& body) {
  const int n_blocks = (nf + kFaceBlock - 1) / kFaceBlock;
  parallel_tasks(n_blocks, threads, [&](int, int b) {
    for (int f = b * kFaceBlock; f < std::min(nf, (b + 1) * kFaceBlock); ++f) body(f);
  }, {}, {}, "");
}

// The input's connectivity in its own numbering: corners (fv), neighbours across the edges (ff,
// -1 at the boundary) and barycenters, three per face.
struct OriginalFaces {
  std::vector<int> fv, ff;
  std::vector<Eigen::Vector3d> bary;
};

OriginalFaces original_faces(const TriMesh& mesh, int nf, int threads) {
  OriginalFaces o;
  o.fv.resize(3 * static_cast<size_t>(nf));
  o.ff.assign(3 * static_cast<size_t>(nf), -1);
  o.bary.resize(nf);
  for_face_blocks(nf, threads, [&](int fi) {
    const FaceHandle f(fi);
    int k = 0;
    // Corner k is the source of halfedge k; edge k = (corner k, corner k+1) is that halfedge.
    for (auto h : mesh.fh_range(f)) {
      if (k >= 3) throw InputError("face " + std::to_string(fi) + " is not a triangle");
      o.fv[3 * fi + k] = mesh.from_vertex_handle(h).idx();
      const auto opp = mesh.opposite_halfedge_handle(h);
      o.ff[3 * fi + k] = mesh.is_boundary(opp) ? -1 : mesh.face_handle(opp).idx();
      ++k;
    }
    if (k != 3) throw InputError("face " + std::to_string(fi) + " is not a triangle");
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int j = 0; j < 3; ++j) c += to_eigen(mesh.point(VertexHandle(o.fv[3 * fi + j])));
    o.bary[fi] = c / 3.0;
  });
  return o;
}

// Local order: faces by the Morton code of their barycenter (ties by original index:
// deterministic), vertices in order of first use, unreferenced vertices last.
void local_numbering(const OriginalFaces& o, Data& d) {
  d.face_orig = morton_order(o.bary);
  d.face_local.resize(d.nf);
  for (int i = 0; i < d.nf; ++i) d.face_local[d.face_orig[i]] = i;
  d.vert_local.assign(d.nv, -1);
  d.vert_orig.clear();
  d.vert_orig.reserve(d.nv);
  for (int i = 0; i < d.nf; ++i)
    for (int k = 0; k < 3; ++k) {
      const int v = o.fv[3 * d.face_orig[i] + k];
      if (d.vert_local[v] < 0) {
        d.vert_local[v] = static_cast<int>(d.vert_orig.size());
        d.vert_orig.push_back(v);
      }
    }
  for (int v = 0; v < d.nv; ++v)
    if (d.vert_local[v] < 0) {
      d.vert_local[v] = static_cast<int>(d.vert_orig.size());
      d.vert_orig.push_back(v);
    }
}

// The hot and cold arrays of local face i; returns its longest edge.
double face_arrays(const TriMesh& mesh, const OriginalFaces& o, Data& d, int i) {
  const int fo = d.face_orig[i];
  FaceHot& H = d.hot[i];
  FaceCold& C = d.cold[i];
  Eigen::Vector3d P[3];
  for (int k = 0; k < 3; ++k) {
    H.v[k] = d.vert_local[o.fv[3 * fo + k]];
    const int nb = o.ff[3 * fo + k];
    C.nb[k] = nb < 0 ? -1 : d.face_local[nb];
    P[k] = to_eigen(mesh.point(VertexHandle(o.fv[3 * fo + k])));
  }
  double lmax = 0;
  for (int k = 0; k < 3; ++k) {
    H.elen[k] = (P[(k + 1) % 3] - P[k]).norm();
    C.cd[k] = (P[k] - o.bary[fo]).norm();
    lmax = std::max(lmax, H.elen[k]);
  }
  const Eigen::Vector3d e1 = P[1] - P[0], e2 = P[2] - P[0];
  const Eigen::Vector3d n = e1.cross(e2);
  const double nn = n.norm();
  C.area = 0.5 * nn;
  std::fill(C.p, C.p + 6, 0.0);
  std::fill(H.ak, H.ak + 3, 0.0);
  std::fill(H.hk, H.hk + 3, 0.0);
  std::fill(H.inv2L, H.inv2L + 3, 0.0);
  // A face too thin for a stable unfolding propagates through its edges only.
  H.degenerate = !(nn > 1e-12 * lmax * lmax) || !(H.elen[0] > 0);
  if (H.degenerate) return lmax;
  const Eigen::Vector3d ex = e1 / H.elen[0];
  const Eigen::Vector3d ey = (n / nn).cross(ex);
  C.p[2] = H.elen[0];
  C.p[4] = e2.dot(ex);
  C.p[5] = e2.dot(ey);
  for (int k = 0; k < 3; ++k) {
    const int i1 = (k + 1) % 3, i2 = (k + 2) % 3;
    const double L = H.elen[i1];  // edge (k+1, k+2)
    const double ux = (C.p[2 * i2] - C.p[2 * i1]) / L, uy = (C.p[2 * i2 + 1] - C.p[2 * i1 + 1]) / L;
    const double qx = C.p[2 * k] - C.p[2 * i1], qy = C.p[2 * k + 1] - C.p[2 * i1 + 1];
    H.ak[k] = qx * ux + qy * uy;
    H.hk[k] = std::abs(cross2(ux, uy, qx, qy));
    H.inv2L[k] = 0.5 / L;
  }
  return lmax;
}

// CSR lists vertex -> 4 * face + corner (local numbering), faces in increasing order.
void vertex_face_lists(Data& d) {
  std::vector<int> count(d.nv + 1, 0);
  for (int i = 0; i < d.nf; ++i)
    for (int k = 0; k < 3; ++k) ++count[d.hot[i].v[k] + 1];
  d.vf_start.assign(d.nv + 1, 0);
  for (int v = 0; v < d.nv; ++v) d.vf_start[v + 1] = d.vf_start[v] + count[v + 1];
  d.vf.resize(d.vf_start[d.nv]);
  std::vector<int> fill(d.vf_start.begin(), d.vf_start.end() - 1);
  for (int f = 0; f < d.nf; ++f)
    for (int k = 0; k < 3; ++k) d.vf[fill[d.hot[f].v[k]]++] = 4 * f + k;
}

}  // namespace

GeodesicBallMesh::GeodesicBallMesh(const TriMesh& mesh, int threads)
    : data_(std::make_unique<Data>()) {
  Data& d = *data_;
  d.nf = static_cast<int>(mesh.n_faces());
  d.nv = static_cast<int>(mesh.n_vertices());
  threads = std::max(1, threads);
  const OriginalFaces o = original_faces(mesh, d.nf, threads);
  local_numbering(o, d);
  d.hot.resize(d.nf);
  d.cold.resize(d.nf);
  std::vector<double> longest(d.nf, 0.0);
  for_face_blocks(d.nf, threads, [&](int i) { longest[i] = face_arrays(mesh, o, d, i); });
  for (int i = 0; i < d.nf; ++i) d.max_edge = std::max(d.max_edge, longest[i]);
  vertex_face_lists(d);
}

GeodesicBallMesh::~GeodesicBallMesh() = default;
int GeodesicBallMesh::num_faces() const { return data_->nf; }
int GeodesicBallMesh::num_vertices() const { return data_->nv; }
double GeodesicBallMesh::face_area(int f) const { return data_->cold[data_->face_local[f]].area; }
double GeodesicBallMesh::max_edge_length() const { return data_->max_edge; }
const std::vector<int>& GeodesicBallMesh::face_order() const { return data_->face_orig; }

struct GeodesicBall::Work : front::Workspace {
  std::vector<int> accepted_orig;
  std::vector<BallFace> out;
};

namespace {

// Virtual source of face f seen through its edge (corner ci, corner cj) with distances di, dj:
// the point at distance di from p_ci and dj from p_cj on the side of the edge away from the third
// corner (or on its side, far_side = false), in f's 2-D frame. False if no such point exists.
inline bool virtual_source(const FaceCold& C, int ci, int cj, double di, double dj, double& sx,
                           double& sy, bool far_side) {
  const double* p = C.p;
  const int ck = 3 - ci - cj;
  const double ux0 = p[2 * cj] - p[2 * ci], uy0 = p[2 * cj + 1] - p[2 * ci + 1];
  const double L = std::sqrt(ux0 * ux0 + uy0 * uy0);
  if (!(L > 0)) return false;
  const double ux = ux0 / L, uy = uy0 / L;
  double nx = -uy, ny = ux;
  const double kx = p[2 * ck] - p[2 * ci], ky = p[2 * ck + 1] - p[2 * ci + 1];
  if (kx * nx + ky * ny > 0) {
    nx = -nx;
    ny = -ny;
  }
  const double a = (di * di - dj * dj + L * L) / (2 * L);
  double h2 = di * di - a * a;
  if (h2 < 0) {
    if (h2 < -1e-9 * L * L) return false;
    h2 = 0;
  }
  const double h = far_side ? std::sqrt(h2) : -std::sqrt(h2);
  sx = p[2 * ci] + a * ux + h * nx;
  sy = p[2 * ci + 1] + a * uy + h * ny;
  return true;
}

// Does the segment from s to q cross the edge (ci, cj)?
inline bool ray_through_edge(const FaceCold& C, int ci, int cj, double sx, double sy, double qx,
                             double qy) {
  const double* p = C.p;
  const double ax = p[2 * ci], ay = p[2 * ci + 1], bx = p[2 * cj], by = p[2 * cj + 1];
  const double dx = qx - sx, dy = qy - sy;
  const double sa = cross2(dx, dy, ax - sx, ay - sy);
  const double sb = cross2(dx, dy, bx - sx, by - sy);
  const double tol = 1e-12 * (std::abs(sa) + std::abs(sb));
  return (sa <= tol && sb >= -tol) || (sa >= -tol && sb <= tol);
}

// Distance to the barycenter of a face and the area of the face inside the ball, from its corner
// distances (+inf for corners the front did not reach).
void face_quantities(const FaceHot& H, const FaceCold& C, const double dc[3], double r,
                     double& dist, double& area) {
  const double* cd = C.cd;
  // Vertex (Dijkstra) candidates: upper bounds, valid also for degenerate faces.
  dist = std::min(std::min(dc[0] + cd[0], dc[1] + cd[1]), dc[2] + cd[2]);
  if (dc[0] < kInf && dc[1] < kInf && dc[2] < kInf) {
    // For a planar point source, |x - s|² averaged over the corners equals |g - s|² plus the mean
    // of |p_i - g|², so the barycenter distance follows from the corner distances alone (exact on
    // a plane, no unfolding needed).
    const double q = (dc[0] * dc[0] + dc[1] * dc[1] + dc[2] * dc[2] -
                      (cd[0] * cd[0] + cd[1] * cd[1] + cd[2] * cd[2])) / 3.0;
    if (q >= 0) dist = std::min(dist, std::sqrt(q));
  }
  if (H.degenerate) {
    area = 0;
    return;
  }
  if (dc[0] <= r && dc[1] <= r && dc[2] <= r) {
    area = C.area;  // |x - s| is convex: the corners inside means the face inside
    return;
  }
  const double* p = C.p;
  const double gx = (p[0] + p[2] + p[4]) / 3.0, gy = (p[1] + p[3] + p[5]) / 3.0;
  // Entry edge: the two nearest corners. Of the two mirror sources through it, take the one that
  // matches the third corner's distance (the front may also arrive from the third corner's side).
  int far = 0;
  for (int c = 1; c < 3; ++c)
    if (dc[c] > dc[far]) far = c;
  const int ei = (far + 1) % 3, ej = (far + 2) % 3;
  double esx = 0, esy = 0;
  bool entry_ok = false;
  if (dc[ei] < kInf && dc[ej] < kInf &&
      virtual_source(C, ei, ej, dc[ei], dc[ej], esx, esy, true)) {
    entry_ok = true;
    if (dc[far] < kInf) {
      double mx = esx, my = esy;
      virtual_source(C, ei, ej, dc[ei], dc[ej], mx, my, false);
      const double qx = p[2 * far], qy = p[2 * far + 1];
      const double res_far = std::abs(std::sqrt(sq(qx - esx) + sq(qy - esy)) - dc[far]);
      const double res_mirror = std::abs(std::sqrt(sq(qx - mx) + sq(qy - my)) - dc[far]);
      if (res_mirror < res_far) {
        esx = mx;
        esy = my;
      }
    } else if (ray_through_edge(C, ei, ej, esx, esy, gx, gy)) {
      dist = std::min(dist, std::sqrt(sq(gx - esx) + sq(gy - esy)));
    }
  }
  if (entry_ok) {
    const double s[2] = {esx, esy};
    area = triangle_disk_area(p, p + 2, p + 4, s, r);
  } else {
    const double phi[3] = {dc[0] - r, dc[1] - r, dc[2] - r};
    area = linear_clip_area(p, phi);
  }
  area = std::min(area, C.area);
}

}  // namespace

GeodesicBall::GeodesicBall(const GeodesicBallMesh& mesh)
    : mesh_(&mesh), work_(std::make_unique<Work>()) {
  work_->init(mesh.data(), false);
}
GeodesicBall::~GeodesicBall() = default;
GeodesicBall::GeodesicBall(GeodesicBall&&) noexcept = default;

double GeodesicBall::vertex_distance(int v) const {
  return work_->vs[mesh_->data().vert_local[v]].dist;
}
const std::vector<int>& GeodesicBall::vertices() const { return work_->accepted_orig; }

const std::vector<BallFace>& GeodesicBall::compute(int source_face, double r) {
  const Data& d = mesh_->data();
  Work& w = *work_;
  if (source_face < 0 || source_face >= d.nf)
    throw InputError("geodesic ball: source face " + std::to_string(source_face) + " out of range");
  if (!(r >= 0) || !std::isfinite(r))
    throw InputError("geodesic ball: radius must be finite and >= 0, got " + std::to_string(r));
  const int source = d.face_local[source_face];
  front::propagate<false>(d, w, source, r);
  w.accepted_orig.clear();
  for (int v : w.accepted) w.accepted_orig.push_back(d.vert_orig[v]);
  w.out.clear();
  for (int f : w.faces) {
    const FaceHot& H = d.hot[f];
    const FaceCold& C = d.cold[f];
    double dc[3];
    for (int c = 0; c < 3; ++c) dc[c] = w.vs[H.v[c]].dist;
    double dist, area;
    face_quantities(H, C, dc, r, dist, area);
    if (f == source) {
      dist = 0;
      if (!H.degenerate) {
        const double* p = C.p;
        const double g[2] = {(p[0] + p[2] + p[4]) / 3.0, (p[1] + p[3] + p[5]) / 3.0};
        area = std::min(C.area, triangle_disk_area(p, p + 2, p + 4, g, r));
      }
    }
    if (area > 0) w.out.push_back({d.face_orig[f], dist, area, f});
  }
  return w.out;
}

std::vector<BallFace> geodesic_ball(const TriMesh& mesh, int source, double radius) {
  GeodesicBallMesh m(mesh);
  GeodesicBall ball(m);
  return ball.compute(source, radius);
}

}  // namespace lq
