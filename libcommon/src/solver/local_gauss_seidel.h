#pragma once
//! \file local_gauss_seidel.h
//! \brief The Gauss-Seidel rounding phase's local update (private to the solver): Gauss-Seidel on
//! A y = b with pinned variables, seeded by the neighbours of the variables just fixed (MIQ's
//! local update).

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace lq::detail {

//! The hot loop of the field stage (tens of millions of updates): one state byte per variable
//! (free, queued, fixed), a ring buffer as queue and precomputed inverse diagonals.
class LocalGaussSeidel {
 public:
  //! A and b must outlive the object.
  LocalGaussSeidel(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b);

  //! Pins variable j: it is never updated again.
  void fix(int j) { state_[j] = kFixed; }

  //! Relaxes the neighbourhood of `seeds` in y until no update exceeds `tolerance`. Appends every
  //! updated variable to `touched` and adds the number of updates to `updates`. Returns false
  //! when it would need more than max_updates updates (y then holds the partial relaxation).
  bool run(const std::vector<int>& seeds, Eigen::VectorXd& y, int max_updates, double tolerance,
           std::vector<int>& touched, int& updates);

 private:
  enum : char { kFree = 0, kQueued = 1, kFixed = 2 };
  void push(int i) {
    if (state_[i] != kFree) return;  // fixed, or queued already (this includes i itself)
    state_[i] = kQueued;
    ring_[tail_] = i;
    tail_ = tail_ + 1 == ring_.size() ? 0 : tail_ + 1;
  }
  const Eigen::SparseMatrix<double>& A_;
  const Eigen::VectorXd& b_;
  std::vector<double> inv_diag_;
  std::vector<char> state_;
  std::vector<int> ring_;  // at most one entry per variable: n + 1 slots never overflow
  size_t head_ = 0, tail_ = 0;
};

}  // namespace lq::detail
