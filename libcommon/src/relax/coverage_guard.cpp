#include "lq/relax/coverage_guard.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include <CGAL/Simple_cartesian.h>

#include "lq/metrics/surface_projector.h"
#include "lq/relax/input_surface.h"

namespace lq::relax {
namespace {

// Distances, not predicates: the inexact kernel is what they need.
using K = CGAL::Simple_cartesian<double>;

constexpr double kRoundOff = 1e-9;  // of the displacement bound

K::Point_3 cg(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// Squared distance from x to quad p[0..3] as lq-stats triangulates it (the fan from corner 0).
double quad_distance2(const Eigen::Vector3d& x, const Eigen::Vector3d p[4]) {
  double d2 = std::numeric_limits<double>::infinity();
  for (int t = 1; t <= 2; ++t) {
    if ((p[t] - p[0]).cross(p[t + 1] - p[0]).squaredNorm() > 0) {
      d2 = std::min(d2, (closest_on_triangle(x, p[0], p[t], p[t + 1]) - x).squaredNorm());
      continue;
    }
    // A degenerate triangle: its three edges.
    const K::Point_3 q = cg(x);
    for (int k : {0, 1, 2}) {
      const int a = k == 0 ? 0 : t + k - 1, b = k == 2 ? 0 : t + k;
      d2 = std::min(d2, CGAL::squared_distance(q, K::Segment_3(cg(p[a]), cg(p[b]))));
    }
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
    : quads_(quads), by_quad_(quads.faces.size()), near_by_quad_(quads.faces.size()),
      min_slack_(quads.faces.size(), std::numeric_limits<double>::infinity()), exposed_count_(quads.faces.size(), 0) {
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
  quads_at_ = quads_at;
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
    // The nearest first: it is what covers the sample in most states, the check stops there.
    std::iter_swap(around.begin(), std::find(around.begin(), around.end(), near));
    const int id = int(sample_.size());
    sample_.push_back(samples[i]);
    slack_.push_back(limit_ - d0[i]);
    near_.push_back(near);
    near_by_quad_[size_t(near)].push_back(id);
    min_slack_[size_t(near)] = std::min(min_slack_[size_t(near)], limit_ - d0[i]);
    for (int q : around) by_quad_[size_t(q)].push_back(id);
    quads_of_.push_back(std::move(around));
  }
  exposed_.assign(sample_.size(), 0);  // the raw positions: every slack test passes
}

bool CoverageGuard::corners_within(int q, double slack, const std::function<Eigen::Vector3d(int)>& position) const {
  for (int w : quads_.faces[size_t(q)])
    if ((position(w) - quads_.vertices.row(w).transpose()).norm() > slack) return false;
  return true;
}

bool CoverageGuard::near_samples_covered(int q, const std::function<Eigen::Vector3d(int)>& position) const {
  if (near_by_quad_[size_t(q)].empty() || corners_within(q, min_slack_[size_t(q)], position)) return true;
  for (int i : near_by_quad_[size_t(q)])
    if (!covered(i, position)) return false;
  return true;
}

bool CoverageGuard::exposed_samples_covered(int q, const std::function<Eigen::Vector3d(int)>& position) const {
  if (exposed_count_[size_t(q)] == 0) return true;
  for (int i : by_quad_[size_t(q)])
    if (exposed_[size_t(i)] && !covered(i, position)) return false;
  return true;
}

void CoverageGuard::update(int v, const std::function<Eigen::Vector3d(int)>& position) {
  for (int q : quads_at_[size_t(v)]) {
    const bool all_within = corners_within(q, min_slack_[size_t(q)], position);
    for (int i : near_by_quad_[size_t(q)]) {
      const char now = all_within ? 0 : char(!within_slack(i, position));
      if (now == exposed_[size_t(i)]) continue;
      exposed_[size_t(i)] = now;
      for (int r : quads_of_[size_t(i)]) exposed_count_[size_t(r)] += now ? 1 : -1;
    }
  }
}

bool CoverageGuard::within_slack(int i, const std::function<Eigen::Vector3d(int)>& position) const {
  return corners_within(near_[size_t(i)], slack_[size_t(i)], position);
}

bool CoverageGuard::covered(int i, const std::function<Eigen::Vector3d(int)>& position) const {
  // The point of the nearest quad that was the sample's foot moved by at most its corners' largest
  // displacement: within the slack, no distance needs computing.
  if (within_slack(i, position)) return true;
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
