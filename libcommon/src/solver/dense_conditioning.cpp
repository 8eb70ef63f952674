#include "dense_conditioning.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace lq::detail {

DenseConditioning::DenseConditioning(Eigen::MatrixXd sigma)
    : S_(std::move(sigma)), U_(S_.rows(), kBlock), var_(S_.diagonal()) {
  const Eigen::Index k = S_.rows();
  row_of_.resize(k);
  pos_of_.resize(k);
  for (Eigen::Index i = 0; i < k; ++i) row_of_[i] = pos_of_[i] = static_cast<int>(i);
}

double DenseConditioning::covariance(int p, int q) const {
  const int rp = row_of_[p], rq = row_of_[q];
  if (rp < 0 || rq < 0) return 0.0;
  double c = rq >= rp ? S_(rq, rp) : S_(rp, rq);
  if (pending_ > 0) c -= U_.row(rq).head(pending_).dot(U_.row(rp).head(pending_));
  return c;
}

void DenseConditioning::fix(int p, double target, Eigen::VectorXd& y) {
  const int rp = row_of_[p];
  const Eigen::Index m = S_.rows();
  Eigen::VectorXd col(m);  // S_ holds its lower triangle only
  col.head(rp) = S_.row(rp).head(rp).transpose();
  col.tail(m - rp) = S_.col(rp).tail(m - rp);
  if (pending_ > 0) col.noalias() -= U_.leftCols(pending_) * U_.row(rp).head(pending_).transpose();
  const double s = col[rp];
  if (!(s > 1e-300 * std::max(1.0, S_(rp, rp)))) {  // determined already: nothing to propagate
    y[p] = target;
    return;
  }
  const double step = (target - y[p]) / s;
  for (Eigen::Index i = 0; i < m; ++i) y[pos_of_[i]] += col[i] * step;
  y[p] = target;
  const double inv = 1.0 / std::sqrt(s);
  for (Eigen::Index i = 0; i < m; ++i) {
    double u = col[i] * inv;
    U_(i, pending_) = u;
    var_[pos_of_[i]] -= u * u;
  }
  var_[p] = 0;
  fixed_.push_back(p);
  if (++pending_ == kBlock) flush();
}

// Applies the pending downdates and drops the rows and columns of the positions fixed so far:
// later steps never read them again, so the update shrinks with the positions left.
void DenseConditioning::flush() {
  S_.selfadjointView<Eigen::Lower>().rankUpdate(U_, -1.0);
  pending_ = 0;
  for (int p : fixed_) row_of_[p] = -1;
  fixed_.clear();
  std::vector<int> keep;
  for (int i = 0; i < static_cast<int>(pos_of_.size()); ++i)
    if (row_of_[pos_of_[i]] >= 0) keep.push_back(i);
  Eigen::MatrixXd S(keep.size(), keep.size());
  for (size_t c = 0; c < keep.size(); ++c)
    for (size_t r = c; r < keep.size(); ++r) S(r, c) = S_(keep[r], keep[c]);
  S_.swap(S);
  std::vector<int> pos(keep.size());
  for (size_t i = 0; i < keep.size(); ++i) {
    pos[i] = pos_of_[keep[i]];
    row_of_[pos[i]] = static_cast<int>(i);
  }
  pos_of_.swap(pos);
  U_.resize(S_.rows(), kBlock);
}

}  // namespace lq::detail
