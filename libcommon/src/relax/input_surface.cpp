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

// The closest point of triangle (a, b, c) to x by its Voronoi regions (vertex, edge, interior),
// tested in that order from barycentric-like dot products (the method of Ericson, "Real-Time
// Collision Detection", 5.1.5): no square root, no division on the vertex and edge regions.
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ax = x - a;
  const double d1 = ab.dot(ax), d2 = ac.dot(ax);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bx = x - b;
  const double d3 = ab.dot(bx), d4 = ac.dot(bx);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cx = x - c;
  const double d5 = ab.dot(cx), d6 = ac.dot(cx);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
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
