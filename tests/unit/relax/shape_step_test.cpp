#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "lq/relax/shape_solve.h"
#include "lq/relax/square_fit.h"
#include "lq/util/errors.h"

namespace lq::relax {
namespace {

// The four corners of a quad centred at c in the plane spanned by unit u, w (counter-clockwise
// about u x w), half-extents a along u and b along w.
std::array<Eigen::Vector3d, 4> rectangle(const Eigen::Vector3d& c, const Eigen::Vector3d& u, const Eigen::Vector3d& w,
                                         double a, double b) {
  return {c - a * u - b * w, c + a * u - b * w, c + a * u + b * w, c - a * u + b * w};
}

TEST(SquareFit, ARotatedSquareIsItsOwnBestFit) {
  const Eigen::Vector3d n = Eigen::Vector3d(1, 2, 2).normalized();
  const Eigen::Vector3d u = n.cross(Eigen::Vector3d::UnitZ()).normalized(), w = n.cross(u);
  const double t = 0.7;  // any rotation in the plane
  const Eigen::Vector3d ur = std::cos(t) * u + std::sin(t) * w, wr = n.cross(ur);
  const Eigen::Vector3d c(3, -1, 2);
  const auto p = rectangle(c, ur, wr, 0.25, 0.25);
  Eigen::Vector3d o[4];
  best_fitting_square(p.data(), n, 10.0, 0.0, o);
  for (int i = 0; i < 4; ++i) EXPECT_LT((c + o[i] - p[size_t(i)]).norm(), 1e-14) << "corner " << i;
}

TEST(SquareFit, ARectangleGetsTheSquareOfTheMeanSideWithTheSameAxes) {
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ(), u = Eigen::Vector3d::UnitX(), w = Eigen::Vector3d::UnitY();
  const auto p = rectangle({1, 1, 0}, u, w, 0.3, 0.1);  // 0.6 by 0.2: side (0.6 + 0.2) / 2
  Eigen::Vector3d o[4];
  best_fitting_square(p.data(), n, 1.0, 0.0, o);
  const auto expected = rectangle({0, 0, 0}, u, w, 0.2, 0.2);
  for (int i = 0; i < 4; ++i) EXPECT_LT((o[i] - expected[size_t(i)]).norm(), 1e-14) << "corner " << i;
  // Half the side prescribed (length 1): side 0.5 * 0.4 + 0.5 * 1 = 0.7.
  best_fitting_square(p.data(), n, 1.0, 0.5, o);
  const auto blended = rectangle({0, 0, 0}, u, w, 0.35, 0.35);
  for (int i = 0; i < 4; ++i) EXPECT_LT((o[i] - blended[size_t(i)]).norm(), 1e-14) << "corner " << i;
}

TEST(SquareFit, ATurnedSquareOutOfThePlaneGetsItsProjectionInThePlane) {
  // A square with its corners on the axes at distance r from the centre (the unit square turned by
  // 45 degrees), the corners alternately 0.1 above and below the plane z = 0: the fit about +z is
  // the same square in the plane, the out-of-plane parts dropped.
  const double r = 0.5;
  std::array<Eigen::Vector3d, 4> p = {Eigen::Vector3d(0, -r, 0.1), Eigen::Vector3d(r, 0, -0.1), Eigen::Vector3d(0, r, 0.1),
                                      Eigen::Vector3d(-r, 0, -0.1)};
  Eigen::Vector3d o[4];
  best_fitting_square(p.data(), Eigen::Vector3d::UnitZ(), 1.0, 0.0, o);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(o[i].z(), 0.0, 1e-15);
    Eigen::Vector3d in_plane = p[size_t(i)];
    in_plane.z() = 0;
    EXPECT_LT((o[i] - in_plane).norm(), 1e-14) << "corner " << i;
  }
  double sum = 0;
  for (int i = 0; i < 4; ++i) sum += o[i].norm();
  EXPECT_NEAR(sum, 4 * r, 1e-14);
}

// An n by n grid of unit-h squares in the z = 0 plane.
std::vector<std::array<int, 4>> grid_quads(int n) {
  std::vector<std::array<int, 4>> q;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      q.push_back({a, a + 1, a + n + 2, a + n + 1});
    }
  return q;
}

