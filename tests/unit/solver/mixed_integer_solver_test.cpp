#include "lq/solver/mixed_integer_solver.h"

#include <chrono>
#include <ctime>
#include <iostream>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "lq/util/errors.h"

namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Trip = Eigen::Triplet<double>;
using lq::MixedIntegerOptions;
using lq::MixedIntegerProblem;
using lq::MixedIntegerResult;

SpMat make(int m, int n, const std::vector<Trip>& t) {
  SpMat M(m, n);
  M.setFromTriplets(t.begin(), t.end());
  return M;
}

double energy(const MixedIntegerProblem& p, const Eigen::VectorXd& x) {
  return 0.5 * x.dot(p.H * x) - p.g.dot(x);
}

// Continuous optimum subject to C x = d and x_I = z, by a dense KKT system solved with full
// pivoting (independent of the code under test). Returns +inf if the KKT system is inconsistent.
double dense_constrained_optimum(const MixedIntegerProblem& p, const std::vector<int>& I,
                                 const std::vector<double>& z, Eigen::VectorXd* x_out = nullptr) {
  const int n = static_cast<int>(p.H.rows());
  const int m = static_cast<int>(p.C.rows()) + static_cast<int>(I.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + m);
  K.topLeftCorner(n, n) = Eigen::MatrixXd(p.H);
  rhs.head(n) = p.g;
  Eigen::MatrixXd Cd = Eigen::MatrixXd::Zero(m, n);
  if (p.C.rows() > 0) Cd.topRows(p.C.rows()) = Eigen::MatrixXd(p.C);
  for (size_t k = 0; k < I.size(); ++k) Cd(p.C.rows() + k, I[k]) = 1.0;
  K.topRightCorner(n, m) = Cd.transpose();
  K.bottomLeftCorner(m, n) = Cd;
  if (p.C.rows() > 0) rhs.segment(n, p.C.rows()) = p.d;
  for (size_t k = 0; k < I.size(); ++k) rhs[n + p.C.rows() + k] = z[k];
  Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
  Eigen::VectorXd sol = lu.solve(rhs);
  if ((K * sol - rhs).norm() > 1e-8 * (1 + rhs.norm())) return std::numeric_limits<double>::infinity();
  Eigen::VectorXd x = sol.head(n);
  if (x_out) *x_out = x;
  return energy(p, x);
}

// Minimum over all integer assignments within `radius` of the rounded relaxed optimum.
double brute_force_optimum(const MixedIntegerProblem& p, int radius) {
  const std::vector<int>& I = p.integer_variables;
  Eigen::VectorXd relaxed;
  dense_constrained_optimum(p, {}, {}, &relaxed);
  std::vector<double> lo(I.size()), z(I.size());
  for (size_t k = 0; k < I.size(); ++k) z[k] = lo[k] = std::round(relaxed[I[k]]) - radius;
  double best = std::numeric_limits<double>::infinity();
  while (true) {
    best = std::min(best, dense_constrained_optimum(p, I, z));
    size_t k = 0;
    while (k < z.size() && z[k] == lo[k] + 2 * radius) {
      z[k] = lo[k];
      ++k;
    }
    if (k == z.size()) break;
    z[k] += 1;
  }
  return best;
}

void expect_integral(const MixedIntegerProblem& p, const MixedIntegerResult& r, const char* what) {
  for (int i : p.integer_variables)
    EXPECT_EQ(r.x[i], std::round(r.x[i])) << what << ": x" << i << " = " << r.x[i] << " not integral";
}

// The continuous variables must be optimal given the integer values the solver chose.
void expect_continuous_optimal(const MixedIntegerProblem& p, const MixedIntegerResult& r, const char* what) {
  std::vector<double> z;
  for (int i : p.integer_variables) z.push_back(r.x[i]);
  Eigen::VectorXd x;
  double e = dense_constrained_optimum(p, p.integer_variables, z, &x);
  EXPECT_NEAR(r.energy, e, 1e-9 * (1 + std::abs(e))) << what;
}

// Random symmetric positive definite sparse-ish matrix: A = B^T B + shift I.
SpMat random_spd(int n, double density, double shift, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), coin(0, 1);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i == j || coin(rng) < density) B(i, j) = u(rng);
  Eigen::MatrixXd A = B.transpose() * B + shift * Eigen::MatrixXd::Identity(n, n);
  return A.sparseView();
}

// Weighted path Laplacian on n nodes plus `anchor` on the diagonal of node 0.
SpMat chain_laplacian(int n, double anchor) {
  std::vector<Trip> t;
  for (int i = 0; i + 1 < n; ++i) {
    double w = 1.0 + 0.5 * std::sin(0.1 * i);
    t.emplace_back(i, i, w);
    t.emplace_back(i + 1, i + 1, w);
    t.emplace_back(i, i + 1, -w);
    t.emplace_back(i + 1, i, -w);
  }
  if (anchor != 0) t.emplace_back(0, 0, anchor);
  return make(n, n, t);
}

TEST(MixedIntegerSolver, NoIntegersNoConstraintsIsOneSolve) {
  MixedIntegerProblem p;
  p.H = random_spd(12, 0.3, 0.5, 1);
  p.g = Eigen::VectorXd::LinSpaced(12, -1, 2);
  MixedIntegerResult r = lq::solve_mixed_integer(p);
  Eigen::VectorXd x = Eigen::MatrixXd(p.H).llt().solve(p.g);
  EXPECT_LT((r.x - x).lpNorm<Eigen::Infinity>(), 1e-10);
  EXPECT_EQ(r.full_solves, 1);
  EXPECT_EQ(r.rounding_steps, 0);
  EXPECT_NEAR(r.energy, r.relaxed_energy, 1e-12);
  EXPECT_FALSE(r.regularized);
}

