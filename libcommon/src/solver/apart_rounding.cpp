#include "apart_rounding.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace lq::detail {
namespace {

double dot(const std::vector<std::pair<int, double>>& w, const Eigen::VectorXd& y) {
  double d = 0;
  for (const auto& [p, c] : w) d += c * y[p];
  return d;
}

double coefficient(const std::vector<std::pair<int, double>>& w, int p) {
  double a = 0;
  for (const auto& [q, c] : w) a += q == p ? c : 0.0;
  return a;
}

bool on_one_point(const Eigen::Vector2d& f) { return std::abs(f[0]) < 0.5 && std::abs(f[1]) < 0.5; }

}  // namespace

ApartRounding::ApartRounding(RoundingGuard& guard, const std::vector<int>& remaining, int nr, double scale)
    : guard_(guard), remaining_(remaining), position_(nr, -1), done_(guard.apart().size(), 0),
      scale_(std::max(scale, 1e-300)) {
  for (size_t p = 0; p < remaining.size(); ++p) position_[remaining[p]] = static_cast<int>(p);
}

bool ApartRounding::to_positions(Terms& terms) const {
  for (auto& term : terms) {
    if (position_[term.first] < 0) return false;
    term.first = position_[term.first];
  }
  return true;
}

int ApartRounding::separate(const DenseView& view, const Eigen::VectorXd& yr) {
  int kept = 0;
  // Rounding one pair's integers can bring a pair looked at before to (0,0): sweep until a pass
  // takes up nothing.
  for (bool again = true; again;) {
    again = false;
    for (size_t i = 0; i < done_.size(); ++i) {
      if (done_[i]) continue;
      const auto [ku, kv] = guard_.apart()[i];
      const Eigen::Vector2d c(guard_.open_form(ku, tu_), guard_.open_form(kv, tv_));
      if (!to_positions(tu_) || !to_positions(tv_) || (tu_.empty() && tv_.empty())) {
        done_[i] = 1;  // over continuous variables (left to the check), or decided already
        continue;
      }
      if (!on_one_point(Eigen::Vector2d(std::round(c[0] + dot(tu_, yr)), std::round(c[1] + dot(tv_, yr)))))
        continue;
      done_[i] = 1;
      again = true;
      const int lu = last_variable(view, tu_, -1), lv = last_variable(view, tv_, lu);
      if (lu < 0 && lv < 0) continue;  // nothing left to choose: the check counts it
      round_others(view, yr, lu, lv);
      kept += choose_last(view, yr, c, lu, lv);
    }
  }
  return kept;
}

int ApartRounding::last_variable(const DenseView& view, const Terms& w, int not_this) const {
  int best = -1;
  for (const auto& [p, c] : w)
    if (p != not_this && std::abs(std::abs(c) - 1) < 1e-9 && !determined(view, p) &&
        (best < 0 || view.variance(p) > view.variance(best)))
      best = p;
  return best;
}

void ApartRounding::round_others(const DenseView& view, const Eigen::VectorXd& yr, int lu, int lv) {
  others_.clear();
  for (const Terms* w : {&tu_, &tv_})
    for (const auto& term : *w)
      if (term.first != lu && term.first != lv) others_.push_back(term.first);
  std::sort(others_.begin(), others_.end());
  others_.erase(std::unique(others_.begin(), others_.end()), others_.end());
  while (!others_.empty()) {  // the greedy order among them: least energy increase first
    size_t best = 0;
    double best_cost = std::numeric_limits<double>::infinity();
    for (size_t t = 0; t < others_.size(); ++t) {
      const int p = others_[t];
      const double d = std::round(yr[p]) - yr[p];
      const double cost = determined(view, p) ? 0 : d * d / view.variance(p);
      if (cost < best_cost) best_cost = cost, best = t;
    }
    const int p = others_[best];
    view.fix(p, view.choose(p));
    others_.erase(others_.begin() + static_cast<long>(best));
  }
}

