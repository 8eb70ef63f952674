// The two shortcuts of solve_mixed_integer that skip a sparse factorization: a relaxed optimum the
// problem brings (MixedIntegerProblem::relaxed) and the final solve from the dense phase's
// factorization (FinalSolve::Reuse). Both must give the plain path's answer to round-off.
#include "lq/solver/mixed_integer_solver.h"

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "lq/util/errors.h"

namespace {

using Trip = Eigen::Triplet<double>;

// A side x side grid Laplacian with random weights and a small diagonal, a random linear term,
// every third variable off the first and last column integer. With `seam`, the last column is glued to the first by
// x_last = x_first + t (t one integer translation per row pair) and x_0 = 0.25: constraints
// that the elimination turns into a reduced problem, as in lq-param.
lq::MixedIntegerProblem grid(int side, unsigned seed, bool seam) {
  const int cells = side * side;
  const int n = cells + (seam ? side / 2 : 0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> w(0.5, 2.0), g(-3, 3);
  std::vector<Trip> t;
  auto edge = [&](int a, int b) {
    const double x = w(rng);
    t.insert(t.end(), {Trip(a, a, x), Trip(b, b, x), Trip(a, b, -x), Trip(b, a, -x)});
  };
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      if (i + 1 < side) edge(i * side + j, (i + 1) * side + j);
      if (j + 1 < side) edge(i * side + j, i * side + j + 1);
      t.emplace_back(i * side + j, i * side + j, 0.02);
    }
  lq::MixedIntegerProblem p;
  p.H.resize(n, n);
  p.H.setFromTriplets(t.begin(), t.end());
  p.g = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < cells; ++i) p.g[i] = g(rng);
  for (int i = 1; i < cells; i += 3)  // the seam's columns stay continuous
    if (i % side != 0 && i % side != side - 1) p.integer_variables.push_back(i);
  std::vector<Trip> c;
  int rows = 0;
  if (seam) {
    for (int r = 0; r < side; ++r, ++rows)
      c.insert(c.end(), {Trip(rows, r * side + side - 1, 1.0), Trip(rows, r * side, -1.0),
                         Trip(rows, cells + r / 2, -1.0)});
    c.emplace_back(rows++, 0, 1.0);
    for (int k = 0; k < side / 2; ++k) p.integer_variables.push_back(cells + k);
  }
  p.C.resize(rows, n);
  p.C.setFromTriplets(c.begin(), c.end());
  p.d = Eigen::VectorXd::Zero(rows);
  if (seam) p.d[rows - 1] = 0.25;
  return p;
}

// The relaxed optimum by a dense KKT solve (independent of the solver).
Eigen::VectorXd relaxed_optimum(const lq::MixedIntegerProblem& p) {
  const int n = static_cast<int>(p.H.rows()), m = static_cast<int>(p.C.rows());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = Eigen::MatrixXd(p.H);
  K.topRightCorner(n, m) = Eigen::MatrixXd(p.C).transpose();
  K.bottomLeftCorner(m, n) = Eigen::MatrixXd(p.C);
  Eigen::VectorXd rhs(n + m);
  rhs << p.g, p.d;
  return Eigen::VectorXd(K.fullPivLu().solve(rhs)).head(n);
}

TEST(FinalSolveReuse, EqualsANewFactorization) {
  for (bool seam : {false, true})
    for (int limit : {1000, 40}) {  // all integers in the dense phase; Gauss-Seidel first
      const lq::MixedIntegerProblem p = grid(24, 3, seam);
      lq::MixedIntegerOptions reuse, fresh;
      reuse.final_solve = lq::FinalSolve::Reuse;
      fresh.final_solve = lq::FinalSolve::Refactorize;
      reuse.dense_rounding_limit = fresh.dense_rounding_limit = limit;
      const lq::MixedIntegerResult a = lq::solve_mixed_integer(p, reuse);
      const lq::MixedIntegerResult b = lq::solve_mixed_integer(p, fresh);
      const std::string what = std::string(seam ? "seam" : "free") + ", dense limit " + std::to_string(limit);
      EXPECT_TRUE(a.final_solve_reused) << what;
      EXPECT_FALSE(b.final_solve_reused) << what;
      EXPECT_EQ(a.full_solves + 1, b.full_solves) << what;
      EXPECT_GT(a.dense_steps, 0) << what;
      EXPECT_LT((a.x - b.x).lpNorm<Eigen::Infinity>(), 1e-10) << what;
      for (int i : p.integer_variables) EXPECT_EQ(a.x[i], b.x[i]) << what;
      EXPECT_LE(a.max_constraint_residual, 1e-10) << what;
      // The continuous variables are optimal given the integers (the cells off the seam).
      const Eigen::VectorXd grad = p.H * a.x - p.g;
      std::vector<char> skip(p.H.rows(), 0);
      for (int i : p.integer_variables) skip[i] = 1;
      for (int r = 0; r < 24 && seam; ++r) skip[r * 24] = skip[r * 24 + 23] = 1;
      for (int i = 0; i < grad.size(); ++i)
        if (!skip[i]) EXPECT_LT(std::abs(grad[i]), 1e-9) << what << ", variable " << i;
    }
}

TEST(RelaxedGiven, SkipsTheRelaxedSolveWithTheSameResult) {
  for (bool seam : {false, true}) {
    lq::MixedIntegerProblem p = grid(20, 7, seam);
    lq::MixedIntegerOptions o;
    o.dense_rounding_limit = 30;  // a Gauss-Seidel phase first, which the relaxed factor would start
    const lq::MixedIntegerResult plain = lq::solve_mixed_integer(p, o);
    p.relaxed = relaxed_optimum(p);
    const lq::MixedIntegerResult given = lq::solve_mixed_integer(p, o);
    EXPECT_FALSE(plain.relaxed_given);
    EXPECT_TRUE(given.relaxed_given) << (seam ? "seam" : "free");
    EXPECT_EQ(given.full_solves + 1, plain.full_solves);
    EXPECT_NEAR(given.relaxed_energy, plain.relaxed_energy, 1e-10 * (1 + std::abs(plain.relaxed_energy)));
    EXPECT_LT((given.x - plain.x).lpNorm<Eigen::Infinity>(), 1e-10);
  }
}

TEST(RelaxedGiven, AVectorThatIsNotTheOptimumIsIgnored) {
  for (bool seam : {false, true}) {
    lq::MixedIntegerProblem p = grid(12, 5, seam);
    const lq::MixedIntegerResult plain = lq::solve_mixed_integer(p);
    p.relaxed = relaxed_optimum(p);
    p.relaxed[7] += 1e-3;  // no longer stationary (and, with the seam, maybe off C x = d)
    const lq::MixedIntegerResult r = lq::solve_mixed_integer(p);
    EXPECT_FALSE(r.relaxed_given);
    EXPECT_EQ(r.full_solves, plain.full_solves);
    EXPECT_EQ(r.x, plain.x);
  }
}

TEST(RelaxedGiven, WrongSizeIsRejected) {
  lq::MixedIntegerProblem p = grid(4, 1, false);
  p.relaxed = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(lq::solve_mixed_integer(p), lq::InputError);
}

}  // namespace
