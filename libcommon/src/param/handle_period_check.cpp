#include "lq/param/handle_period_check.h"

#include <cmath>
#include <memory>

namespace lq {
namespace {

//! A unit away from the relaxed value means off both its floor and its ceiling.
constexpr double kMoved = 1.0 - 1e-9;

double value_of(const RoundingCheck::Form& form, const Eigen::VectorXd& x) {
  double v = 0;
  for (const auto& [i, c] : form) v += c * x[i];
  return v;
}

}  // namespace

RoundingCheck handle_period_check(const std::vector<LoopForm>& loops) {
  RoundingCheck check;
  for (const LoopForm& loop : loops) {
    if (loop.rotation != 0) continue;
    for (const auto& axis : loop.translation) {
      if (axis.empty()) continue;
      check.watched.emplace_back(axis.begin(), axis.end());
    }
  }
  if (check.watched.empty()) return check;
  auto relaxed = std::make_shared<std::vector<double>>();
  const std::vector<RoundingCheck::Form> forms = check.watched;
  check.relaxed = [relaxed, forms](const Eigen::VectorXd& x) {
    relaxed->clear();
    for (const auto& form : forms) relaxed->push_back(value_of(form, x));
  };
  check.violations = [relaxed](const std::vector<double>& value) {
    int n = 0;
    for (size_t k = 0; k < value.size() && k < relaxed->size(); ++k)
      n += std::abs(value[k] - (*relaxed)[k]) >= kMoved;  // NaN (undecided) compares false
    return n;
  };
  return check;
}

int handle_periods_moved(const std::vector<LoopForm>& loops, const Eigen::VectorXd& relaxed_x,
                         const Eigen::VectorXd& x) {
  int n = 0;
  for (const LoopForm& loop : loops) {
    if (loop.rotation != 0) continue;
    for (const auto& axis : loop.translation) {
      if (axis.empty()) continue;
      const RoundingCheck::Form form(axis.begin(), axis.end());
      n += std::abs(value_of(form, x) - value_of(form, relaxed_x)) >= kMoved;
    }
  }
  return n;
}

RoundingCheck combine_checks(const RoundingCheck& a, const RoundingCheck& b) {
  if (!a.active()) return b;
  if (!b.active()) return a;
  RoundingCheck c = a;
  const size_t offset = a.watched.size();
  c.watched.insert(c.watched.end(), b.watched.begin(), b.watched.end());
  for (const auto& [k, l] : b.apart) c.apart.emplace_back(int(k + offset), int(l + offset));
  const auto va = a.violations, vb = b.violations;
  c.violations = [va, vb, offset](const std::vector<double>& value) {
    const std::vector<double> first(value.begin(), value.begin() + offset), rest(value.begin() + offset, value.end());
    return va(first) + vb(rest);
  };
  const auto ra = a.relaxed, rb = b.relaxed;
  c.relaxed = [ra, rb](const Eigen::VectorXd& x) {
    if (ra) ra(x);
    if (rb) rb(x);
  };
  return c;
}

}  // namespace lq