TEST(MixedIntegerSolver, SeparableProblemRoundsToNearest) {
  // E = sum_i h_i/2 (x_i - c_i)^2: the greedy rounding is optimal, x_i = round(c_i).
  const int n = 9;
  std::vector<Trip> t;
  Eigen::VectorXd c(n);
  c << 0.4, -1.6, 2.5001, 3.49, -0.51, 7.2, 0.0, 1.7, -2.2;
  MixedIntegerProblem p;
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, 1.0 + i);
  p.H = make(n, n, t);
  p.g = Eigen::VectorXd(n);
  for (int i = 0; i < n; ++i) p.g[i] = (1.0 + i) * c[i];
  for (int i = 0; i < n; i += 2) p.integer_variables.push_back(i);
  for (int dense_limit : {0, 1000}) {
    MixedIntegerOptions o;
    o.dense_rounding_limit = dense_limit;
    MixedIntegerResult r = lq::solve_mixed_integer(p, o);
    for (int i = 0; i < n; ++i) {
      double expect = i % 2 == 0 ? std::round(c[i]) : c[i];
      EXPECT_NEAR(r.x[i], expect, 1e-12) << "x" << i << ", dense limit " << dense_limit;
    }
    EXPECT_EQ(r.rounding_steps, 5);
  }
}

TEST(MixedIntegerSolver, AllIntegerSeparableMatchesBruteForce) {
  MixedIntegerProblem p;
  p.H = make(3, 3, {{0, 0, 2}, {1, 1, 1}, {2, 2, 5}});
  p.g = Eigen::Vector3d(2 * 1.3, -0.7, 5 * 2.6);
  p.integer_variables = {0, 1, 2};
  MixedIntegerResult r = lq::solve_mixed_integer(p);
  EXPECT_EQ(r.x, Eigen::Vector3d(1, -1, 3));
  EXPECT_NEAR(r.energy, brute_force_optimum(p, 4), 1e-12);
}

TEST(MixedIntegerSolver, CoupledProblemsAreConsistent) {
  // Coupled random problems: greedy is not guaranteed optimal, so check what must hold: integral,
  // continuous part optimal for the chosen integers, energy between the relaxed bound and the
  // brute-force optimum plus a slack, and the exact dense phase agreeing with exact re-solves.
  for (unsigned seed = 1; seed <= 6; ++seed) {
    MixedIntegerProblem p;
    p.H = random_spd(7, 0.4, 1.0, seed);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-3, 3);
    p.g = Eigen::VectorXd(7);
    for (int i = 0; i < 7; ++i) p.g[i] = u(rng);
    p.integer_variables = {0, 2, 3, 5};
    double best = brute_force_optimum(p, 4);
    MixedIntegerOptions dense;
    dense.rounding_cost = lq::RoundingCost::Distance;
    MixedIntegerOptions resolve = dense;
    resolve.dense_rounding_limit = 0;
    resolve.local_updates = false;  // exact re-solve after every step
    MixedIntegerResult rd = lq::solve_mixed_integer(p, dense);
    MixedIntegerResult rr = lq::solve_mixed_integer(p, resolve);
    std::string tag = "seed " + std::to_string(seed);
    expect_integral(p, rd, tag.c_str());
    expect_continuous_optimal(p, rd, tag.c_str());
    expect_continuous_optimal(p, rr, tag.c_str());
    EXPECT_GE(rd.energy, best - 1e-9) << tag;
    EXPECT_GE(best, rd.relaxed_energy - 1e-9) << tag;
    EXPECT_LT((rd.x - rr.x).lpNorm<Eigen::Infinity>(), 1e-8)
        << tag << ": the dense phase must reproduce exact greedy re-solves";
    // Energy-aware costs: also valid.
    MixedIntegerResult re = lq::solve_mixed_integer(p);
    expect_integral(p, re, tag.c_str());
    expect_continuous_optimal(p, re, tag.c_str());
    EXPECT_GE(re.energy, best - 1e-9) << tag;
  }
}

TEST(MixedIntegerSolver, ExactCostFindsTheOptimumOnTwoCoupledIntegers) {
  // Greedy with exact conditional energies is optimal when fixing the first integer leaves a
  // one-dimensional problem: there the second rounding is exactly optimal, and the first pick is
  // the cheaper of two candidates, checked against brute force on a few instances.
  int optimal = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    MixedIntegerProblem p;
    p.H = random_spd(4, 0.5, 0.2, 100 + seed);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-4, 4);
    p.g = Eigen::VectorXd(4);
    for (int i = 0; i < 4; ++i) p.g[i] = u(rng);
    p.integer_variables = {1, 3};
    MixedIntegerResult r = lq::solve_mixed_integer(p);
    double best = brute_force_optimum(p, 5);
    EXPECT_GE(r.energy, best - 1e-9);
    optimal += r.energy <= best + 1e-9;
  }
  EXPECT_GE(optimal, 7) << "greedy rounding should find the optimum on most tiny instances";
}

