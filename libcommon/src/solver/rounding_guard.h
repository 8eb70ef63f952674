#pragma once
//! \file rounding_guard.h
//! \brief The rounding side of MixedIntegerOptions::check (private to the solver): composes the
//! watched forms with the elimination, tracks which of them the fixed variables decide and
//! picks, per rounding, the candidate the check prefers.

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "lq/solver/mixed_integer_solver.h"

namespace lq::detail {

class RoundingGuard {
 public:
  //! \param check  the user's check (may be inactive: then the guard does nothing)
  //! \param P, q   the elimination x = P y + q (n by nr)
  RoundingGuard(const RoundingCheck& check, const Eigen::SparseMatrix<double>& P,
                const Eigen::VectorXd& q);

  //! Does a watched form depend on reduced variable j?
  bool relevant(int j) const { return active_ && !dependents_[j].empty(); }

  //! The value to fix reduced variable j to, given its current (relaxed) value y: the nearest
  //! integer unless the check counts fewer violations for one of the next three by distance.
  double choose(int j, double y);

  //! Record that reduced variable j is fixed to v.
  void fix(int j, double v);

  //! The pairs of forms to round jointly (RoundingCheck::apart).
  const std::vector<std::pair<int, int>>& apart() const { return check_.apart; }
  //! Form k as constant + Σ c · y_j over the reduced variables j not fixed yet: the constant is
  //! returned, the terms replace `terms`.
  double open_form(int k, std::vector<std::pair<int, double>>& terms) const;

  //! Violations the check would count with reduced variable j fixed to v (the others as now).
  int violations_with(int j, double v) { return active_ ? count_with(j, v) : 0; }

  int rejections() const { return rejections_; }
  //! Violations the check counts for the current state.
  int violations() const;

 private:
  int count_with(int j, double v);

  const RoundingCheck& check_;
  bool active_ = false;
  std::vector<std::vector<std::pair<int, double>>> dependents_;  // per reduced j: (form k, coefficient)
  std::vector<int> open_;                                        // per form k: unfixed y it needs
  std::vector<double> partial_;  // per form k: its constant + Σ over fixed j of coefficient · y_j
  std::vector<double> value_;    // per watched k: the value once open_ is 0, NaN before
  std::vector<double> scratch_;  // value_ with one candidate applied (equal to value_ between calls)
  std::vector<char> fixed_;
  std::vector<std::vector<std::pair<int, double>>> terms_;  // per form k: (reduced j, coefficient)
  int rejections_ = 0;
};

}  // namespace lq::detail
