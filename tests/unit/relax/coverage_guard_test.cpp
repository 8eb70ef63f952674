#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "lq/relax/coverage_guard.h"
#include "lq/relax/input_surface.h"
#include "lq/relax/sample_cells.h"
#include "lq/mesh/mesh_types.h"
#include "test_meshes.h"

namespace lq::relax {
namespace {

std::vector<Eigen::Vector3d> random_points(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Vector3d> p(static_cast<size_t>(n));
  for (auto& x : p) x = {u(rng), u(rng), 0.3 * u(rng)};
  return p;
}

// Distance to the unit sphere: 1-Lipschitz, as a distance to the quads is.
std::pair<double, int> sphere_distance(const Eigen::Vector3d& x) { return {std::abs(x.norm() - 1), 0}; }

TEST(SampleCells, MaximumIsTheLargestValueOverAllPoints) {
  const auto points = random_points(5000, 3);
  double brute = 0;
  for (const auto& x : points) brute = std::max(brute, sphere_distance(x).first);
  int calls = 0;
  SampleCells cells(points, [&](const Eigen::Vector3d& x) { return ++calls, sphere_distance(x); });
  EXPECT_EQ(cells.max_value(), brute);
  EXPECT_LT(calls, 5000) << "refined only where the maximum can be";
}

TEST(SampleCells, KeptPartsCoverTheUndroppedPointsOnceWithinTheirRadius) {
  const auto points = random_points(3000, 5);
  SampleCells cells(points, sphere_distance);
  // Keep parts with value + 2 radius <= 0.6, drop those whose every point is below 0.2.
  using D = SampleCells::Decision;
  const auto kept = cells.select([](const SampleCell& c) {
    if (c.value + c.radius <= 0.2) return D::Drop;
    return c.value + 2 * c.radius <= 0.6 ? D::Keep : D::Split;
  });
  std::set<int> seen;
  for (int i : kept) {
    const SampleCell& c = cells.cell(i);
    EXPECT_TRUE(c.radius == 0 || c.value + 2 * c.radius <= 0.6);
    for (int p : cells.members(c)) {
      EXPECT_TRUE(seen.insert(p).second) << "point " << p << " in two parts";
      EXPECT_LE((points[size_t(p)] - points[size_t(c.representative)]).norm(), c.radius + 1e-15);
      EXPECT_LE(sphere_distance(points[size_t(p)]).first, c.value + c.radius + 1e-12);
    }
  }
  for (size_t p = 0; p < points.size(); ++p)
    if (sphere_distance(points[p]).first > 0.2) EXPECT_TRUE(seen.count(int(p))) << "point " << p << " above 0.2 dropped";
}

TEST(SampleCells, CoincidentPointsEndAsOnePartOfRadiusZero) {
  const std::vector<Eigen::Vector3d> points(7, Eigen::Vector3d(0.5, 0.5, 0.5));
  SampleCells cells(points, sphere_distance);
  const auto kept = cells.select([](const SampleCell&) { return SampleCells::Decision::Split; });
  int members = 0;
  for (int i : kept) members += cells.size(cells.cell(i));
  EXPECT_EQ(members, 7);
  EXPECT_EQ(cells.max_value(), sphere_distance(points[0]).first);
}

// The unit square in z = 0 (a 10 x 10 triangle grid) under a 2 x 2 quad grid spanning
// [0.05, 0.95]^2: the farthest input samples are the square's corners, 0.05 sqrt(2) away.
struct InsetSquare {
  TriMesh input = test::make_grid(10, 10, 1.0, 1.0);
  QuadMesh quads;
  InsetSquare() {
    quads.vertices.resize(9, 3);
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) quads.vertices.row(3 * j + i) << 0.05 + 0.45 * i, 0.05 + 0.45 * j, 0;
    quads.faces = {{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 7, 6}, {4, 5, 8, 7}};
  }
  // The positions with vertex v at x.
  std::function<Eigen::Vector3d(int)> moved(int v, const Eigen::Vector3d& x) const {
    return [this, v, x](int w) -> Eigen::Vector3d { return w == v ? x : Eigen::Vector3d(quads.vertices.row(w)); };
  }
  bool allowed(const CoverageGuard& g, int v, const Eigen::Vector3d& x) const {
    const auto at = moved(v, x);
    for (int q = 0; q < 4; ++q)
      if (!g.quad_covered(q, at)) return false;
    return true;
  }
};

TEST(CoverageGuard, RawDistanceIsTheFarthestInputSample) {
  const InsetSquare m;
  const CoverageGuard g(m.quads, m.input, 0.1, 0.2);
  EXPECT_NEAR(g.raw_distance(), 0.05 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(g.limit(), 1.1 * 0.05 * std::sqrt(2.0), 1e-9);
  EXPECT_GT(g.watched_samples(), 0);
  EXPECT_LE(g.watched_cells(), g.watched_samples());
}

TEST(CoverageGuard, MovesThatUncoverTheInputBeyondTheBoundAreRefused) {
  const InsetSquare m;
  const CoverageGuard g(m.quads, m.input, 0.1, 0.2);
  const double limit = g.limit();  // 0.0778
  // The middle of the bottom side, (0.5, 0.05): the input sample (0.5, 0) ends 0.05 + dy away.
  EXPECT_TRUE(m.allowed(g, 1, {0.5, 0.07, 0})) << "0.07 < " << limit;
  EXPECT_FALSE(m.allowed(g, 1, {0.5, 0.09, 0})) << "0.09 > " << limit;
  // The centre vertex moving in the plane leaves every sample on a quad.
  EXPECT_TRUE(m.allowed(g, 4, {0.6, 0.4, 0}));
  // Lifting it off the plane by 0.1 puts the samples under it 0.1 * (share of the fan) away.
  EXPECT_FALSE(m.allowed(g, 4, {0.5, 0.5, 0.2}));
  // A corner pulled inwards: the sample (0, 0) ends 0.07 sqrt(2) = 0.099 away.
  EXPECT_FALSE(m.allowed(g, 0, {0.07, 0.07, 0}));
}

// The largest distance from the input's vertices and face centroids to the quads' fan
// triangles, one by one.
double farthest_sample(const TriMesh& input, const QuadMesh& quads) {
  std::vector<Eigen::Vector3d> samples;
  for (auto v : input.vertices()) samples.push_back(to_eigen(input.point(v)));
  for (auto f : input.faces()) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (auto v : input.fv_range(f)) c += to_eigen(input.point(v)) / 3;
    samples.push_back(c);
  }
  double worst = 0;
  for (const auto& x : samples) {
    double d = INFINITY;
    for (const auto& f : quads.faces) {
      const Eigen::Vector3d p0 = quads.vertices.row(f[0]);
      for (int t = 1; t <= 2; ++t)
        d = std::min(d, (closest_on_triangle(x, p0, quads.vertices.row(f[size_t(t)]).transpose(),
                                             quads.vertices.row(f[size_t(t + 1)]).transpose()) - x).norm());
    }
    worst = std::max(worst, d);
  }
  return worst;
}

TEST(CoverageGuard, NoSequenceOfAcceptedMovesTakesTheInputBeyondTheBound) {
  InsetSquare m;
  CoverageGuard g(m.quads, m.input, 0.1, 0.3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.04, 0.04);
  const QuadMesh raw = m.quads;
  int accepted = 0, refused = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int v = int(rng() % 9);
    const Eigen::Vector3d x = Eigen::Vector3d(m.quads.vertices.row(v)) + Eigen::Vector3d(u(rng), u(rng), 0.5 * u(rng));
    if ((x - Eigen::Vector3d(raw.vertices.row(v))).norm() > 0.3) continue;  // the guard's displacement bound
    QuadMesh trial_mesh = m.quads;
    trial_mesh.vertices.row(v) = x.transpose();
    const double truth = farthest_sample(m.input, trial_mesh);
    if (!m.allowed(g, v, x)) {
      ++refused;
      continue;
    }
    ++accepted;
    ASSERT_LE(truth, g.limit()) << "trial " << trial << " accepted a state beyond the bound";
    m.quads = trial_mesh;
    g.update(v, [&](int w) -> Eigen::Vector3d { return m.quads.vertices.row(w); });
  }
  EXPECT_GT(accepted, 30);
  EXPECT_GT(refused, 30);
}

}  // namespace
}  // namespace lq::relax