TEST(MixedIntegerSolver, ConstraintsHoldWithIntegerTranslations) {
  // A 1-D "seam": u0..u4 and w0..w4 two chains with smoothness energy, glued by w_k = u_k + t,
  // t integer; w2 pinned to 0.3 and u0 pinned to 0; a data term pulls w4 to 2.9 and u4 to 1.2.
  // The energy prefers t = w4 - u4 ~ 1.7 -> 2 but the pins force w2 - u2 = t.
  const int n = 11;  // u: 0..4, w: 5..9, t: 10
  std::vector<Trip> h;
  auto spring = [&](int a, int b, double w) {
    h.emplace_back(a, a, w);
    h.emplace_back(b, b, w);
    h.emplace_back(a, b, -w);
    h.emplace_back(b, a, -w);
  };
  for (int k = 0; k < 4; ++k) {
    spring(k, k + 1, 1.0);
    spring(5 + k, 6 + k, 1.0);
  }
  h.emplace_back(4, 4, 1.0);
  h.emplace_back(9, 9, 1.0);
  MixedIntegerProblem p;
  p.H = make(n, n, h);
  p.g = Eigen::VectorXd::Zero(n);
  p.g[4] = 1.2;
  p.g[9] = 2.9;
  std::vector<Trip> c;
  for (int k = 0; k < 5; ++k) {
    c.emplace_back(k, 5 + k, 1.0);
    c.emplace_back(k, k, -1.0);
    c.emplace_back(k, 10, -1.0);
  }
  c.emplace_back(5, 0, 1.0);  // u0 = 0
  c.emplace_back(6, 7, 1.0);  // w2 = 0.3
  p.C = make(7, n, c);
  p.d = Eigen::VectorXd::Zero(7);
  p.d[6] = 0.3;
  p.integer_variables = {10};
  MixedIntegerResult r = lq::solve_mixed_integer(p);
  EXPECT_LE(r.max_constraint_residual, 1e-9);
  EXPECT_EQ(r.x[10], std::round(r.x[10]));
  EXPECT_NEAR(r.energy, brute_force_optimum(p, 4), 1e-9);
  expect_continuous_optimal(p, r, "seam");
  EXPECT_EQ(r.integer_free, 1) << "the translation must not be eliminated";
  EXPECT_EQ(r.redundant_constraints, 0);
}

TEST(MixedIntegerSolver, EliminatedIntegerStaysIntegral) {
  // t2 = t0 - t1 (integers only, one of them eliminated), plus continuous x3 coupled to all.
  MixedIntegerProblem p;
  p.H = random_spd(4, 0.6, 0.5, 7);
  p.g = Eigen::Vector4d(1.3, -2.2, 0.7, 0.4);
  p.C = make(1, 4, {{0, 2, 1}, {0, 0, -1}, {0, 1, 1}});
  p.d = Eigen::VectorXd::Zero(1);
  p.integer_variables = {0, 1, 2};
  MixedIntegerResult r = lq::solve_mixed_integer(p);
  expect_integral(p, r, "eliminated integer");
  EXPECT_EQ(r.integer_eliminated, 1);
  EXPECT_LE(r.max_constraint_residual, 1e-12);
  EXPECT_GE(r.energy, brute_force_optimum(p, 4) - 1e-9);
  expect_continuous_optimal(p, r, "eliminated integer");
}

TEST(MixedIntegerSolver, RedundantConstraintsAreDroppedAndCounted) {
  MixedIntegerProblem p;
  p.H = random_spd(6, 0.4, 0.5, 3);
  p.g = Eigen::VectorXd::LinSpaced(6, -2, 3);
  p.C = make(2, 6, {{0, 0, 1}, {0, 1, 1}, {1, 2, 1}, {1, 3, -2}});
  p.d = Eigen::Vector2d(0.5, 1.0);
  p.integer_variables = {4, 5};
  MixedIntegerResult base = lq::solve_mixed_integer(p);
  MixedIntegerProblem q = p;
  // Add row0 + row1, 3 * row1 and a duplicate of row0.
  q.C = make(5, 6, {{0, 0, 1}, {0, 1, 1}, {1, 2, 1}, {1, 3, -2}, {2, 0, 1}, {2, 1, 1}, {2, 2, 1},
                    {2, 3, -2}, {3, 2, 3}, {3, 3, -6}, {4, 0, 1}, {4, 1, 1}});
  q.d = Eigen::VectorXd(5);
  q.d << 0.5, 1.0, 1.5, 3.0, 0.5;
  MixedIntegerResult r = lq::solve_mixed_integer(q);
  EXPECT_EQ(r.redundant_constraints, 3);
  EXPECT_LE(r.max_constraint_residual, 1e-9);
  EXPECT_LT((r.x - base.x).lpNorm<Eigen::Infinity>(), 1e-10);
}

TEST(MixedIntegerSolver, InconsistentConstraintsThrow) {
  MixedIntegerProblem p;
  p.H = random_spd(3, 0.5, 0.5, 2);
  p.g = Eigen::Vector3d(1, 2, 3);
  p.C = make(2, 3, {{0, 0, 1}, {0, 1, 1}, {1, 0, 2}, {1, 1, 2}});
  p.d = Eigen::Vector2d(1, 3);
  EXPECT_THROW(lq::solve_mixed_integer(p), lq::SolverError);
}

TEST(MixedIntegerSolver, SemiDefiniteEnergyFixedByPin) {
  // A path Laplacian (null space: constants) pinned by x0 = 0.25, with data pulling x5.
  MixedIntegerProblem p;
  p.H = chain_laplacian(8, 0.0);
  p.g = Eigen::VectorXd::Zero(8);
  p.g[5] = 1.0;
  p.g[2] = -1.0;
  p.C = make(1, 8, {{0, 0, 1}});
  p.d = Eigen::VectorXd::Constant(1, 0.25);
  p.integer_variables = {4};
  MixedIntegerResult r = lq::solve_mixed_integer(p);
  EXPECT_FALSE(r.regularized);
  EXPECT_NEAR(r.x[0], 0.25, 1e-12);
  expect_integral(p, r, "pinned");
  expect_continuous_optimal(p, r, "pinned");
}