TEST(ShapeSolve, ConsistentTargetsWithTheBoundaryFixedAreReachedByIteratingTheDampedSolve) {
  const int n = 6;
  const double h = 0.2;
  std::vector<Eigen::Vector3d> regular, x;
  std::vector<char> movable;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.3 * h, 0.3 * h);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      regular.emplace_back(i * h, j * h, 0);
      const bool inner = i > 0 && i < n && j > 0 && j < n;
      movable.push_back(inner);
      x.push_back(regular.back() + (inner ? Eigen::Vector3d(u(rng), u(rng), u(rng)) : Eigen::Vector3d::Zero()));
    }
  const auto quads = grid_quads(n);
  // The regular grid's own offsets: the fit term is zero exactly there, so it is the minimizer.
  std::vector<std::array<Eigen::Vector3d, 4>> offsets(quads.size());
  for (size_t k = 0; k < quads.size(); ++k)
    for (int i = 0; i < 4; ++i)
      offsets[k][size_t(i)] = regular[size_t(quads[k][size_t(i)])] -
                              0.25 * (regular[size_t(quads[k][0])] + regular[size_t(quads[k][1])] +
                                      regular[size_t(quads[k][2])] + regular[size_t(quads[k][3])]);
  const ShapeSolve solve(quads, movable, 0.5);
  double previous = 1e300;
  for (int it = 0; it < 200; ++it) {
    x = solve.solve(x, offsets);
    double err = 0;
    for (size_t v = 0; v < x.size(); ++v) err = std::max(err, (x[v] - regular[v]).norm());
    EXPECT_LE(err, previous * (1 + 1e-12)) << "iteration " << it;
    previous = err;
  }
  EXPECT_LT(previous, 1e-10 * h);
  for (size_t v = 0; v < x.size(); ++v)
    if (!movable[v]) {
      EXPECT_EQ(x[v], regular[v]) << "fixed vertex " << v;
    }
}

TEST(ShapeSolve, OneDampedStepHasTheClosedFormOfASingleFreeVertex) {
  // One quad, three corners fixed at the unit square's (0,0), (1,0), (1,1), the fourth free, the
  // unit square's offsets o as targets. With c = (p0 + p1 + p2 + x) / 4 the normal equation of E in
  // x is (3/4 + mu) x = (p0 + p1 + p2) / 4 + o3 + mu y, and (p0 + p1 + p2) / 4 + o3 = (3/4) (0, 1, 0):
  // the damped step goes from y towards the square's corner (0, 1) by the share 3/4 / (3/4 + mu).
  const std::vector<std::array<int, 4>> quads = {{0, 1, 2, 3}};
  const std::vector<char> movable = {0, 0, 0, 1};
  const std::vector<Eigen::Vector3d> y = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.4, 0.2, 0.3}};
  const std::vector<std::array<Eigen::Vector3d, 4>> offsets = {
      {Eigen::Vector3d(-0.5, -0.5, 0), Eigen::Vector3d(0.5, -0.5, 0), Eigen::Vector3d(0.5, 0.5, 0), Eigen::Vector3d(-0.5, 0.5, 0)}};
  const double mu = 0.25;
  const std::vector<Eigen::Vector3d> x = ShapeSolve(quads, movable, mu).solve(y, offsets);
  const Eigen::Vector3d expected = (0.75 * Eigen::Vector3d(0, 1, 0) + mu * y[3]) / (0.75 + mu);
  EXPECT_LT((x[3] - expected).norm(), 1e-14);
  for (int v = 0; v < 3; ++v) EXPECT_EQ(x[size_t(v)], y[size_t(v)]);
  EXPECT_THROW(ShapeSolve(quads, movable, 0.0), InputError);
  EXPECT_THROW(ShapeSolve({{0, 1, 2, 7}}, movable, 1.0), InputError);
}

}  // namespace
}  // namespace lq::relax
