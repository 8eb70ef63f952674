#include "lq/relax/input_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "lq/relax/triangle_closest_point.h"
#include "lq/util/errors.h"

namespace lq::relax {
namespace {

constexpr double kWalkSlack = 1e-12;  // relative: faces at the previous foot point's distance count as reached

}  // namespace

InputSurface::InputSurface(const TriMesh& mesh, double cell_size) {
  const size_t nf = mesh.n_faces();
  corner_.resize(3 * nf);
  normal_.assign(nf, Eigen::Vector3d::Zero());
  neighbour_.assign(3 * nf, -1);
  usable_.assign(nf, 0);
  bool any = false;
  for (auto f : mesh.faces()) {
    const size_t i = size_t(f.idx());
    int k = 0;
    for (auto h : mesh.fh_range(f)) {
      corner_[3 * i + size_t(k)] = to_eigen(mesh.point(mesh.from_vertex_handle(h)));
      const auto o = mesh.opposite_halfedge_handle(h);
      if (!mesh.is_boundary(o)) neighbour_[3 * i + size_t(k)] = mesh.face_handle(o).idx();
      if (++k == 3) break;
    }
    const Eigen::Vector3d n = (corner_[3 * i + 1] - corner_[3 * i]).cross(corner_[3 * i + 2] - corner_[3 * i]);
    if (n.squaredNorm() > 0) {
      normal_[i] = n.normalized();
      usable_[i] = 1;
      any = true;
    }
  }
  if (!any) throw InputError("the input surface has no face of positive area");
  build_grid(cell_size);
}

// Every usable face goes into the bucket of each cell its bounding box overlaps. Cells are
// hashed into about two buckets per entry: a bucket may mix cells, which only adds candidates.
void InputSurface::build_grid(double cell_size) {
  const size_t nf = normal_.size();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  double area = 0;
  size_t used = 0;
  for (size_t f = 0; f < nf; ++f) {
    if (!usable_[f]) continue;
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(corner_[3 * f + size_t(k)]);
      hi = hi.cwiseMax(corner_[3 * f + size_t(k)]);
    }
    area += 0.5 * (corner_[3 * f + 1] - corner_[3 * f]).cross(corner_[3 * f + 2] - corner_[3 * f]).norm();
    ++used;
  }
  cell_ = std::max(cell_size, 2.0 * std::sqrt(area / double(used)));
  // Not more than about 2^20 cells along an axis (the key packs three axes in 63 bits).
  cell_ = std::max(cell_, (hi - lo).maxCoeff() / double(1 << 20));
  if (!(cell_ > 0)) cell_ = 1;
  origin_ = lo;
  for (int a = 0; a < 3; ++a) cells_[a] = int(std::floor((hi[a] - lo[a]) / cell_)) + 1;
  auto cell_range = [&](size_t f, Eigen::Vector3i& c0, Eigen::Vector3i& c1) {
    Eigen::Vector3d a = corner_[3 * f].cwiseMin(corner_[3 * f + 1]).cwiseMin(corner_[3 * f + 2]);
    Eigen::Vector3d b = corner_[3 * f].cwiseMax(corner_[3 * f + 1]).cwiseMax(corner_[3 * f + 2]);
    for (int k = 0; k < 3; ++k) {
      c0[k] = std::clamp(int(std::floor((a[k] - origin_[k]) / cell_)), 0, cells_[k] - 1);
      c1[k] = std::clamp(int(std::floor((b[k] - origin_[k]) / cell_)), 0, cells_[k] - 1);
    }
  };
  size_t entries = 0;
  Eigen::Vector3i c0, c1;
  for (size_t f = 0; f < nf; ++f)
    if (usable_[f]) {
      cell_range(f, c0, c1);
      entries += size_t(c1[0] - c0[0] + 1) * size_t(c1[1] - c0[1] + 1) * size_t(c1[2] - c0[2] + 1);
    }
  size_t buckets = 1;
  while (buckets < 2 * entries) buckets *= 2;
  bucket_start_.assign(buckets + 1, 0);
  auto for_cells = [&](size_t f, auto&& fn) {
    cell_range(f, c0, c1);
    for (int i = c0[0]; i <= c1[0]; ++i)
      for (int j = c0[1]; j <= c1[1]; ++j)
        for (int k = c0[2]; k <= c1[2]; ++k) fn(bucket_of(i, j, k));
  };
  for (size_t f = 0; f < nf; ++f)
    if (usable_[f]) for_cells(f, [&](size_t b) { ++bucket_start_[b + 1]; });
  for (size_t b = 0; b < buckets; ++b) bucket_start_[b + 1] += bucket_start_[b];
  bucket_faces_.assign(entries, -1);
  std::vector<int> fill(bucket_start_.begin(), bucket_start_.end() - 1);
  for (size_t f = 0; f < nf; ++f)
    if (usable_[f]) for_cells(f, [&](size_t b) { bucket_faces_[size_t(fill[b]++)] = int(f); });
}

long InputSurface::cell_key(long i, long j, long k) const { return (i << 42) ^ (j << 21) ^ k; }