TEST(MixedIntegerSolver, UnfixedNullSpaceIsRegularizedToTheStart) {
  // Two chains: the first pinned by a constraint, the second free (a constant shift costs
  // nothing and g is orthogonal to it). Documented behaviour: regularized, the free component
  // takes the minimizer nearest 0, i.e. zero mean.
  const int n = 10;
  SpMat L1 = chain_laplacian(5, 0.0);
  std::vector<Trip> t;
  for (int k = 0; k < L1.outerSize(); ++k)
    for (SpMat::InnerIterator it(L1, k); it; ++it) {
      t.emplace_back(it.row(), it.col(), it.value());
      t.emplace_back(5 + it.row(), 5 + it.col(), it.value());
    }
  MixedIntegerProblem p;
  p.H = make(n, n, t);
  p.g = Eigen::VectorXd::Zero(n);
  p.g[6] = 1.0;
  p.g[8] = -1.0;  // sums to zero on the free chain
  p.g[3] = 0.5;
  p.C = make(1, n, {{0, 1, 1}});
  p.d = Eigen::VectorXd::Constant(1, 2.0);
  p.integer_variables = {2};
  MixedIntegerResult r = lq::solve_mixed_integer(p);
  EXPECT_TRUE(r.regularized);
  EXPECT_NEAR(r.x.segment(5, 5).mean(), 0.0, 1e-7);
  Eigen::VectorXd grad = p.H * r.x - p.g;
  EXPECT_LT(grad.segment(5, 5).lpNorm<Eigen::Infinity>(), 1e-8) << "free chain must be optimal";
  expect_continuous_optimal(p, r, "two chains");
}

TEST(MixedIntegerSolver, UnboundedEnergyThrows) {
  MixedIntegerProblem p;
  p.H = chain_laplacian(6, 0.0);
  p.g = Eigen::VectorXd::Ones(6);  // pushes the free constant mode to infinity
  EXPECT_THROW(lq::solve_mixed_integer(p), lq::SolverError);
}

TEST(MixedIntegerSolver, ZeroEnergyVariablesAreZero) {
  MixedIntegerProblem p;
  p.H = make(3, 3, {{0, 0, 2.0}});
  p.g = Eigen::Vector3d(3.4, 0, 0);
  p.integer_variables = {0, 1};
  MixedIntegerResult r = lq::solve_mixed_integer(p);
  EXPECT_EQ(r.x, Eigen::Vector3d(2, 0, 0));  // 1.7 rounds to 2
  EXPECT_EQ(r.zero_energy_variables, 2);
  EXPECT_FALSE(r.regularized);
}

TEST(MixedIntegerSolver, DirectRoundingRoundsTheRelaxedSolution) {
  MixedIntegerProblem p;
  p.H = random_spd(8, 0.4, 0.3, 9);
  p.g = Eigen::VectorXd::LinSpaced(8, -3, 4);
  p.integer_variables = {0, 3, 6};
  Eigen::VectorXd relaxed = Eigen::MatrixXd(p.H).llt().solve(p.g);
  MixedIntegerOptions o;
  o.direct_rounding = true;
  MixedIntegerResult r = lq::solve_mixed_integer(p, o);
  for (int i : p.integer_variables) EXPECT_EQ(r.x[i], std::round(relaxed[i])) << "x" << i;
  EXPECT_EQ(r.rounding_steps, 1);
  expect_continuous_optimal(p, r, "direct");
}

TEST(MixedIntegerSolver, SeveralVariablesPerStep) {
  MixedIntegerProblem p;
  p.H = random_spd(12, 0.3, 0.3, 4);
  p.g = Eigen::VectorXd::LinSpaced(12, -5, 5);
  for (int i = 0; i < 12; i += 2) p.integer_variables.push_back(i);
  for (int dense_limit : {0, 100}) {
    MixedIntegerOptions o;
    o.variables_per_step = 4;
    o.dense_rounding_limit = dense_limit;
    MixedIntegerResult r = lq::solve_mixed_integer(p, o);
    EXPECT_EQ(r.rounding_steps, 2) << "6 integers, 4 per step";
    expect_integral(p, r, "4 per step");
    expect_continuous_optimal(p, r, "4 per step");
  }
}

TEST(MixedIntegerSolver, CancelledByProgress) {
  MixedIntegerProblem p;
  p.H = random_spd(6, 0.4, 0.3, 4);
  p.g = Eigen::VectorXd::Ones(6);
  p.integer_variables = {0, 1, 2};
  lq::Progress stop = [](double, const std::string& phase) { return phase != "mixed-integer rounding"; };
  EXPECT_THROW(lq::solve_mixed_integer(p, {}, stop), lq::Cancelled);
}

TEST(MixedIntegerSolver, RejectsBadInput) {
  MixedIntegerProblem p;
  p.H = make(2, 2, {{0, 0, 1}, {1, 1, 1}, {0, 1, 0.5}});  // not symmetric
  p.g = Eigen::Vector2d(1, 1);
  EXPECT_THROW(lq::solve_mixed_integer(p), lq::InputError);
  p.H = make(2, 2, {{0, 0, 1}, {1, 1, 1}});
  p.integer_variables = {2};
  EXPECT_THROW(lq::solve_mixed_integer(p), lq::InputError);
  p.integer_variables = {};
  p.g = Eigen::Vector3d(1, 1, 1);
  EXPECT_THROW(lq::solve_mixed_integer(p), lq::InputError);
}

