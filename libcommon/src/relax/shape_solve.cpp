#include "lq/relax/shape_solve.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "lq/util/errors.h"

namespace lq::relax {

struct ShapeSolve::Factor {
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
};

ShapeSolve::ShapeSolve(const std::vector<std::array<int, 4>>& quads, const std::vector<char>& movable, double damping)
    : quads_(quads), unknown_(movable.size(), -1), damping_(damping), factor_(std::make_unique<Factor>()) {
  if (!(damping > 0)) throw InputError("relax: the shape step's damping must be > 0");
  std::vector<char> in_quad(movable.size(), 0);
  for (const auto& q : quads_)
    for (int v : q) {
      if (v < 0 || size_t(v) >= movable.size()) throw InputError("relax: a quad's vertex index is out of range");
      in_quad[size_t(v)] = 1;
    }
  int n = 0;
  for (size_t v = 0; v < movable.size(); ++v)
    if (movable[v] && in_quad[v]) unknown_[v] = n++;
  // Per quad, the centring matrix C = I - J/4 (symmetric, idempotent) on its four corners.
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(16 * quads_.size() + size_t(n));
  for (const auto& q : quads_)
    for (int i = 0; i < 4; ++i) {
      const int a = unknown_[size_t(q[size_t(i)])];
      if (a < 0) continue;
      for (int j = 0; j < 4; ++j) {
        const int b = unknown_[size_t(q[size_t(j)])];
        if (b >= 0) t.emplace_back(a, b, (i == j ? 1.0 : 0.0) - 0.25);
      }
    }
  for (int a = 0; a < n; ++a) t.emplace_back(a, a, damping_);
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  factor_->ldlt.compute(K);
}

ShapeSolve::~ShapeSolve() = default;

std::vector<Eigen::Vector3d> ShapeSolve::solve(const std::vector<Eigen::Vector3d>& y,
                                               const std::vector<std::array<Eigen::Vector3d, 4>>& offsets) const {
  const Eigen::Index n = factor_->ldlt.rows();
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, 3);
  for (size_t v = 0; v < unknown_.size(); ++v)
    if (unknown_[v] >= 0) b.row(unknown_[v]) = damping_ * y[v].transpose();
  // Gradient of the fit term: sum_q S_q^T C (X_q - o_q) with C o = o; the fixed corners' part of
  // C X_q moves to the right-hand side.
  for (size_t k = 0; k < quads_.size(); ++k) {
    const auto& q = quads_[k];
    Eigen::Vector3d fixed_sum = Eigen::Vector3d::Zero();
    for (int j = 0; j < 4; ++j)
      if (unknown_[size_t(q[size_t(j)])] < 0) fixed_sum += y[size_t(q[size_t(j)])];
    for (int i = 0; i < 4; ++i) {
      const int a = unknown_[size_t(q[size_t(i)])];
      if (a < 0) continue;
      b.row(a) += (offsets[k][size_t(i)] + 0.25 * fixed_sum).transpose();
    }
  }
  const Eigen::MatrixXd x = n > 0 ? Eigen::MatrixXd(factor_->ldlt.solve(b)) : Eigen::MatrixXd(0, 3);
  std::vector<Eigen::Vector3d> out = y;
  for (size_t v = 0; v < unknown_.size(); ++v)
    if (unknown_[v] >= 0) out[v] = x.row(unknown_[v]).transpose();
  return out;
}

}  // namespace lq::relax
