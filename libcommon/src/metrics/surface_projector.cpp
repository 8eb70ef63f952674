#include "lq/metrics/surface_projector.h"

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include "lq/util/errors.h"

namespace lq {
namespace {

// Closest-point queries construct points: an inexact kernel is what they need (no predicate
// decides a topology here), and Simple_cartesian avoids the filtering overhead.
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using TriIt = std::vector<Triangle>::const_iterator;
using Traits = CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, TriIt>>;

Point cg(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }

}  // namespace

struct SurfaceProjector::Tree {
  std::vector<Triangle> triangles;
  std::vector<int> face;  // input face of each triangle
  CGAL::AABB_tree<Traits> tree;
};

SurfaceProjector::SurfaceProjector(const TriMesh& mesh) : tree_(std::make_unique<Tree>()) {
  tree_->triangles.reserve(mesh.n_faces());
  tree_->face.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    auto h = mesh.halfedge_handle(f);
    const auto a = mesh.point(mesh.from_vertex_handle(h)), b = mesh.point(mesh.to_vertex_handle(h)),
               c = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
    if (OpenMesh::cross(b - a, c - a).sqrnorm() <= 0.0) continue;
    tree_->triangles.emplace_back(cg(a), cg(b), cg(c));
    tree_->face.push_back(f.idx());
  }
  if (tree_->triangles.empty()) throw InputError("the input surface has no face of positive area");
  tree_->tree.insert(tree_->triangles.cbegin(), tree_->triangles.cend());
  tree_->tree.build();
  tree_->tree.accelerate_distance_queries();
}

SurfaceProjector::SurfaceProjector(const std::vector<Eigen::Vector3d>& corners) : tree_(std::make_unique<Tree>()) {
  const size_t n = corners.size() / 3;
  tree_->triangles.reserve(n);
  tree_->face.reserve(n);
  for (size_t t = 0; t < n; ++t) {
    const Eigen::Vector3d &a = corners[3 * t], &b = corners[3 * t + 1], &c = corners[3 * t + 2];
    if ((b - a).cross(c - a).squaredNorm() <= 0.0) continue;
    tree_->triangles.emplace_back(Point(a.x(), a.y(), a.z()), Point(b.x(), b.y(), b.z()), Point(c.x(), c.y(), c.z()));
    tree_->face.push_back(static_cast<int>(t));
  }
  if (tree_->triangles.empty()) throw InputError("the surface has no triangle of positive area");
  tree_->tree.insert(tree_->triangles.cbegin(), tree_->triangles.cend());
  tree_->tree.build();
  tree_->tree.accelerate_distance_queries();
}

SurfaceProjector::~SurfaceProjector() = default;

SurfacePoint SurfaceProjector::closest(const Eigen::Vector3d& x) const {
  const auto [p, it] = tree_->tree.closest_point_and_primitive(Point(x.x(), x.y(), x.z()));
  SurfacePoint s;
  s.position = {p.x(), p.y(), p.z()};
  s.triangle = int(it - tree_->triangles.cbegin());
  s.face = tree_->face[size_t(s.triangle)];
  return s;
}

SurfacePoint SurfaceProjector::closest(const Eigen::Vector3d& x, const SurfacePoint& hint) const {
  if (hint.face < 0 || hint.triangle < 0) return closest(x);
  const Point h(hint.position.x(), hint.position.y(), hint.position.z());
  const auto [p, it] = tree_->tree.closest_point_and_primitive(
      Point(x.x(), x.y(), x.z()), std::make_pair(h, tree_->triangles.cbegin() + hint.triangle));
  SurfacePoint s;
  s.position = {p.x(), p.y(), p.z()};
  s.triangle = int(it - tree_->triangles.cbegin());
  s.face = tree_->face[size_t(s.triangle)];
  return s;
}

double SurfaceProjector::distance_to_face(const Eigen::Vector3d& x, const SurfacePoint& p) const {
  if (p.triangle < 0) return std::numeric_limits<double>::infinity();
  return std::sqrt(CGAL::squared_distance(Point(x.x(), x.y(), x.z()), tree_->triangles[size_t(p.triangle)]));
}

}  // namespace lq
