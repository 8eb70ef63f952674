// Multiple rounding (MixedIntegerOptions::multiple_rounding_threshold): where the relaxed values
// are unambiguous it gives the same integers as plain greedy rounding, in fewer steps.
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include "lq/solver/mixed_integer_solver.h"
#include "lq/util/errors.h"

namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Trip = Eigen::Triplet<double>;

// A field-like problem: n_int integers and n_cont continuous variables on a ring, each coupled
// to its neighbours (a diagonally dominant sparse H), with g = H x* for a chosen optimum x* whose
// integer entries are z + noise, |noise| <= noise_max. Fixing integers then moves the others by
// far less than their distance to 0.5, so every rounding order ends at z.
struct RingProblem {
  lq::MixedIntegerProblem problem;
  std::vector<double> z;  // the integers the optimum is near, per integer variable
};

RingProblem ring_problem(int n_int, int n_cont, double noise_max, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-noise_max, noise_max), coupling(0.05, 0.2);
  std::uniform_int_distribution<int> level(-3, 3);
  const int n = n_int + n_cont;
  std::vector<Trip> t;
  std::vector<double> diag(n, 1.0);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const double c = coupling(rng);
    t.emplace_back(i, j, -c);
    t.emplace_back(j, i, -c);
    diag[i] += c;
    diag[j] += c;
  }
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, diag[i]);
  RingProblem rp;
  auto& p = rp.problem;
  p.H.resize(n, n);
  p.H.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd xs(n);
  // Integers at even positions interleaved with continuous ones while both remain.
  std::vector<char> is_int(n, 0);
  for (int k = 0, placed = 0; k < n && placed < n_int; ++k)
    if (k % 2 == 0 || n - k <= n_int - placed) {
      is_int[k] = 1;
      ++placed;
    }
  for (int i = 0; i < n; ++i) {
    if (is_int[i]) {
      const double zi = level(rng);
      rp.z.push_back(zi);
      p.integer_variables.push_back(i);
      xs[i] = zi + noise(rng);
    } else {
      xs[i] = 10 * noise(rng);
    }
  }
  p.g = p.H * xs;
  p.C.resize(0, n);
  p.d.resize(0);
  return rp;
}

lq::MixedIntegerOptions gauss_seidel_only(double threshold) {
  lq::MixedIntegerOptions o;
  o.dense_rounding_limit = 0;  // every step in the Gauss-Seidel phase, where multiple rounding acts
  o.multiple_rounding_threshold = threshold;
  return o;
}

TEST(MultipleRounding, SameIntegersAsGreedyWhereUnambiguous) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const RingProblem rp = ring_problem(400, 400, 0.05, seed);
    const auto greedy = lq::solve_mixed_integer(rp.problem, gauss_seidel_only(0));
    const auto multiple = lq::solve_mixed_integer(rp.problem, gauss_seidel_only(0.2));
    for (size_t k = 0; k < rp.z.size(); ++k) {
      const int i = rp.problem.integer_variables[k];
      ASSERT_EQ(greedy.x[i], rp.z[k]) << "seed " << seed << ", integer " << k;
      ASSERT_EQ(multiple.x[i], greedy.x[i]) << "seed " << seed << ", integer " << k;
    }
    // Same integers: the continuous variables have the same optimum.
    EXPECT_NEAR((multiple.x - greedy.x).lpNorm<Eigen::Infinity>(), 0.0, 1e-9);
    EXPECT_EQ(greedy.rounding_steps, 400);
    EXPECT_LT(multiple.rounding_steps, 10) << "every value is within the threshold: a few batches";
  }
}

TEST(MultipleRounding, AmbiguousValuesStillRoundOnePerStep) {
  // Noise up to 0.45: many values are farther than the threshold from an integer. They are
  // rounded greedily; the result is integral and, on this weakly coupled ring, still z.
  const RingProblem rp = ring_problem(300, 300, 0.45, 7);
  int ambiguous = 0;
  const Eigen::VectorXd relaxed = Eigen::VectorXd(
      Eigen::SimplicialLDLT<SpMat>(rp.problem.H).solve(rp.problem.g));
  for (int i : rp.problem.integer_variables)
    if (std::abs(std::round(relaxed[i]) - relaxed[i]) > 0.1) ++ambiguous;
  ASSERT_GT(ambiguous, 50);
  const auto greedy = lq::solve_mixed_integer(rp.problem, gauss_seidel_only(0));
  const auto multiple = lq::solve_mixed_integer(rp.problem, gauss_seidel_only(0.1));
  for (int i : rp.problem.integer_variables) {
    ASSERT_EQ(multiple.x[i], std::round(multiple.x[i]));
    ASSERT_EQ(multiple.x[i], greedy.x[i]) << "integer variable " << i;
  }
  EXPECT_GE(multiple.rounding_steps, ambiguous / 2) << "ambiguous values are not batched";
  EXPECT_LT(multiple.rounding_steps, greedy.rounding_steps);
}

TEST(MultipleRounding, ThresholdOutsideTheUnitIntervalHalfIsRefused) {
  const RingProblem rp = ring_problem(4, 4, 0.05, 1);
  for (double bad : {-0.1, 0.6, std::nan("")})
    EXPECT_THROW(lq::solve_mixed_integer(rp.problem, gauss_seidel_only(bad)), lq::InputError) << bad;
}

}  // namespace
