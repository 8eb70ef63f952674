// The dense phase of the greedy rounding over many integers (several blocks of delayed downdates,
// each followed by dropping the rows of the variables fixed so far) against the same greedy with
// an exact sparse re-solve after every step.
#include "lq/solver/mixed_integer_solver.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace {

using SpMat = Eigen::SparseMatrix<double>;

// A grid Laplacian with random positive weights plus a small diagonal: sparse, positive definite,
// coupled over long ranges (so that fixing one variable moves all the others).
lq::MixedIntegerProblem grid_problem(int side, unsigned seed) {
  const int n = side * side;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> w(0.5, 2.0), g(-4, 4);
  std::vector<Eigen::Triplet<double>> t;
  auto edge = [&](int a, int b) {
    const double x = w(rng);
    t.emplace_back(a, a, x);
    t.emplace_back(b, b, x);
    t.emplace_back(a, b, -x);
    t.emplace_back(b, a, -x);
  };
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      if (i + 1 < side) edge(i * side + j, (i + 1) * side + j);
      if (j + 1 < side) edge(i * side + j, i * side + j + 1);
      t.emplace_back(i * side + j, i * side + j, 0.05);
    }
  lq::MixedIntegerProblem p;
  p.H.resize(n, n);
  p.H.setFromTriplets(t.begin(), t.end());
  p.g.resize(n);
  for (int i = 0; i < n; ++i) p.g[i] = g(rng);
  p.C.resize(0, n);
  p.d.resize(0);
  for (int i = 0; i < n; i += 2) p.integer_variables.push_back(i);  // every other: 200 of 400
  return p;
}

TEST(DenseRounding, ManyIntegersReproduceExactGreedyReSolves) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const lq::MixedIntegerProblem p = grid_problem(20, seed);
    lq::MixedIntegerOptions dense;
    dense.rounding_cost = lq::RoundingCost::Distance;
    dense.dense_rounding_limit = 1000;  // all 200 integers in the dense phase
    lq::MixedIntegerOptions resolve = dense;
    resolve.dense_rounding_limit = 0;
    resolve.local_updates = false;  // an exact sparse solve after every rounding step
    const lq::MixedIntegerResult rd = lq::solve_mixed_integer(p, dense);
    const lq::MixedIntegerResult rr = lq::solve_mixed_integer(p, resolve);
    ASSERT_EQ(rd.dense_steps, 200) << "seed " << seed;
    ASSERT_EQ(rr.dense_steps, 0) << "seed " << seed;
    for (int i : p.integer_variables) EXPECT_EQ(rd.x[i], std::round(rd.x[i]));
    EXPECT_LT((rd.x - rr.x).lpNorm<Eigen::Infinity>(), 1e-8) << "seed " << seed;
    EXPECT_NEAR(rd.energy, rr.energy, 1e-9 * (1 + std::abs(rr.energy))) << "seed " << seed;
  }
}

}  // namespace
