#include "lq/relax/coverage_guard.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include <CGAL/Simple_cartesian.h>

#include "lq/metrics/surface_projector.h"

namespace lq::relax {
namespace {

// Distances, not predicates: the inexact kernel is what they need.
using K = CGAL::Simple_cartesian<double>;

constexpr double kRoundOff = 1e-9;  // of the displacement bound

K::Point_3 cg(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// Squared distance from x to quad p[0..3] as lq-stats triangulates it (the fan from corner 0).
double quad_distance2(const Eigen::Vector3d& x, const Eigen::Vector3d p[4]) {
  const K::Point_3 q = cg(x);
  double d2 = std::numeric_limits<double>::infinity();
  for (int t = 1; t <= 2; ++t) {
    const K::Triangle_3 tri(cg(p[0]), cg(p[t]), cg(p[t + 1]));
    d2 = std::min(d2, tri.is_degenerate() ? std::min(CGAL::squared_distance(q, K::Segment_3(cg(p[0]), cg(p[t]))),
                                                     CGAL::squared_distance(q, K::Segment_3(cg(p[t]), cg(p[t + 1]))))
                                          : CGAL::squared_distance(q, tri));
  }
  return d2;
}

// The input's vertices and face centroids: lq-stats' input samples (HausdorffOptions default).
std::vector<Eigen::Vector3d> input_samples(const TriMesh& input) {
  std::vector<Eigen::Vector3d> s;
  s.reserve(input.n_vertices() + input.n_faces());
  for (auto v : input.vertices()) s.push_back(to_eigen(input.point(v)));
  for (auto f : input.faces()) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    int n = 0;
    for (auto v : input.fv_range(f)) {
      c += to_eigen(input.point(v));
      ++n;
    }
    s.push_back(c / std::max(n, 1));
  }
  return s;
}

}  // namespace

CoverageGuard::CoverageGuard(const QuadMesh& quads, const TriMesh& input, double growth, double max_move)
    : quads_(quads), by_quad_(quads.faces.size()) {
  std::vector<Eigen::Vector3d> corners;  // the quads' fan triangles, 2 per quad
  std::vector<int> triangle_quad;
  std::vector<std::vector<int>> quads_at(size_t(quads.vertices.rows()));
  for (size_t q = 0; q < quads.faces.size(); ++q) {
    const auto& f = quads.faces[q];
    if (f.size() != 4) continue;
    for (int t = 1; t <= 2; ++t) {
      for (int k : {0, t, t + 1}) corners.push_back(quads.vertices.row(f[size_t(k)]).transpose());
      triangle_quad.push_back(int(q));
    }
    for (int v : f) quads_at[size_t(v)].push_back(int(q));
  }
  bool any_area = false;
  for (size_t t = 0; 3 * t < corners.size() && !any_area; ++t)
    any_area = (corners[3 * t + 1] - corners[3 * t]).cross(corners[3 * t + 2] - corners[3 * t]).squaredNorm() > 0;
  if (!any_area) return;  // nothing to measure against: nothing watched
  const SurfaceProjector tree(corners);
  const std::vector<Eigen::Vector3d> samples = input_samples(input);
  std::vector<SurfacePoint> foot(samples.size());
  std::vector<double> d0(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    foot[i] = tree.closest(samples[i]);
    d0[i] = (foot[i].position - samples[i]).norm();
    raw_ = std::max(raw_, d0[i]);
  }
  // Round-off of the distances (quads flat on a flat input are at 0 only up to it) never counts.
  limit_ = (1 + growth) * raw_ + kRoundOff * max_move;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (d0[i] <= limit_ - max_move) continue;
    const int near = triangle_quad[size_t(foot[i].face)];
    std::vector<int> around;  // the quads sharing a vertex with the nearest one
    for (int v : quads.faces[size_t(near)])
      for (int q : quads_at[size_t(v)]) around.push_back(q);
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    const int id = int(sample_.size());
    sample_.push_back(samples[i]);
    for (int q : around) by_quad_[size_t(q)].push_back(id);
    quads_of_.push_back(std::move(around));
  }
}

bool CoverageGuard::covered(int i, const std::function<Eigen::Vector3d(int)>& position) const {
  const double limit2 = limit_ * limit_;
  for (int q : quads_of_[size_t(i)]) {
    const auto& f = quads_.faces[size_t(q)];
    Eigen::Vector3d p[4];
    for (int k = 0; k < 4; ++k) p[k] = position(f[size_t(k)]);
    if (quad_distance2(sample_[size_t(i)], p) <= limit2) return true;
  }
  return false;
}

}  // namespace lq::relax