// A long chain pinned at one end, with a smooth target and integer variables spread along it.
MixedIntegerProblem long_chain(int n, int integers) {
  MixedIntegerProblem p;
  std::vector<Trip> t;
  for (int i = 0; i + 1 < n; ++i) {
    t.emplace_back(i, i, 1.0);
    t.emplace_back(i + 1, i + 1, 1.0);
    t.emplace_back(i, i + 1, -1.0);
    t.emplace_back(i + 1, i, -1.0);
  }
  // Data term 0.01 (x_i - f_i)^2 with f a slow sine of amplitude 20.
  p.g = Eigen::VectorXd(n);
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 0.01);
    p.g[i] = 0.01 * 20 * std::sin(6.0 * i / n) + 0.3;
  }
  p.H = make(n, n, t);
  p.C = make(1, n, {{0, 0, 1}});
  p.d = Eigen::VectorXd::Constant(1, 0.3);
  for (int k = 0; k < integers; ++k) p.integer_variables.push_back(1 + (k * (n - 2)) / integers);
  return p;
}

// The MIQ cross-field problem on a w by h grid of "faces": an angle theta per face, an integer
// period jump p per dual edge outside a spanning tree (the tree's jumps are 0 and not variables),
// E = sum_e (theta_i + kappa_e + pi/2 p_e - theta_j)^2, theta_0 pinned by a constraint. kappa is
// a smooth rotation plus noise, so the relaxed optimum is 0 and everything happens in rounding.
MixedIntegerProblem field_like(int w, int h, unsigned seed) {
  const int faces = w * h;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-0.4, 0.4);
  struct Edge {
    int i, j;
    double kappa;
    bool tree;
  };
  std::vector<Edge> edges;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int i = y * w + x;
      // Tree: the first row plus every vertical edge (a comb), as a BFS tree would be.
      if (x + 1 < w) edges.push_back({i, i + 1, 0.3 * std::sin(0.2 * y) + noise(rng), y == 0});
      if (y + 1 < h) edges.push_back({i, i + w, 0.3 * std::cos(0.15 * x) + noise(rng), true});
    }
  int n = faces;
  std::vector<int> pvar(edges.size(), -1);
  for (size_t e = 0; e < edges.size(); ++e)
    if (!edges[e].tree) pvar[e] = n++;
  std::vector<Trip> t;
  MixedIntegerProblem p;
  p.g = Eigen::VectorXd::Zero(n);
  const double q = M_PI / 2;
  for (size_t e = 0; e < edges.size(); ++e) {
    // residual r = theta_i - theta_j + q p + kappa = a^T x + kappa
    std::vector<std::pair<int, double>> a = {{edges[e].i, 1.0}, {edges[e].j, -1.0}};
    if (pvar[e] >= 0) a.push_back({pvar[e], q});
    for (auto [u, cu] : a) {
      p.g[u] -= cu * edges[e].kappa;
      for (auto [v, cv] : a) t.emplace_back(u, v, cu * cv);
    }
  }
  p.H = make(n, n, t);
  p.C = make(1, n, {{0, 0, 1}});
  p.d = Eigen::VectorXd::Zero(1);
  for (int v = faces; v < n; ++v) p.integer_variables.push_back(v);
  return p;
}

// Correctness at scale only: the printed times are for reading, speed is measured in tests/bench.
void check_large(const MixedIntegerProblem& p, const MixedIntegerOptions& o, const char* what,
                 std::vector<int> pinned = {0}) {
  auto t0 = std::chrono::steady_clock::now();
  std::clock_t c0 = std::clock();
  MixedIntegerResult r = lq::solve_mixed_integer(p, o);
  double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "[          ] " << what << ": n=" << p.H.rows() << " integers=" << p.integer_variables.size()
            << " cpu " << cpu << " s (wall " << s << " s; elim " << r.seconds_elimination << ", relaxed "
            << r.seconds_relaxed << ", rounding " << r.seconds_rounding << "), steps " << r.rounding_steps
            << ", full solves " << r.full_solves << ", local " << r.local_solves << ", dense steps "
            << r.dense_steps << ", GS updates " << r.gauss_seidel_updates << ", E " << r.energy
            << " (relaxed " << r.relaxed_energy << ")\n";
  expect_integral(p, r, what);
  EXPECT_LE(r.max_constraint_residual, 1e-9) << what;
  EXPECT_GE(r.energy, r.relaxed_energy - 1e-9 * (1 + std::abs(r.relaxed_energy))) << what;
  // Continuous optimality given the integers: the gradient vanishes off the fixed variables.
  Eigen::VectorXd grad = p.H * r.x - p.g;
  std::vector<char> fixed(p.H.rows(), 0);
  for (int i : pinned) fixed[i] = 1;
  for (int i : p.integer_variables) fixed[i] = 1;
  double worst = 0;
  for (int i = 0; i < grad.size(); ++i)
    if (!fixed[i]) worst = std::max(worst, std::abs(grad[i]));
  EXPECT_LT(worst, 1e-8) << what << ": continuous variables not optimal";
}

