#include "lq/solver/sparse_cholesky.h"

#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Backend = lq::SparseCholesky::Backend;

// Graph Laplacian of a w by h grid (4-neighbours) plus `shift` on the diagonal of vertex 0.
SpMat grid_laplacian(int w, int h, double shift, double diag_all = 0.0) {
  std::vector<Eigen::Triplet<double>> t;
  auto id = [w](int x, int y) { return y * w + x; };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int i = id(x, y);
      t.emplace_back(i, i, diag_all);
      auto edge = [&](int j, double wgt) {
        t.emplace_back(i, i, wgt);
        t.emplace_back(j, j, wgt);
        t.emplace_back(i, j, -wgt);
        t.emplace_back(j, i, -wgt);
      };
      if (x + 1 < w) edge(id(x + 1, y), 1.0 + 0.1 * ((x + y) % 3));
      if (y + 1 < h) edge(id(x, y + 1), 1.0 + 0.05 * (x % 4));
    }
  t.emplace_back(0, 0, shift);
  SpMat A(w * h, w * h);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

class SparseCholeskyTest : public ::testing::TestWithParam<Backend> {};

TEST_P(SparseCholeskyTest, SolvesLikeDense) {
  SpMat A = grid_laplacian(9, 7, 1.0, 0.01);
  lq::SparseCholesky chol(GetParam());
  ASSERT_TRUE(chol.factorize(A));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd b(A.rows());
  for (int i = 0; i < b.size(); ++i) b[i] = u(rng);
  Eigen::VectorXd x = chol.solve(b);
  Eigen::VectorXd xd = Eigen::MatrixXd(A).llt().solve(b);
  EXPECT_LT((x - xd).lpNorm<Eigen::Infinity>(), 1e-10) << "backend " << static_cast<int>(GetParam());
  EXPECT_GT(chol.pivot_ratio(), 1e-6);
}

TEST_P(SparseCholeskyTest, InverseBlockMatchesDenseInverse) {
  SpMat A = grid_laplacian(8, 6, 2.0);
  lq::SparseCholesky chol(GetParam());
  ASSERT_TRUE(chol.factorize(A));
  std::vector<int> idx = {0, 5, 47, 13, 22, 46, 31};
  Eigen::MatrixXd S = chol.inverse_block(idx);
  Eigen::MatrixXd Ainv = Eigen::MatrixXd(A).inverse();
  for (size_t a = 0; a < idx.size(); ++a)
    for (size_t b = 0; b < idx.size(); ++b)
      EXPECT_NEAR(S(a, b), Ainv(idx[a], idx[b]), 1e-10) << "entry (" << idx[a] << ", " << idx[b] << ")";
}

TEST_P(SparseCholeskyTest, DetectsSingularMatrix) {
  SpMat A = grid_laplacian(6, 5, 0.0);  // Laplacian without anchor: constant null vector
  lq::SparseCholesky chol(GetParam());
  EXPECT_FALSE(chol.factorize(A)) << "pivot ratio " << chol.pivot_ratio();
  SpMat B = grid_laplacian(6, 5, 1.0);  // same pattern, anchored
  EXPECT_TRUE(chol.factorize(B));
  EXPECT_EQ(chol.analyses(), 1) << "same pattern must reuse the symbolic analysis";
  EXPECT_EQ(chol.factorizations(), 2);
}

TEST_P(SparseCholeskyTest, RejectsIndefiniteMatrix) {
  SpMat A = grid_laplacian(4, 4, 1.0);
  A.coeffRef(5, 5) = -3.0;
  lq::SparseCholesky chol(GetParam());
  EXPECT_FALSE(chol.factorize(A));
}

TEST_P(SparseCholeskyTest, EmptyMatrix) {
  SpMat A(0, 0);
  lq::SparseCholesky chol(GetParam());
  EXPECT_TRUE(chol.factorize(A));
  EXPECT_EQ(chol.solve(Eigen::VectorXd()).size(), 0);
}

// A 2D grid large enough for CHOLMOD to choose its supernodal factor: the inverse block is read
// from the dense supernode blocks in place. Known answer: columns of A^{-1} by dense-free solves
// checked against A (A x = e_i to round-off), then the block compared entry by entry.
TEST(SparseCholeskySupernodal, InverseBlockFromSupernodesMatchesSolves) {
  SpMat A = grid_laplacian(90, 80, 1.0, 1e-3);
  lq::SparseCholesky chol(Backend::Cholmod);
  ASSERT_TRUE(chol.factorize(A));
  ASSERT_TRUE(chol.supernodal()) << "the test needs a supernodal factor; make the grid larger";
  const std::vector<int> idx = {0, 7199, 3650, 41, 5000, 3651, 1234, 6789, 89, 7110};
  const Eigen::MatrixXd S = chol.inverse_block(idx);
  for (size_t b = 0; b < idx.size(); ++b) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(A.rows());
    e[idx[b]] = 1.0;
    const Eigen::VectorXd x = chol.solve(e);
    ASSERT_LT((A * x - e).lpNorm<Eigen::Infinity>(), 1e-9);
    for (size_t a = 0; a < idx.size(); ++a)
      EXPECT_NEAR(S(a, b), x[idx[a]], 1e-9 * std::abs(x[idx[b]])) << "entry (" << idx[a] << ", " << idx[b] << ")";
  }
}

// The small grids of the other tests get CHOLMOD's simplicial LDL^T factor: walked in place too.
TEST(SparseCholeskySupernodal, SmallSystemsStaySimplicial) {
  lq::SparseCholesky chol(Backend::Cholmod);
  ASSERT_TRUE(chol.factorize(grid_laplacian(8, 6, 2.0)));
  EXPECT_FALSE(chol.supernodal());
}

INSTANTIATE_TEST_SUITE_P(Backends, SparseCholeskyTest, ::testing::Values(Backend::Cholmod, Backend::Eigen));

}  // namespace
