#pragma once
//! \file dense_conditioning.h
//! \brief The dense rounding phase's Gaussian (private to the solver): greedy conditioning of a
//! Gaussian whose covariance is the A⁻¹ block of the remaining integer variables.
//!
//! Fixing position p to v moves y by Σ_{:,p} (v − y_p) / Σ_pp and replaces Σ by
//! Σ − Σ_{:,p} Σ_{p,:} / Σ_pp. The rank-one downdates are delayed and applied in blocks (one
//! matrix product per kBlock fixes): the current column is Σ_{:,p} − U U_{p,:}ᵀ with U the pending
//! scaled columns. Only the lower triangle of Σ is kept, and each block drops the rows of the
//! positions it fixed (their variance is gone), so the work shrinks with the positions left.

#include <vector>

#include <Eigen/Core>

namespace lq::detail {

class DenseConditioning {
 public:
  //! \param sigma  the covariance of positions 0..k−1 (symmetric; its lower triangle is read)
  explicit DenseConditioning(Eigen::MatrixXd sigma);

  //! The current variance of position p (0 once it is fixed).
  double variance(int p) const { return var_[p]; }

  //! The current covariance of positions p and q (0 once either is fixed and compacted away).
  double covariance(int p, int q) const;

  //! Conditions on position p taking `target`: moves the means y of the open positions
  //! accordingly and sets y[p] = target.
  void fix(int p, double target, Eigen::VectorXd& y);

 private:
  void flush();

  static constexpr int kBlock = 48;
  Eigen::MatrixXd S_;
  Eigen::MatrixXd U_;
  Eigen::VectorXd var_;
  std::vector<int> row_of_, pos_of_, fixed_;
  int pending_ = 0;
};

}  // namespace lq::detail