// A parametrization-like problem: u per vertex of a w by w grid fitting a target gradient, a
// seam along the middle column whose twin vertices satisfy twin = u + t_s (t_s an integer
// translation per seam segment), u_0 pinned, and `positions` vertices with integer u (the
// singularity positions of lq-param). Returns the problem and the variables touched by
// constraints (their gradient holds constraint forces).
MixedIntegerProblem param_like(int w, int segments, int positions, std::vector<int>* constrained) {
  const int nv = w * w;
  const int seam = w / 2;
  int n = nv;
  std::vector<int> twin(w);
  for (int y = 0; y < w; ++y) twin[y] = n++;
  std::vector<int> tvar(segments);
  for (int k = 0; k < segments; ++k) tvar[k] = n++;
  MixedIntegerProblem p;
  p.g = Eigen::VectorXd::Zero(n);
  std::vector<Trip> t;
  auto term = [&](int a, int b, double target, double wgt) {  // wgt/2 (u_b - u_a - target)^2
    t.emplace_back(a, a, wgt);
    t.emplace_back(b, b, wgt);
    t.emplace_back(a, b, -wgt);
    t.emplace_back(b, a, -wgt);
    p.g[b] += wgt * target;
    p.g[a] -= wgt * target;
  };
  for (int y = 0; y < w; ++y)
    for (int x = 0; x < w; ++x) {
      int i = y * w + x;
      if (x + 1 < w) term(x == seam ? twin[y] : i, i + 1, 0.137 + 0.02 * std::sin(0.05 * y), 1.0);
      if (y + 1 < w) term(i, i + w, 0.05 * std::cos(0.03 * x), 1.0);
    }
  p.H = make(n, n, t);
  std::vector<Trip> c;
  int row = 0;
  for (int y = 0; y < w; ++y, ++row) {
    int u = y * w + seam;
    c.emplace_back(row, twin[y], 1.0);
    c.emplace_back(row, u, -1.0);
    c.emplace_back(row, tvar[std::min(segments - 1, y * segments / w)], -1.0);
    constrained->insert(constrained->end(), {u, twin[y]});
  }
  c.emplace_back(row++, 0, 1.0);
  constrained->push_back(0);
  p.C = make(row, n, c);
  p.d = Eigen::VectorXd::Zero(row);
  p.integer_variables = tvar;
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> vert(1, nv - 1);
  for (int k = 0; k < positions; ++k) p.integer_variables.push_back(vert(rng));
  constrained->insert(constrained->end(), tvar.begin(), tvar.end());
  return p;
}

TEST(MixedIntegerSolverLarge, ParamLike100kDensePhase) {
  std::vector<int> constrained;
  MixedIntegerProblem p = param_like(316, 10, 300, &constrained);
  check_large(p, {}, "param-like 316x316, 10 translations + 300 positions", constrained);
}

TEST(MixedIntegerSolver, BackendsAgree) {
  std::vector<int> constrained;
  MixedIntegerProblem p = param_like(30, 3, 12, &constrained);
  MixedIntegerOptions a, b;
  a.linear_solver = lq::SparseCholesky::Backend::Cholmod;
  b.linear_solver = lq::SparseCholesky::Backend::Eigen;
  MixedIntegerResult ra = lq::solve_mixed_integer(p, a);
  MixedIntegerResult rb = lq::solve_mixed_integer(p, b);
  EXPECT_LT((ra.x - rb.x).lpNorm<Eigen::Infinity>(), 1e-8);
  EXPECT_LE(ra.max_constraint_residual, 1e-9);
  EXPECT_LE(rb.max_constraint_residual, 1e-9);
}

TEST(MixedIntegerSolver, FieldWithoutPinIsRegularizedAndMatchesPinned) {
  // A cross field with no constraint at all: rotating every cross costs nothing, so the reduced
  // system is singular. The period jumps do not see that rotation: the result must be the pinned
  // one up to a global rotation of theta.
  MixedIntegerProblem pinned = field_like(10, 10, 3);
  MixedIntegerProblem free = pinned;
  free.C.resize(0, free.H.cols());
  free.d.resize(0);
  for (int dense_limit : {0, 1000}) {
    MixedIntegerOptions o;
    o.dense_rounding_limit = dense_limit;
    o.local_tolerance = 1e-9;  // compare runs tightly
    MixedIntegerResult a = lq::solve_mixed_integer(pinned, o);
    MixedIntegerResult b = lq::solve_mixed_integer(free, o);
    EXPECT_FALSE(a.regularized);
    EXPECT_TRUE(b.regularized);
    EXPECT_NEAR(a.energy, b.energy, 1e-6) << "dense limit " << dense_limit;
    int differ = 0;
    for (int i : pinned.integer_variables) differ += a.x[i] != b.x[i];
    EXPECT_EQ(differ, 0) << "dense limit " << dense_limit;
    const double shift = b.x[0] - a.x[0];
    for (int f = 0; f < 100; ++f) EXPECT_NEAR(b.x[f] - a.x[f], shift, 1e-6) << "face " << f;
  }
}

TEST(MixedIntegerSolverLarge, ChainDensePhase) {
  // A long thin elimination tree: inverse_block goes through dense solves.
  MixedIntegerProblem p = long_chain(100000, 100);
  check_large(p, {}, "chain 1e5, 100 integers, dense phase");
}

TEST(MixedIntegerSolverLarge, FieldLikeGaussSeidelThenDense) {
  MixedIntegerProblem p = field_like(80, 80, 1);
  MixedIntegerOptions o;
  o.dense_rounding_limit = 500;
  check_large(p, o, "field-like 80x80");
}

