#pragma once
//! \file apart_rounding.h
//! \brief RoundingCheck::apart in the dense rounding phase (private to the solver): pairs of
//! watched forms, the two coordinate differences of two points that must not coincide, rounded
//! as one decision when the greedy order is about to put both on (0,0).
//!
//! A pair is taken up as soon as its current (conditional) value rounds to (0,0) while some of
//! its integers are still open. Then every open integer of its two forms but one per form (one
//! with a unit coefficient and the largest variance) is rounded as the greedy would, cheapest
//! first; the last one or two are fixed jointly to the integers of least exact energy increase,
//! ½ eᵀ V⁻¹ e over their 2 by 2 covariance V, among those that keep the points apart and put no
//! other watched pair on one point (the latter condition dropped when nothing meets it), the
//! fewest folds of the local update first when there is a fold check (DenseView). Only
//! whole-integer fixes are made: conditioning on a form's value instead would leave the
//! remaining integers on fractional values the lattice cannot reach.

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "rounding_guard.h"

namespace lq::detail {

//! \brief What the rounding needs of the dense phase's Gaussian over its integers (positions
//! 0..k−1): variances, covariances, a fix that does all the solver's bookkeeping, the solver's
//! choice for one integer rounded alone, and the fold count of joint candidates (FoldCheck:
//! prepare_joint(p, q) sets up the local update of positions p and q, q = −1 for none; then
//! joint_folds(a, b) counts the folds with p at a and q at b; 0 without a fold check).
struct DenseView {
  std::function<double(int p)> variance;
  std::function<double(int p, int q)> covariance;
  std::function<void(int p, double target)> fix;
  std::function<double(int p)> choose;
  std::function<void(int p, int q)> prepare_joint;
  std::function<int(double a, double b)> joint_folds;
  //! Rank candidates by folds before keeping the points apart (true with a fold check).
  bool folds_first = false;
};

class ApartRounding {
 public:
  //! \param guard      the rounding guard holding the check and the fixed state
  //! \param remaining  reduced index of each position of the dense phase
  //! \param nr         number of reduced variables
  //! \param scale      the largest variance of a position when the phase starts (a variance
  //!                   below 1e-10 · scale counts as none)
  ApartRounding(RoundingGuard& guard, const std::vector<int>& remaining, int nr, double scale);

  //! Is position p fixed by the others already (no variance left, round-off aside)? Such a
  //! variable has no other candidate than its nearest integer.
  bool determined(const DenseView& view, int p) const { return view.variance(p) <= 1e-10 * scale_; }

  //! Rounds the pairs about to collide, given the current means yr of the positions.
  //! \return the number of pairs it kept apart
  int separate(const DenseView& view, const Eigen::VectorXd& yr);

 private:
  using Terms = std::vector<std::pair<int, double>>;
  int last_variable(const DenseView& view, const Terms& w, int not_this) const;
  void round_others(const DenseView& view, const Eigen::VectorXd& yr, int lu, int lv);
  int choose_last(const DenseView& view, const Eigen::VectorXd& yr, const Eigen::Vector2d& c, int lu, int lv);
  bool to_positions(Terms& terms) const;

  RoundingGuard& guard_;
  const std::vector<int>& remaining_;
  std::vector<int> position_;  // reduced variable -> position, −1 outside the dense phase
  std::vector<char> done_;     // per pair: taken up, or decided without it
  double scale_;
  Terms tu_, tv_;
  std::vector<int> others_;
};

}  // namespace lq::detail
