#include "local_gauss_seidel.h"

#include <algorithm>
#include <cmath>

namespace lq::detail {

LocalGaussSeidel::LocalGaussSeidel(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b)
    : A_(A), b_(b), state_(A.rows(), kFree), ring_(std::max<Eigen::Index>(16, A.rows() + 1)) {
  inv_diag_.assign(A.rows(), 0.0);
  for (int j = 0; j < A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it)
      if (it.row() == j && it.value() > 0) inv_diag_[j] = 1.0 / it.value();
}

bool LocalGaussSeidel::run(const std::vector<int>& seeds, Eigen::VectorXd& y, int max_updates,
                           double tolerance, std::vector<int>& touched, int& updates) {
  const int* outer = A_.outerIndexPtr();
  const int* inner = A_.innerIndexPtr();
  const double* val = A_.valuePtr();
  const double* b = b_.data();
  double* x = y.data();
  head_ = tail_ = 0;
  for (int s : seeds)
    for (int e = outer[s]; e < outer[s + 1]; ++e) push(inner[e]);
  int done = 0;
  bool ok = true;
  const size_t cap = ring_.size();
  while (head_ != tail_) {
    int i = ring_[head_];
    head_ = head_ + 1 == cap ? 0 : head_ + 1;
    state_[i] = kFree;
    double r = b[i];
    const int e0 = outer[i], e1 = outer[i + 1];
    for (int e = e0; e < e1; ++e) r -= val[e] * x[inner[e]];
    double dx = r * inv_diag_[i];
    if (!(std::abs(dx) > tolerance)) continue;
    if (done >= max_updates) {
      ok = false;
      break;
    }
    x[i] += dx;
    ++done;
    touched.push_back(i);
    for (int e = e0; e < e1; ++e) push(inner[e]);
  }
  while (head_ != tail_) {  // drain after a failure
    state_[ring_[head_]] = kFree;
    head_ = head_ + 1 == cap ? 0 : head_ + 1;
  }
  updates += done;
  return ok;
}

}  // namespace lq::detail