TEST(MixedIntegerSolverLarge, FieldLikeGaussSeidelMatchesExactOnSmallGrid) {
  // On a small field problem, the local Gauss-Seidel updates must lead to the same rounding as
  // exact re-solves after each step (same cost function), up to near-ties.
  MixedIntegerProblem p = field_like(12, 12, 2);
  MixedIntegerOptions gs;
  gs.dense_rounding_limit = 0;
  MixedIntegerOptions exact = gs;
  exact.local_updates = false;
  MixedIntegerOptions dense;
  dense.dense_rounding_limit = 100000;
  MixedIntegerResult a = lq::solve_mixed_integer(p, gs);
  MixedIntegerResult b = lq::solve_mixed_integer(p, exact);
  MixedIntegerResult c = lq::solve_mixed_integer(p, dense);
  EXPECT_GT(a.local_solves, a.rounding_steps / 2) << "Gauss-Seidel should settle most steps";
  const double ea = a.energy - a.relaxed_energy, eb = b.energy - b.relaxed_energy,
               ec = c.energy - c.relaxed_energy;
  EXPECT_GT(eb, 0);
  EXPECT_LT(std::abs(ea - eb), 0.05 * eb) << "GS " << ea << " vs exact re-solves " << eb;
  EXPECT_LT(std::abs(ec - eb), 0.05 * eb) << "dense exact-cost greedy " << ec << " vs " << eb;
  expect_continuous_optimal(p, a, "field 12x12");
}

}  // namespace

namespace {

// Separable problem E = sum_i 1/2 (x_i - c_i)^2, all integer: plain greedy gives round(c).
MixedIntegerProblem separable_integers(const std::vector<double>& c) {
  const int n = static_cast<int>(c.size());
  std::vector<Trip> t;
  MixedIntegerProblem p;
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, 1.0);
  p.H = make(n, n, t);
  p.g = Eigen::Map<const Eigen::VectorXd>(c.data(), n);
  for (int i = 0; i < n; ++i) p.integer_variables.push_back(i);
  return p;
}

TEST(MixedIntegerRoundingCheck, RejectedNearestTakesTheOtherNeighbour) {
  // Relaxed (0.3, 0.2): x1 is the cheaper one and goes to 0; x0's nearest, 0, equals x1, which
  // the check forbids, so x0 takes its other neighbour, 1.
  const MixedIntegerProblem p = separable_integers({0.3, 0.2});
  for (int dense_limit : {0, 1000}) {
    MixedIntegerOptions o;
    o.dense_rounding_limit = dense_limit;
    o.check.watched = {{{0, 1.0}}, {{1, 1.0}}};
    int calls = 0;
    o.check.violations = [&calls](const std::vector<double>& x) {
      ++calls;
      return x[0] == x[1] ? 1 : 0;  // NaN never equals anything
    };
    const MixedIntegerResult r = lq::solve_mixed_integer(p, o);
    EXPECT_EQ(r.x[1], 0) << "dense limit " << dense_limit;
    EXPECT_EQ(r.x[0], 1) << "dense limit " << dense_limit;
    EXPECT_EQ(r.check_rejections, 1);
    EXPECT_EQ(r.check_violations, 0);
    EXPECT_GT(calls, 0);
  }
}

TEST(MixedIntegerRoundingCheck, WatchedEliminatedVariableIsSeenOnceDetermined) {
  // x2 = x0 + x1 is eliminated; the check forbids x2 == 1. Relaxed: x0 = 0.6, x1 = 0.3 (the
  // energy pulls x2 towards 0.9). x1 rounds first to 0; x0's nearest, 1, gives x2 = 1: rejected,
  // x0 = 0.
  MixedIntegerProblem p = separable_integers({0.6, 0.3, 0.0});
  p.H = make(3, 3, {{0, 0, 1.0}, {1, 1, 1.0}, {2, 2, 0.0}});
  p.C = make(1, 3, {{0, 0, 1.0}, {0, 1, 1.0}, {0, 2, -1.0}});
  p.d = Eigen::VectorXd::Zero(1);
  p.integer_variables = {0, 1};
  MixedIntegerOptions o;
  o.check.watched = {{{2, 1.0}}};
  o.check.violations = [](const std::vector<double>& x) { return x[0] == 1 ? 1 : 0; };
  const MixedIntegerResult r = lq::solve_mixed_integer(p, o);
  EXPECT_EQ(r.x[1], 0);
  EXPECT_EQ(r.x[0], 0);
  EXPECT_EQ(r.x[2], 0);
  EXPECT_EQ(r.check_rejections, 1);
}

TEST(MixedIntegerRoundingCheck, ACheckThatNeverRejectsLeavesTheGreedyResultUnchanged) {
  std::vector<int> constrained;
  const MixedIntegerProblem p = param_like(40, 4, 30, &constrained);
  for (int dense_limit : {0, 1000}) {
    MixedIntegerOptions plain;
    plain.dense_rounding_limit = dense_limit;
    MixedIntegerOptions checked = plain;
    for (int i = 0; i + 1 < static_cast<int>(p.H.rows()); i += 3) checked.check.watched.push_back({{i, 1.0}, {i + 1, -1.0}});
    int calls = 0;
    checked.check.violations = [&calls](const std::vector<double>&) { return ++calls, 0; };
    const MixedIntegerResult a = lq::solve_mixed_integer(p, plain);
    const MixedIntegerResult b = lq::solve_mixed_integer(p, checked);
    EXPECT_GT(calls, 0) << "the check was consulted";
    EXPECT_EQ(b.check_rejections, 0);
    EXPECT_EQ((a.x - b.x).lpNorm<Eigen::Infinity>(), 0) << "dense limit " << dense_limit;
  }
}

