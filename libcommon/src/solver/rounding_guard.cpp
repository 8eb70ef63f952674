#include "rounding_guard.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "lq/util/errors.h"

namespace lq::detail {

RoundingGuard::RoundingGuard(const RoundingCheck& check, const Eigen::SparseMatrix<double>& P,
                             const Eigen::VectorXd& q)
    : check_(check), active_(check.active()) {
  const int nr = static_cast<int>(P.cols());
  dependents_.resize(active_ ? nr : 0);
  fixed_.assign(nr, 0);
  if (!active_) return;
  const size_t m = check.watched.size();
  terms_.resize(m);
  for (const auto& [k, l] : check.apart)
    if (k < 0 || l < 0 || size_t(k) >= m || size_t(l) >= m)
      throw InputError("mixed-integer options: apart pair (" + std::to_string(k) + ", " +
                       std::to_string(l) + ") names a form that is not watched");
  const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = P;
  open_.assign(m, 0);
  partial_.assign(m, 0.0);
  value_.assign(m, std::numeric_limits<double>::quiet_NaN());
  std::map<int, double> coef;
  for (size_t k = 0; k < m; ++k) {
    // Form k in the reduced variables: Σ c (P_i y + q_i). Terms that cancel (two variables that
    // move together) are dropped: exactly, as the entries of such rows are small integers.
    coef.clear();
    double scale = 0;
    for (const auto& [i, c] : check.watched[k]) {
      if (i < 0 || i >= P.rows())
        throw InputError("mixed-integer options: watched variable " + std::to_string(i) + " out of range");
      partial_[k] += c * q[i];
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows, i); it; ++it) {
        coef[static_cast<int>(it.col())] += c * it.value();
        scale = std::max(scale, std::abs(c * it.value()));
      }
    }
    for (const auto& [j, c] : coef)
      if (std::abs(c) > 1e-12 * scale) {
        dependents_[j].emplace_back(static_cast<int>(k), c);
        terms_[k].emplace_back(j, c);
        ++open_[k];
      }
    if (open_[k] == 0) value_[k] = partial_[k];
  }
  scratch_ = value_;
}

int RoundingGuard::count_with(int j, double v) {
  for (const auto& [k, c] : dependents_[j])
    if (open_[k] == 1) scratch_[k] = partial_[k] + c * v;
  const int count = check_.violations(scratch_);
  for (const auto& entry : dependents_[j]) scratch_[entry.first] = value_[entry.first];
  return count;
}

double RoundingGuard::choose(int j, double y) {
  const double nearest = std::round(y);
  if (!relevant(j)) return nearest;
  bool decides = false;
  for (const auto& entry : dependents_[j]) decides = decides || open_[entry.first] == 1;
  if (!decides) return nearest;
  int best_count = count_with(j, nearest);
  if (best_count == 0) return nearest;
  // The next integers by distance from y (so by energy increase): the other neighbour, then one
  // beyond each. Two neighbours can both be taken when a variable sits between two cones.
  const double side = y >= nearest ? 1.0 : -1.0;
  double best = nearest;
  for (double candidate : {nearest + side, nearest - side, nearest + 2 * side}) {
    const int count = count_with(j, candidate);
    if (count < best_count) {
      best_count = count;
      best = candidate;
    }
    if (best_count == 0) break;
  }
  if (best != nearest) ++rejections_;
  return best;
}

void RoundingGuard::fix(int j, double v) {
  if (!active_ || fixed_[j]) return;
  fixed_[j] = 1;
  for (const auto& [k, c] : dependents_[j]) {
    partial_[k] += c * v;
    if (--open_[k] == 0) scratch_[k] = value_[k] = partial_[k];
  }
}

double RoundingGuard::open_form(int k, std::vector<std::pair<int, double>>& terms) const {
  terms.clear();
  for (const auto& [j, c] : terms_[k])
    if (!fixed_[j]) terms.emplace_back(j, c);
  return partial_[k];
}

int RoundingGuard::violations() const { return active_ ? check_.violations(value_) : 0; }

}  // namespace lq::detail
