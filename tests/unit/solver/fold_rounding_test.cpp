// Rounding that weighs the folds of a local update (MixedIntegerOptions::folds, FoldCheck).
#include "lq/solver/mixed_integer_solver.h"

#include <cmath>

#include <gtest/gtest.h>

#include "lq/util/errors.h"

namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Trip = Eigen::Triplet<double>;
using lq::FoldCheck;
using lq::MixedIntegerOptions;
using lq::MixedIntegerProblem;
using lq::MixedIntegerResult;

SpMat make(int m, int n, const std::vector<Trip>& t) {
  SpMat M(m, n);
  M.setFromTriplets(t.begin(), t.end());
  return M;
}

// A planted neighbourhood: a "cone" c = (x0, x1) with integer u = x0, a follower w = (x2, x3)
// that the energy keeps 0.3 left of c, and two pinned points p0 = (x4, x5) = (0, 0),
// p1 = (x6, x7) = (0, −1). The triangle (p0, p1, w) has twice the signed area w_u, so it is
// positive as long as w stays right of the line u = 0.
//   E = (c_u − a)² + 10 (w_u − c_u + 0.3)² + c_v² + w_v²
// Relaxed optimum: c_u = a, w_u = a − 0.3. Rounding c_u to k puts w_u at k − 0.3 once the
// continuous variables follow: k = 0 folds the triangle, k = 1 does not.
MixedIntegerProblem planted(double a) {
  MixedIntegerProblem p;
  p.H = make(8, 8, {{0, 0, 22}, {0, 2, -20}, {2, 0, -20}, {2, 2, 20}, {1, 1, 2}, {3, 3, 2}});
  p.g = Eigen::VectorXd::Zero(8);
  p.g[0] = 2 * a + 6;  // ∂/∂c_u of the linear terms: −2a c_u − 6 c_u + 6 w_u
  p.g[2] = -6;
  p.C = make(4, 8, {{0, 4, 1}, {1, 5, 1}, {2, 6, 1}, {3, 7, 1}});
  p.d = Eigen::Vector4d(0, 0, 0, -1);
  p.integer_variables = {0};
  return p;
}

FoldCheck planted_triangle() {
  FoldCheck check;
  check.positive.push_back({4, 5, 6, 7, 2, 3});
  check.rings = 2;
  return check;
}

TEST(FoldRounding, CandidateThatFoldsThePlantedNeighbourhoodIsRejected) {
  const MixedIntegerProblem p = planted(0.4);
  const MixedIntegerResult plain = lq::solve_mixed_integer(p);
  EXPECT_EQ(plain.x[0], 0) << "the nearest integer of 0.4";
  EXPECT_NEAR(plain.x[2], -0.3, 1e-9) << "the follower crosses u = 0: the triangle folds";
  EXPECT_EQ(plain.fold_rejections, 0);

  MixedIntegerOptions o;
  o.folds = planted_triangle();
  const MixedIntegerResult checked = lq::solve_mixed_integer(p, o);
  EXPECT_EQ(checked.x[0], 1) << "the ceiling keeps the triangle positive";
  EXPECT_NEAR(checked.x[2], 0.7, 1e-9);
  EXPECT_EQ(checked.fold_rejections, 1);
  EXPECT_GE(checked.fold_checks, 1);
  EXPECT_NEAR(checked.energy - plain.energy, 0.6 * 0.6 - 0.4 * 0.4, 1e-9)
      << "the energy increase of c_u = 1 over c_u = 0 (the follower moves along at no cost)";
}

TEST(FoldRounding, FoldingOnlyAfterTheLocalUpdateIsSeen) {
  // With the follower held where the relaxed map put it (w_u = 0.1), c_u = 0 would fold nothing:
  // only the re-solve of the neighbourhood shows the fold. With no rings there is no re-solve.
  const MixedIntegerProblem p = planted(0.4);
  MixedIntegerOptions o;
  o.folds = planted_triangle();
  o.folds.rings = 0;
  const MixedIntegerResult held = lq::solve_mixed_integer(p, o);
  EXPECT_EQ(held.x[0], 0);
  EXPECT_EQ(held.fold_rejections, 0);
}

