#include "vertex_roles.h"

#include <algorithm>
#include <map>
#include <utility>

namespace lq::relax {
namespace {

// Vertices on an edge of the quad mesh that does not have exactly two faces.
std::vector<char> quad_boundary_vertices(const QuadMesh& quads) {
  std::map<std::pair<int, int>, int> faces_at_edge;
  for (const auto& f : quads.faces)
    for (size_t i = 0; i < f.size(); ++i) ++faces_at_edge[std::minmax(f[i], f[(i + 1) % f.size()])];
  std::vector<char> boundary(size_t(quads.vertices.rows()), 0);
  for (const auto& [e, n] : faces_at_edge)
    if (n != 2) boundary[size_t(e.first)] = boundary[size_t(e.second)] = 1;
  return boundary;
}

struct CurveHit {
  bool corner = false;
  int curve = -1, segment = -1;
};

// The curve (or corner) of the input that x lies on, found from the closest input face: a point
// at one of its vertices is on that vertex's curve edges, else possibly on one of its edges.
CurveHit curve_at(const TriMesh& input, const FeatureCurves& curves, const SurfacePoint& p, const Eigen::Vector3d& x,
                  double tolerance) {
  CurveHit hit;
  const FaceHandle f = input.face_handle(p.face);
  for (auto v : input.fv_range(f)) {
    if ((to_eigen(input.point(v)) - x).norm() > tolerance) continue;
    if (curves.corner[v.idx()]) {
      hit.corner = true;
      return hit;
    }
    for (auto e : input.ve_range(v))
      if (curves.edge_curve[e.idx()] >= 0) {
        hit.curve = curves.edge_curve[e.idx()];
        hit.segment = curves.edge_segment[e.idx()];
        return hit;
      }
  }
  for (auto e : input.fe_range(f)) {
    const int c = curves.edge_curve[e.idx()];
    if (c < 0) continue;
    if (closest_on_segment(curves.curves[size_t(c)], curves.edge_segment[e.idx()], x).distance <= tolerance) {
      hit.curve = c;
      hit.segment = curves.edge_segment[e.idx()];
      return hit;
    }
  }
  return hit;
}

}  // namespace

VertexRoles classify_vertices(const QuadMesh& quads, const TriMesh& input, const std::vector<SurfacePoint>& feet,
                              const FeatureCurves& curves, double tolerance) {
  const size_t n = size_t(quads.vertices.rows());
  VertexRoles r;
  r.role.assign(n, VertexRole::Surface);
  r.curve.assign(n, -1);
  r.segment.assign(n, -1);
  std::vector<char> in_quad(n, 0), in_other(n, 0);
  for (const auto& f : quads.faces)
    for (int v : f) (f.size() == 4 ? in_quad : in_other)[size_t(v)] = 1;
  const std::vector<char> boundary = quad_boundary_vertices(quads);
  for (size_t v = 0; v < n; ++v) {
    if (!in_quad[v] || in_other[v]) {
      r.role[v] = VertexRole::Fixed;
      continue;
    }
    const Eigen::Vector3d x = quads.vertices.row(Eigen::Index(v)).transpose();
    const CurveHit hit = curve_at(input, curves, feet[v], x, tolerance);
    const bool on_input_boundary = hit.curve >= 0 && curves.curves[size_t(hit.curve)].boundary;
    if (hit.corner || (boundary[v] && !on_input_boundary)) {
      r.role[v] = VertexRole::Fixed;
    } else if (hit.curve >= 0) {
      r.role[v] = VertexRole::Curve;
      r.curve[v] = hit.curve;
      r.segment[v] = hit.segment;
    }
  }
  return r;
}

}  // namespace lq::relax