int ApartRounding::choose_last(const DenseView& view, const Eigen::VectorXd& yr,
                               const Eigen::Vector2d& c, int lu, int lv) {
  // The two forms as base + M (value of lu, value of lv); the other terms are fixed now.
  Eigen::Vector2d base = c;
  for (const auto& [p, cp] : tu_) base[0] += p == lu || p == lv ? 0.0 : cp * yr[p];
  for (const auto& [p, cp] : tv_) base[1] += p == lu || p == lv ? 0.0 : cp * yr[p];
  const int var[2] = {lu, lv};
  Eigen::Matrix2d M = Eigen::Matrix2d::Zero(), V = Eigen::Matrix2d::Identity();
  Eigen::Vector2d mean(0, 0);
  for (int a = 0; a < 2; ++a) {
    if (var[a] < 0) continue;
    M(0, a) = coefficient(tu_, var[a]);
    M(1, a) = coefficient(tv_, var[a]);
    mean[a] = yr[var[a]];
    V(a, a) = view.variance(var[a]);
  }
  if (lu >= 0 && lv >= 0) V(0, 1) = V(1, 0) = view.covariance(lu, lv);
  const double det = V(0, 0) * V(1, 1) - V(0, 1) * V(1, 0);
  // lv moves only if it is free given lu (a perfectly correlated pair has one choice).
  const int span[2] = {lu >= 0 ? 2 : 0, lv >= 0 && det > 1e-10 * V(0, 0) * V(1, 1) ? 2 : 0};
  Eigen::Matrix2d W;  // V⁻¹ · det V: the same order of candidates
  W << V(1, 1), -V(0, 1), -V(1, 0), V(0, 0);
  const Eigen::Vector2d nearest(std::round(mean[0]), std::round(mean[1]));
  Eigen::Vector2d best = nearest;
  const int now = guard_.violations();
  // The decided variables as the fold check sees them: (lu, lv), or the one of them that moves.
  const int first = lu >= 0 ? lu : lv, second = lu >= 0 && lv >= 0 && span[1] > 0 ? lv : -1;
  view.prepare_joint(first, second);
  // With a fold check, every candidate is weighed in one pass, fewest folds first: a collision
  // costs the faces between two cones, a fold the repair cannot undo costs more. Without one,
  // pass 0 keeps the points apart and spares the other pairs, pass 1 only keeps them apart.
  std::tuple<int, int, int, double> best_key(std::numeric_limits<int>::max(), 0, 0, 0.0);
  bool found = false;
  const int passes = view.folds_first ? 1 : 2;
  for (int pass = 0; pass < passes && !found; ++pass)
    for (int da = -span[0]; da <= span[0]; ++da)
      for (int db = -span[1]; db <= span[1]; ++db) {
        const Eigen::Vector2d t = nearest + Eigen::Vector2d(da, db);
        const bool collides = on_one_point(base + M * t);
        if (collides && !view.folds_first) continue;
        const int others = (lu >= 0 ? guard_.violations_with(remaining_[lu], t[0]) - now : 0) +
                           (lv >= 0 && span[1] > 0 ? guard_.violations_with(remaining_[lv], t[1]) - now : 0);
        if (!view.folds_first && pass == 0 && others > 0) continue;
        const Eigen::Vector2d e = t - mean;
        const double cost = e.dot(W * e);
        const int folds = view.joint_folds(lu >= 0 ? t[0] : t[1], lu >= 0 ? t[1] : 0.0);
        const std::tuple<int, int, int, double> key(folds, collides ? 1 : 0,
                                                    view.folds_first ? std::max(others, 0) : 0, cost);
        if (key < best_key) best_key = key, best = t, found = true;
      }
  const bool apart = found && std::get<1>(best_key) == 0;
  if (lu >= 0) view.fix(lu, best[0]);
  if (lv >= 0) view.fix(lv, span[1] > 0 ? best[1] : std::round(yr[lv]));
  return apart ? 1 : 0;
}

}  // namespace lq::detail