size_t InputSurface::bucket_of(long i, long j, long k) const {
  // A multiplicative hash of the packed cell coordinates (Knuth's golden-ratio constant).
  const unsigned long h = (unsigned long)(cell_key(i, j, k)) * 0x9E3779B97F4A7C15ul;
  return size_t(h >> 20) & (bucket_start_.size() - 2);
}

Eigen::Vector3d InputSurface::closest_on_face(int f, const Eigen::Vector3d& x) const {
  const size_t i = 3 * size_t(f);
  return closest_point_on_triangle(x, corner_[i], corner_[i + 1], corner_[i + 2]);
}

// Shells of cells around x's cell, nearest first: after shell r every face within r cells of
// x's cell has been seen, and any other face is farther than r * cell from x.
SurfacePoint InputSurface::closest(const Eigen::Vector3d& x) const {
  Eigen::Vector3i c;
  for (int k = 0; k < 3; ++k) c[k] = int(std::floor((x[k] - origin_[k]) / cell_));
  SurfacePoint best;
  double best_d2 = std::numeric_limits<double>::infinity();
  auto consider_bucket = [&](size_t b) {
    for (int e = bucket_start_[b]; e < bucket_start_[b + 1]; ++e) {
      const int f = bucket_faces_[size_t(e)];
      const Eigen::Vector3d p = closest_on_face(f, x);
      const double d2 = (p - x).squaredNorm();
      if (d2 < best_d2 || (d2 == best_d2 && f < best.face)) {
        best_d2 = d2;
        best.position = p;
        best.face = best.triangle = f;
      }
    }
  };
  // Distance from x to the sides of its own cell: what shell 0 alone already guarantees.
  double margin = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double lo = origin_[k] + c[k] * cell_;
    margin = std::min({margin, x[k] - lo, lo + cell_ - x[k]});
  }
  margin = std::max(margin, 0.0);
  // Shell radius beyond which the whole grid has been covered.
  int last = 0;
  for (int k = 0; k < 3; ++k) last = std::max({last, std::abs(c[k]), std::abs(cells_[k] - 1 - c[k])});
  for (int r = 0; r <= last; ++r) {
    for (int i = c[0] - r; i <= c[0] + r; ++i) {
      if (i < 0 || i >= cells_[0]) continue;
      for (int j = c[1] - r; j <= c[1] + r; ++j) {
        if (j < 0 || j >= cells_[1]) continue;
        const bool face_ij = std::abs(i - c[0]) == r || std::abs(j - c[1]) == r;
        for (int k = c[2] - r; k <= c[2] + r; k += (face_ij || r == 0) ? 1 : 2 * r) {
          if (k >= 0 && k < cells_[2]) consider_bucket(bucket_of(i, j, k));
        }
      }
    }
    if (best.face >= 0 && std::sqrt(best_d2) <= margin + double(r) * cell_) break;
  }
  return best;
}

// Descend first (to the neighbour nearest to x while that is nearer), then search the faces
// connected to that local minimum through faces no farther from x than it.
SurfacePoint InputSurface::closest_near(const Eigen::Vector3d& x, const SurfacePoint& from) const {
  if (from.face < 0) return closest(x);
  SurfacePoint best;
  best.face = best.triangle = from.face;
  best.position = closest_on_face(from.face, x);
  double best_d = (best.position - x).norm();
  for (bool moved = true; moved;) {
    moved = false;
    const int f = best.face;
    for (int k = 0; k < 3; ++k) {
      const int g = neighbour_[3 * size_t(f) + size_t(k)];
      if (g < 0 || !usable_[size_t(g)]) continue;
      const Eigen::Vector3d p = closest_on_face(g, x);
      const double d = (p - x).norm();
      if (d < best_d) {
        best_d = d;
        best.position = p;
        best.face = best.triangle = g;
        moved = true;
      }
    }
  }
  const double reach = best_d * (1 + kWalkSlack) + kWalkSlack * cell_;
  std::vector<int> seen{best.face}, queue{best.face};
  for (size_t q = 0; q < queue.size(); ++q) {
    const int f = queue[q];
    for (int k = 0; k < 3; ++k) {
      const int g = neighbour_[3 * size_t(f) + size_t(k)];
      if (g < 0 || std::find(seen.begin(), seen.end(), g) != seen.end()) continue;
      seen.push_back(g);
      const Eigen::Vector3d p = closest_on_face(g, x);
      const double d = (p - x).norm();
      if (d > reach) continue;
      queue.push_back(g);
      if (usable_[size_t(g)] && (d < best_d || (d == best_d && g < best.face))) {
        best_d = d;
        best.position = p;
        best.face = best.triangle = g;
      }
    }
  }
  return best;
}

double InputSurface::distance_to_face(const Eigen::Vector3d& x, const SurfacePoint& p) const {
  if (p.face < 0) return std::numeric_limits<double>::infinity();
  return (closest_on_face(p.face, x) - x).norm();
}

}  // namespace lq::relax