TEST(MixedIntegerRoundingCheck, ADifferenceOfVariablesThatMoveTogetherIsDecidedFirst) {
  // x1 = x0 + 2 (eliminated), x0 integer with relaxed value 0.4: x1 − x0 = 2 is decided before
  // anything is rounded; x1 alone only once x0 is.
  MixedIntegerProblem p = separable_integers({0.4, 0.0});
  p.H = make(2, 2, {{0, 0, 1.0}});
  p.C = make(1, 2, {{0, 1, 1.0}, {0, 0, -1.0}});
  p.d = Eigen::VectorXd::Constant(1, 2.0);
  p.integer_variables = {0};
  MixedIntegerOptions o;
  o.check.watched = {{{1, 1.0}, {0, -1.0}}, {{1, 1.0}}};
  std::vector<std::vector<double>> seen;
  o.check.violations = [&seen](const std::vector<double>& v) {
    seen.push_back(v);
    return 0;
  };
  const MixedIntegerResult r = lq::solve_mixed_integer(p, o);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front()[0], 2.0) << "the difference is known from the start";
  EXPECT_EQ(seen.back()[1], 2.0) << "x1 = round(0.4) + 2";
  EXPECT_EQ(r.x[1], 2.0);
}

// Two points P = (x0, x1), Q = (x2, x3), each coordinate integer with energy h_i/2 (x_i − c_i)².
MixedIntegerProblem two_points(const std::vector<double>& c, const std::vector<double>& h) {
  MixedIntegerProblem p = separable_integers(c);
  std::vector<Trip> t;
  for (int i = 0; i < 4; ++i) {
    t.emplace_back(i, i, h[i]);
    p.g[i] = h[i] * c[i];
  }
  p.H = make(4, 4, t);
  return p;
}

lq::RoundingCheck keep_points_apart() {
  lq::RoundingCheck check;
  check.watched = {{{0, 1.0}, {2, -1.0}}, {{1, 1.0}, {3, -1.0}}};  // u_P − u_Q, v_P − v_Q
  check.apart = {{0, 1}};
  check.violations = [](const std::vector<double>& d) { return std::abs(d[0]) < 0.5 && std::abs(d[1]) < 0.5 ? 1 : 0; };
  return check;
}

TEST(MixedIntegerRoundingCheck, TwoPointsThatMustStayApartAreRoundedJointlyAtLeastCost) {
  // Relaxed P = (0.3, 0.1), Q = (0.2, 0.05): plain rounding puts both on (0,0). Q's v is soft
  // (h = 0.05), so the cheapest assignment that keeps them apart moves it: Q = (0, 1), energy
  // increase ½(0.09 + 0.01 + 0.04 + 0.05 · 0.95²), against ½(0.49 + …) for P = (1, 0).
  const MixedIntegerProblem p = two_points({0.3, 0.1, 0.2, 0.05}, {1, 1, 1, 0.05});
  MixedIntegerOptions plain;
  const MixedIntegerResult a = lq::solve_mixed_integer(p, plain);
  EXPECT_EQ(a.x, Eigen::Vector4d(0, 0, 0, 0)) << "the plain greedy collides";
  MixedIntegerOptions o;
  o.check = keep_points_apart();
  const MixedIntegerResult r = lq::solve_mixed_integer(p, o);
  EXPECT_EQ(r.x, Eigen::Vector4d(0, 0, 0, 1));
  EXPECT_EQ(r.apart_fixed, 1);
  EXPECT_EQ(r.check_violations, 0);
  // Brute force over the assignments near the relaxed one: none apart is cheaper.
  for (int m = 0; m < 81; ++m) {
    Eigen::Vector4d x;
    for (int i = 0, k = m; i < 4; ++i, k /= 3) x[i] = k % 3 - 1;
    if (std::abs(x[0] - x[2]) < 0.5 && std::abs(x[1] - x[3]) < 0.5) continue;
    EXPECT_GE(0.5 * x.dot(p.H * x) - p.g.dot(x), r.energy - 1e-12) << x.transpose();
  }
}

TEST(MixedIntegerRoundingCheck, PointsThatStayApartAnywayAreLeftToThePlainGreedy) {
  // Relaxed P = (0.3, 0.1), Q = (1.4, 0): their nearest points differ, nothing is taken up.
  const MixedIntegerProblem p = two_points({0.3, 0.1, 1.4, 0.0}, {1, 1, 1, 1});
  MixedIntegerOptions o;
  o.check = keep_points_apart();
  const MixedIntegerResult r = lq::solve_mixed_integer(p, o);
  EXPECT_EQ(r.x, Eigen::Vector4d(0, 0, 1, 0));
  EXPECT_EQ(r.apart_fixed, 0);
  EXPECT_EQ(r.check_rejections, 0);
}

TEST(MixedIntegerRoundingCheck, ApartPairsNamingUnwatchedFormsAreInputErrors) {
  const MixedIntegerProblem p = two_points({0.3, 0.1, 0.2, 0.05}, {1, 1, 1, 1});
  MixedIntegerOptions o;
  o.check = keep_points_apart();
  o.check.apart = {{0, 2}};
  EXPECT_THROW(lq::solve_mixed_integer(p, o), lq::InputError);
}

TEST(MixedIntegerRoundingCheck, BadWatchedIndicesAreInputErrors) {
  const MixedIntegerProblem p = separable_integers({0.3, 0.2});
  MixedIntegerOptions o;
  o.check.violations = [](const std::vector<double>&) { return 0; };
  o.check.watched = {{{0, 1.0}}, {{5, 1.0}}};
  EXPECT_THROW(lq::solve_mixed_integer(p, o), lq::InputError);
}

}  // namespace
