#include "lq/relax/input_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include <CGAL/Simple_cartesian.h>

namespace lq::relax {
namespace {

// Closest points are constructions, not predicates: the inexact kernel is what they need.
using K = CGAL::Simple_cartesian<double>;

constexpr double kWalkSlack = 1e-12;  // relative: faces at the previous foot point's distance count as reached

K::Point_3 cg(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

InputSurface::InputSurface(const TriMesh& mesh) : projector_(mesh) {
  const size_t nf = mesh.n_faces();
  corner_.resize(3 * nf);
  normal_.assign(nf, Eigen::Vector3d::Zero());
  neighbour_.assign(3 * nf, -1);
  usable_.assign(nf, 0);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (auto f : mesh.faces()) {
    const size_t i = size_t(f.idx());
    int k = 0;
    for (auto h : mesh.fh_range(f)) {
      corner_[3 * i + size_t(k)] = to_eigen(mesh.point(mesh.from_vertex_handle(h)));
      lo = lo.cwiseMin(corner_[3 * i + size_t(k)]);
      hi = hi.cwiseMax(corner_[3 * i + size_t(k)]);
      const auto o = mesh.opposite_halfedge_handle(h);
      if (!mesh.is_boundary(o)) neighbour_[3 * i + size_t(k)] = mesh.face_handle(o).idx();
      if (++k == 3) break;
    }
    const Eigen::Vector3d n = (corner_[3 * i + 1] - corner_[3 * i]).cross(corner_[3 * i + 2] - corner_[3 * i]);
    if (n.squaredNorm() > 0) {
      normal_[i] = n.normalized();
      usable_[i] = 1;
    }
  }
  if ((hi - lo).norm() > 0) scale_ = (hi - lo).norm();
}

// CGAL's projection onto the triangle (its vertex, edge or interior region), so the walk and the
// AABB tree agree on what "closest" means.
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const K::Triangle_3 t(cg(a), cg(b), cg(c));
  if (!t.is_degenerate()) {
    const K::Point_3 p = K().construct_projected_point_3_object()(t, cg(x));
    return {p.x(), p.y(), p.z()};
  }
  // No plane: the closest point of its three edges (clamped projections onto each segment).
  Eigen::Vector3d best = a;
  const Eigen::Vector3d corner[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d &p = corner[k], d = corner[(k + 1) % 3] - p;
    const double len2 = d.squaredNorm();
    const Eigen::Vector3d f = len2 > 0 ? p + std::clamp((x - p).dot(d) / len2, 0.0, 1.0) * d : p;
    if ((f - x).squaredNorm() < (best - x).squaredNorm()) best = f;
  }
  return best;
}

// Only faces of positive area: a zero-area triangle has no plane to project onto.
Eigen::Vector3d InputSurface::closest_on_face(int f, const Eigen::Vector3d& x) const {
  const size_t i = 3 * size_t(f);
  return closest_on_triangle(x, corner_[i], corner_[i + 1], corner_[i + 2]);
}

// Any face, zero-area ones included (those as their three edges): how far the walk may pass.
double InputSurface::distance_to_any_face(int f, const Eigen::Vector3d& x) const {
  if (usable_[size_t(f)]) return (closest_on_face(f, x) - x).norm();
  const size_t i = 3 * size_t(f);
  const K::Point_3 q = cg(x);
  double d2 = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < 3; ++k)
    d2 = std::min(d2, CGAL::squared_distance(q, K::Segment_3(cg(corner_[i + k]), cg(corner_[i + (k + 1) % 3]))));
  return std::sqrt(d2);
}

SurfacePoint InputSurface::closest(const Eigen::Vector3d& x) const {
  SurfacePoint p = projector_.closest(x);
  p.triangle = p.face;
  return p;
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
  const double reach = best_d * (1 + kWalkSlack) + kWalkSlack * scale_;
  std::vector<int> seen{best.face}, queue{best.face};
  for (size_t q = 0; q < queue.size(); ++q) {
    const int f = queue[q];
    for (int k = 0; k < 3; ++k) {
      const int g = neighbour_[3 * size_t(f) + size_t(k)];
      if (g < 0 || std::find(seen.begin(), seen.end(), g) != seen.end()) continue;
      seen.push_back(g);
      const bool usable = usable_[size_t(g)];
      const Eigen::Vector3d p = usable ? closest_on_face(g, x) : x;
      const double d = usable ? (p - x).norm() : distance_to_any_face(g, x);
      if (d > reach) continue;
      queue.push_back(g);
      if (usable && (d < best_d || (d == best_d && g < best.face))) {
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
  return distance_to_any_face(p.face, x);
}

}  // namespace lq::relax