TEST(FoldRounding, NearestIsKeptWhenItFoldsNothing) {
  const MixedIntegerProblem p = planted(0.6);  // nearest 1: w_u = 0.7, positive
  MixedIntegerOptions o;
  o.folds = planted_triangle();
  const MixedIntegerResult plain = lq::solve_mixed_integer(p);
  const MixedIntegerResult checked = lq::solve_mixed_integer(p, o);
  EXPECT_EQ(checked.x[0], 1);
  EXPECT_EQ(checked.fold_rejections, 0);
  EXPECT_NEAR((checked.x - plain.x).norm(), 0, 1e-12) << "the same map as without the check";
}

TEST(FoldRounding, EnergyDecidesWhenEveryCandidateFolds) {
  // A triangle that no value of c_u can unfold (p1 = p0): the check keeps the nearest.
  MixedIntegerProblem p = planted(0.4);
  p.d = Eigen::Vector4d(0, 0, 0, 0);
  MixedIntegerOptions o;
  o.folds = planted_triangle();
  const MixedIntegerResult checked = lq::solve_mixed_integer(p, o);
  EXPECT_EQ(checked.x[0], 0);
  EXPECT_EQ(checked.fold_rejections, 0);
}

// Two points P = (x0, x1), Q = (x2, x3), all integer, E = Σ ½ h_i (x_i − y_i)², that must not
// share an integer point (forms u_P − u_Q and v_P − v_Q rounded jointly).
MixedIntegerProblem two_points(const Eigen::Vector4d& y, const Eigen::Vector4d& h) {
  MixedIntegerProblem p;
  p.H = make(4, 4, {{0, 0, h[0]}, {1, 1, h[1]}, {2, 2, h[2]}, {3, 3, h[3]}});
  p.g = h.cwiseProduct(y);
  p.C.resize(0, 4);
  p.d.resize(0);
  p.integer_variables = {0, 1, 2, 3};
  return p;
}

lq::RoundingCheck keep_points_apart() {
  lq::RoundingCheck check;
  check.watched = {{{0, 1.0}, {2, -1.0}}, {{1, 1.0}, {3, -1.0}}};
  check.apart = {{0, 1}};
  check.violations = [](const std::vector<double>& d) {
    return int(std::abs(d[0]) < 0.5 && std::abs(d[1]) < 0.5);
  };
  return check;
}

TEST(FoldRounding, TwoClosePointsNeverShareAPointWhenTheFoldsTie) {
  // Relaxed P = (0.3, 0.1), Q = (0.2, 0.05): plain rounding puts both on (0,0). The watched
  // triangle (P, Q, P) has no area whatever the choice, so every joint candidate folds it once;
  // keeping the points apart decides, then the energy: Q = (0, 1) (Q's v is the soft one).
  const MixedIntegerProblem p = two_points({0.3, 0.1, 0.2, 0.05}, {1, 1, 1, 0.05});
  MixedIntegerOptions o;
  o.check = keep_points_apart();
  o.folds.positive.push_back({0, 1, 2, 3, 0, 1});
  const MixedIntegerResult r = lq::solve_mixed_integer(p, o);
  EXPECT_EQ(r.x, Eigen::Vector4d(0, 0, 0, 1));
  EXPECT_EQ(r.apart_fixed, 1);
  EXPECT_EQ(r.check_violations, 0);
}

TEST(FoldRounding, BadTriangleIndexIsAnInputError) {
  const MixedIntegerProblem p = planted(0.4);
  MixedIntegerOptions o;
  o.folds.positive.push_back({0, 1, 2, 3, 4, 99});
  EXPECT_THROW(lq::solve_mixed_integer(p, o), lq::InputError);
}

}  // namespace
