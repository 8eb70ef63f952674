#include "lq/relax/tangent_newton.h"

#include <Eigen/Cholesky>  // LDLT
#include <Eigen/Eigenvalues>
#include <Eigen/IterativeLinearSolvers>

namespace lq::relax {
namespace {

constexpr double kTolerance = 1e-3;  // relative residual of the inexact Newton solve
constexpr int kIterations = 200;     // conjugate-gradient iterations, at most

}  // namespace

TangentNewton::TangentNewton(int vertices)
    : basis_(size_t(vertices), Eigen::Matrix<double, 3, 2>::Zero()), dims_(size_t(vertices), 0),
      first_(size_t(vertices), -1) {}

void TangentNewton::set_basis(int v, const Eigen::Matrix<double, 3, 2>& basis, int dims) {
  const size_t i = size_t(v);
  if (dims_[i] != 0 || dims <= 0) return;  // once per vertex
  first_[i] = unknowns_;
  unknowns_ += dims;
  basis_[i] = basis;
  dims_[i] = dims;
  const Eigen::Index had = gradient_.size();
  gradient_.conservativeResize(unknowns_);
  gradient_.tail(unknowns_ - had).setZero();
}

void TangentNewton::add_corner(int at, int next, int prev, const Eigen::Matrix<double, 6, 1>& g,
                               const Eigen::Matrix<double, 6, 6>& H) {
  // (e1, e2) = E (at, next, prev) with E = [[-I, I, 0], [-I, 0, I]]; each vertex's 3 coordinates
  // then reduce to its tangent directions: T (6 x 9 -> 6 x 6, unused directions zero).
  const int vertex[3] = {at, next, prev};
  Eigen::Matrix<double, 6, 6> T = Eigen::Matrix<double, 6, 6>::Zero();  // d(e1, e2) / d(tangent coordinates)
  for (int k = 0; k < 3; ++k) {
    const size_t v = size_t(vertex[k]);
    if (dims_[v] == 0) continue;
    Eigen::Matrix<double, 3, 2> Bm = basis_[v];
    if (dims_[v] == 1) Bm.col(1).setZero();
    if (k == 0) {
      T.block<3, 2>(0, 0) = -Bm;
      T.block<3, 2>(3, 0) = -Bm;
    } else {
      T.block<3, 2>(3 * (k - 1), 2 * k) = Bm;
    }
  }
  const Eigen::Matrix<double, 6, 1> gr = T.transpose() * g;
  Eigen::Matrix<double, 6, 6> Hr = T.transpose() * H * T;
  Hr = 0.5 * (Hr + Hr.transpose()).eval();
  // Many corners are convex already (a pivoted LDL^T with no negative pivot; unused directions
  // are zero rows): only the others pay for the eigen-decomposition.
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(Hr);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(Hr);
    const Eigen::Matrix<double, 6, 1> lambda = es.eigenvalues().cwiseMax(0.0);
    Hr = es.eigenvectors() * lambda.asDiagonal() * es.eigenvectors().transpose();
  }
  for (int k = 0; k < 3; ++k) {
    const size_t v = size_t(vertex[k]);
    for (int i = 0; i < dims_[v]; ++i) {
      const int row = first_[v] + i;
      gradient_[row] += gr[2 * k + i];
      for (int l = 0; l < 3; ++l) {
        const size_t w = size_t(vertex[l]);
        for (int j = 0; j < dims_[w]; ++j) triplets_.emplace_back(row, first_[w] + j, Hr(2 * k + i, 2 * l + j));
      }
    }
  }
}

std::vector<Eigen::Vector3d> TangentNewton::solve(double damping) {
  std::vector<Eigen::Vector3d> d(basis_.size(), Eigen::Vector3d::Zero());
  const int n = unknowns_;
  if (n == 0) return d;
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(triplets_.begin(), triplets_.end());
  triplets_.clear();
  double trace = 0;
  for (int i = 0; i < n; ++i) trace += K.coeff(i, i);
  const double shift = damping * (trace > 0 ? trace / n : 1.0);
  Eigen::SparseMatrix<double> I(n, n);
  I.setIdentity();
  K += shift * I;
  // An inexact Newton step is enough (the line search follows): conjugate gradients with the
  // diagonal as preconditioner, to a relative residual of kTolerance or kIterations iterations.
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
  cg.setTolerance(kTolerance);
  cg.setMaxIterations(kIterations);
  cg.compute(K);
  const Eigen::VectorXd g = gradient_;
  gradient_.setZero();
  if (cg.info() != Eigen::Success) return d;
  const Eigen::VectorXd x = cg.solve(-g);
  if (!x.allFinite()) return d;
  for (size_t v = 0; v < basis_.size(); ++v)
    for (int i = 0; i < dims_[v]; ++i) d[v] += x[first_[v] + i] * basis_[v].col(i);
  return d;
}

}  // namespace lq::relax
