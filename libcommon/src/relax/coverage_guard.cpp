#include "lq/relax/coverage_guard.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Geometry>

#include <CGAL/Simple_cartesian.h>

#include "lq/metrics/surface_projector.h"
#include "lq/relax/input_surface.h"
#include "lq/relax/sample_cells.h"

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
    : quads_(quads), covers_(quads.faces.size()), quads_at_(size_t(quads.vertices.rows())), snapshot_(quads.faces.size()) {
  std::vector<Eigen::Vector3d> corners;  // the quads' fan triangles, 2 per quad
  std::vector<int> triangle_quad;
  for (size_t q = 0; q < quads.faces.size(); ++q) {
    const auto& f = quads.faces[q];
    if (f.size() != 4) continue;
    for (int t = 1; t <= 2; ++t) {
      for (int k : {0, t, t + 1}) corners.push_back(quads.vertices.row(f[size_t(k)]).transpose());
      triangle_quad.push_back(int(q));
    }
    for (int v : f) quads_at_[size_t(v)].push_back(int(q));
    for (int k = 0; k < 4; ++k) snapshot_[q][size_t(k)] = quads.vertices.row(f[size_t(k)]).transpose();
  }
  bool any_area = false;
  for (size_t t = 0; 3 * t < corners.size() && !any_area; ++t)
    any_area = (corners[3 * t + 1] - corners[3 * t]).cross(corners[3 * t + 2] - corners[3 * t]).squaredNorm() > 0;
  if (!any_area) return;  // nothing to measure against: nothing watched
  const SurfaceProjector tree(corners);
  SampleCells cells(input_samples(input), [&](const Eigen::Vector3d& x) {
    const SurfacePoint foot = tree.closest(x);
    return std::make_pair((foot.position - x).norm(), triangle_quad[size_t(foot.face)]);
  });
  raw_ = cells.max_value();
  // Round-off of the distances (quads flat on a flat input are at 0 only up to it) never counts.
  limit_ = (1 + growth) * raw_ + kRoundOff * max_move;
  using Decision = SampleCells::Decision;
  const std::vector<int> watched = cells.select([&](const SampleCell& c) {
    if (c.value + c.radius <= limit_ - max_move) return Decision::Drop;
    return c.value + 2 * c.radius <= limit_ ? Decision::Keep : Decision::Split;
  });
  for (int i : watched) {
    const SampleCell& c = cells.cell(i);
    std::vector<int> around;  // the quads sharing a vertex with the nearest one
    for (int v : quads.faces[size_t(c.label)])
      for (int q : quads_at_[size_t(v)]) around.push_back(q);
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    const int id = int(center_.size());
    center_.push_back(cells.point(c.representative));
    radius_.push_back(c.radius);
    around_.push_back(std::move(around));
    cover_.push_back(-1);
    slot_.push_back(-1);
    known_.push_back(0);
    assign(id, c.label);
    watched_samples_ += cells.size(c);
  }
}

void CoverageGuard::assign(int c, int q) {
  if (cover_[size_t(c)] >= 0) {
    // Swap-remove from the old quad's list.
    auto& old = covers_[size_t(cover_[size_t(c)])];
    const int moved = old.back();
    old[size_t(slot_[size_t(c)])] = moved;
    slot_[size_t(moved)] = slot_[size_t(c)];
    old.pop_back();
  }
  cover_[size_t(c)] = q;
  slot_[size_t(c)] = int(covers_[size_t(q)].size());
  covers_[size_t(q)].push_back(c);
  known_[size_t(c)] = snapshot_distance(c, q);
}

double CoverageGuard::snapshot_distance(int c, int q) const {
  return std::sqrt(quad_distance2(center_[size_t(c)], snapshot_[size_t(q)].data()));
}

// How far quad q's corners are from its snapshot: every point of its fan triangles moved by at
// most that, and so did its distance to any point.
double CoverageGuard::drift(int q, const std::function<Eigen::Vector3d(int)>& position) const {
  double d = 0;
  const auto& f = quads_.faces[size_t(q)];
  for (int k = 0; k < 4; ++k) d = std::max(d, (position(f[size_t(k)]) - snapshot_[size_t(q)][size_t(k)]).norm());
  return d;
}

bool CoverageGuard::cell_within(int c, int q, const std::function<Eigen::Vector3d(int)>& position) const {
  const double room = limit_ - radius_[size_t(c)];
  if (!(room >= 0)) return false;
  const auto& f = quads_.faces[size_t(q)];
  Eigen::Vector3d p[4];
  for (int k = 0; k < 4; ++k) p[k] = position(f[size_t(k)]);
  return quad_distance2(center_[size_t(c)], p) <= room * room;
}

int CoverageGuard::other_cover(int c, int q, const std::function<Eigen::Vector3d(int)>& position) const {
  for (int r : around_[size_t(c)])
    if (r != q && cell_within(c, r, position)) return r;
  return -1;
}

bool CoverageGuard::quad_covered(int q, const std::function<Eigen::Vector3d(int)>& position) const {
  if (covers_[size_t(q)].empty()) return true;
  const double delta = drift(q, position);
  for (int c : covers_[size_t(q)]) {
    if (known_[size_t(c)] + delta + radius_[size_t(c)] <= limit_) continue;
    if (!cell_within(c, q, position) && other_cover(c, q, position) < 0) return false;
  }
  return true;
}

void CoverageGuard::update(int v, const std::function<Eigen::Vector3d(int)>& position) {
  for (int q : quads_at_[size_t(v)]) {
    const double delta = drift(q, position);
    bool fresh = true;
    for (int c : covers_[size_t(q)]) fresh = fresh && known_[size_t(c)] + delta + radius_[size_t(c)] <= limit_;
    if (fresh) continue;
    // Measure again from where the corners are now; cells q no longer covers pass on.
    const auto& f = quads_.faces[size_t(q)];
    for (int k = 0; k < 4; ++k) snapshot_[size_t(q)][size_t(k)] = position(f[size_t(k)]);
    const std::vector<int> cells = covers_[size_t(q)];  // assign() edits the list
    for (int c : cells) {
      known_[size_t(c)] = snapshot_distance(c, q);
      if (known_[size_t(c)] + radius_[size_t(c)] <= limit_) continue;
      const int r = other_cover(c, q, position);
      if (r >= 0) assign(c, r);
    }
  }
}

}  // namespace lq::relax
