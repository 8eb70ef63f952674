#include "lq/solver/mixed_integer_solver.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <string>
#include <tuple>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "lq/solver/constraint_elimination.h"
#include "lq/util/errors.h"
#include "apart_rounding.h"
#include "dense_conditioning.h"
#include "fold_guard.h"
#include "local_gauss_seidel.h"
#include "pinned_system.h"
#include "rounding_guard.h"

namespace lq {

namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Clock = std::chrono::steady_clock;
const char* const kPhase = "mixed-integer rounding";

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void validate(const MixedIntegerProblem& p) {
  const Eigen::Index n = p.H.rows();
  if (p.H.cols() != n) throw InputError("mixed-integer problem: H is not square");
  if (p.g.size() != n) throw InputError("mixed-integer problem: g has the wrong size");
  if (p.C.rows() > 0 && p.C.cols() != n)
    throw InputError("mixed-integer problem: C has " + std::to_string(p.C.cols()) +
                     " columns, H has " + std::to_string(n));
  if (p.d.size() != p.C.rows()) throw InputError("mixed-integer problem: d has the wrong size");
  if (!p.g.allFinite()) throw InputError("mixed-integer problem: g is not finite");
  if (p.relaxed.size() != 0 && p.relaxed.size() != n)
    throw InputError("mixed-integer problem: the relaxed solution has the wrong size");
  for (int i : p.integer_variables)
    if (i < 0 || i >= n)
      throw InputError("mixed-integer problem: integer variable index " + std::to_string(i) +
                       " out of range");
  double hmax = 0;
  for (int k = 0; k < p.H.outerSize(); ++k)
    for (SpMat::InnerIterator it(p.H, k); it; ++it) {
      if (!std::isfinite(it.value())) throw InputError("mixed-integer problem: H is not finite");
      hmax = std::max(hmax, std::abs(it.value()));
    }
  SpMat asym = SpMat(p.H.transpose()) - p.H;
  for (int k = 0; k < asym.outerSize(); ++k)
    for (SpMat::InnerIterator it(asym, k); it; ++it)
      if (std::abs(it.value()) > 1e-12 * hmax)
        throw InputError("mixed-integer problem: H is not symmetric at (" +
                         std::to_string(it.row()) + ", " + std::to_string(it.col()) + ")");
}

void validate_options(const MixedIntegerOptions& options) {
  if (options.variables_per_step < 1) throw InputError("mixed-integer options: variables_per_step < 1");
  if (options.local_max_iterations < 0) throw InputError("mixed-integer options: local_max_iterations < 0");
  if (options.dense_rounding_limit < 0) throw InputError("mixed-integer options: dense_rounding_limit < 0");
  if (!(options.regularization > 0)) throw InputError("mixed-integer options: regularization must be > 0");
  if (!(options.multiple_rounding_threshold >= 0 && options.multiple_rounding_threshold <= 0.5))
    throw InputError("mixed-integer options: multiple_rounding_threshold must be in [0, 0.5]");
}

double rounding_cost(RoundingCost kind, double y, double stiffness) {
  double r = std::round(y) - y;
  return kind == RoundingCost::Distance ? std::abs(r) : r * r * stiffness;
}

// The problem over the free variables y of the constraint elimination x = P y + q:
// minimize 1/2 yᵀ A y − bᵀ y + energy_constant.
struct ReducedProblem {
  std::vector<char> integer_x;  // is x_i an integer variable
  ConstraintElimination el;
  SpMat A;
  Eigen::VectorXd b;
  double energy_constant = 0;
  std::vector<char> integer;  // is y_j an integer variable
};

ReducedProblem reduce(const MixedIntegerProblem& problem, MixedIntegerResult& res) {
  const int n = static_cast<int>(problem.H.rows());
  ReducedProblem rp;
  rp.integer_x.assign(n, 0);
  for (int i : problem.integer_variables) rp.integer_x[i] = 1;

  SpMat C = problem.C;
  if (C.cols() != n) C.resize(0, n);
  rp.el = eliminate_constraints(C, problem.d, rp.integer_x);
  const ConstraintElimination& el = rp.el;
  res.redundant_constraints = static_cast<int>(el.redundant_rows.size());
  const int nr = static_cast<int>(el.free_variables.size());
  res.reduced_variables = nr;
  res.eliminated_variables = n - nr;

  SpMat identity(nr, nr);
  identity.setIdentity();
  if (nr == n) {
    rp.A = problem.H + 0.0 * identity;  // keeps every diagonal entry in the pattern
    rp.b = problem.g;
  } else {
    SpMat HP = problem.H * el.P;
    rp.A = SpMat(el.P.transpose()) * HP + 0.0 * identity;
    rp.b = el.P.transpose() * (problem.g - problem.H * el.q);
  }
  rp.A.makeCompressed();
  rp.energy_constant = 0.5 * el.q.dot(problem.H * el.q) - problem.g.dot(el.q);

  rp.integer.assign(nr, 0);
  for (int i = 0; i < n; ++i) {
    if (!rp.integer_x[i]) continue;
    if (el.reduced_index[i] >= 0)
      rp.integer[el.reduced_index[i]] = 1;
    else
      ++res.integer_eliminated;
  }
  return rp;
}

// What the rounding phases share: the pinned system, its current solution y, the checks and the
// integer variables still open.
struct RoundingState {
  RoundingState(const ReducedProblem& p, const MixedIntegerOptions& o, const Progress& pr,
                MixedIntegerResult& r)
      : problem(p),
        options(o),
        progress(pr),
        res(r),
        folds(o.folds, p.A, p.b, p.el.P, p.el.q, p.integer),
        sys(p.A, p.b, o.regularization, o.linear_solver),
        guard(o.check, p.el.P, p.el.q),
        y(Eigen::VectorXd::Zero(p.A.rows())) {}

  int reduced_size() const { return static_cast<int>(problem.A.rows()); }

  // Pins the free variables without any energy term (undetermined) to 0 and lists the open
  // integer variables.
  void open_integers() {
    const int nr = reduced_size();
    for (int j = 0; j < nr; ++j) {
      bool empty = true;
      for (SpMat::InnerIterator it(problem.A, j); it && empty; ++it) empty = it.value() == 0.0;
      if (empty) {
        sys.fix(j, 0.0);
        guard.fix(j, 0.0);
        ++res.zero_energy_variables;
      }
    }
    for (int j = 0; j < nr; ++j)
      if (problem.integer[j]) {
        ++res.integer_free;
        if (!sys.fixed(j)) remaining.push_back(j);
      }
    total = left = static_cast<int>(remaining.size());
  }

  // Re-factorizes the pinned system and solves it from the current y.
  void solve_pinned() {
    sys.factorize();
    y = sys.solve(y);
    ++res.full_solves;
    y_exact = true;
  }

  // Fixes variable j alone to the rounding check's choice for its current value.
  void round_alone(int j) {
    y[j] = guard.choose(j, y[j]);
    guard.fix(j, y[j]);
    sys.fix(j, y[j]);
  }

  void drop_fixed_from_remaining() {
    std::vector<int> still;
    for (int j : remaining)
      if (!sys.fixed(j)) still.push_back(j);
    remaining.swap(still);
  }

  // Reports progress every percent of the integers rounded.
  void tick() {
    if (total == 0) return;
    int done = total - left;
    if (done - last_reported >= std::max(1, total / 100) || left == 0) {
      last_reported = done;
      report(progress, static_cast<double>(done) / total, kPhase);
    }
  }

  const ReducedProblem& problem;
  const MixedIntegerOptions& options;
  const Progress& progress;
  MixedIntegerResult& res;
  detail::FoldGuard folds;
  detail::PinnedSystem sys;
  detail::RoundingGuard guard;
  Eigen::VectorXd y;
  std::vector<int> remaining;  // free integer variables not yet rounded, ascending
  int total = 0, left = 0, last_reported = 0;
  bool y_exact = true;  // y solves the pinned system exactly (no pending change)
};

// The largest |A_ij|: with |b| and |y| it scales the residual tests of a solution given or refined.
double max_abs_coefficient(const SpMat& A) {
  double a_max = 0;
  for (int e = 0; e < A.nonZeros(); ++e) a_max = std::max(a_max, std::abs(A.valuePtr()[e]));
  return a_max;
}

// b - A y with the pinned rows zeroed: the reduced gradient on the free variables.
Eigen::VectorXd free_residual(const SpMat& A, const Eigen::VectorXd& b, const Eigen::VectorXd& y,
                              const detail::PinnedSystem& sys) {
  Eigen::VectorXd r = b - A * y;
  for (int j = 0; j < r.size(); ++j)
    if (sys.fixed(j)) r[j] = 0.0;
  return r;
}

// Takes the caller's relaxed optimum x as the start when it checks out: x = P y + q and the
// reduced gradient A y - b of the free variables vanish to round-off.
bool take_relaxed(const Eigen::VectorXd& x, const ReducedProblem& rp, RoundingState& s) {
  if (!x.allFinite()) return false;
  const int nr = s.reduced_size();
  Eigen::VectorXd y(nr);
  for (int j = 0; j < nr; ++j) y[j] = s.sys.fixed(j) ? 0.0 : x[rp.el.free_variables[j]];
  const double x_scale = x.lpNorm<Eigen::Infinity>() + 1e-300;
  if ((rp.el.P * y + rp.el.q - x).lpNorm<Eigen::Infinity>() > 1e-12 * x_scale) return false;
  const Eigen::VectorXd r = free_residual(rp.A, rp.b, y, s.sys);
  if (!(r.norm() <= 1e-12 * (rp.b.norm() + max_abs_coefficient(rp.A) * y.norm()) + 1e-300)) return false;
  s.y = std::move(y);
  s.y_exact = true;
  return true;
}

// Every open integer at once to the check's choice for its relaxed value.
void round_directly(RoundingState& s) {
  for (int j : s.remaining) s.round_alone(j);
  s.left = 0;
  s.res.rounding_steps = 1;
  s.y_exact = false;
  s.tick();
}

struct HeapEntry {
  double cost;
  int var;
  int version;
  bool operator>(const HeapEntry& o) const { return cost != o.cost ? cost > o.cost : var > o.var; }
};

// The Gauss-Seidel phase's greedy order: open integer variables by rounding cost, cheapest
// first. An entry is stale once its variable is fixed or queued again with a newer value.
class RoundingQueue {
 public:
  RoundingQueue(const SpMat& A, RoundingCost kind)
      : kind_(kind), stiffness_(A.rows(), 0.0), version_(A.rows(), 0) {
    for (int j = 0; j < A.outerSize(); ++j)
      for (SpMat::InnerIterator it(A, j); it; ++it)
        if (it.row() == j) stiffness_[j] = it.value();
  }

  void push(int j, double yj) { heap_.push({rounding_cost(kind_, yj, stiffness_[j]), j, ++version_[j]}); }

  void rebuild(const RoundingState& s) {
    heap_ = {};
    for (int j : s.remaining)
      if (!s.sys.fixed(j)) push(j, s.y[j]);
  }

  // The cheapest open variable, taken off the queue; −1 once the queue is empty.
  int pop(const detail::PinnedSystem& sys) {
    while (!heap_.empty()) {
      const HeapEntry h = heap_.top();
      heap_.pop();
      if (!stale(h, sys)) return h.var;
    }
    return -1;
  }

  // Multiple rounding: after the step's greedy picks, every next variable in the greedy order
  // whose relaxed value lies within `threshold` of its nearest integer joins the step (the
  // relaxed solution decides it); the first one farther away ends the batch and stays queued.
  void take_unambiguous(const Eigen::VectorXd& y, double threshold, const detail::PinnedSystem& sys,
                        std::vector<int>& picked) {
    while (!heap_.empty()) {
      const HeapEntry h = heap_.top();
      if (stale(h, sys)) {
        heap_.pop();
        continue;
      }
      if (!(std::abs(std::round(y[h.var]) - y[h.var]) <= threshold)) return;
      heap_.pop();
      picked.push_back(h.var);
    }
  }

  size_t size() const { return heap_.size(); }

 private:
  bool stale(const HeapEntry& h, const detail::PinnedSystem& sys) const {
    return sys.fixed(h.var) || h.version != version_[h.var];
  }

  RoundingCost kind_;
  std::vector<double> stiffness_;
  std::vector<int> version_;
  std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<HeapEntry>> heap_;
};

// The variables of one Gauss-Seidel rounding step: the cheapest `variables_per_step` (never
// leaving fewer than the dense phase's limit open), then the unambiguous ones after them.
void pick_step(RoundingQueue& queue, const RoundingState& s, std::vector<int>& picked) {
  picked.clear();
  const int want = std::min(s.options.variables_per_step, s.left - s.options.dense_rounding_limit);
  while (static_cast<int>(picked.size()) < want) {
    const int j = queue.pop(s.sys);
    if (j < 0) break;
    picked.push_back(j);
  }
  if (picked.empty()) throw SolverError("internal: rounding queue ran dry");
  if (s.options.multiple_rounding_threshold > 0)
    queue.take_unambiguous(s.y, s.options.multiple_rounding_threshold, s.sys, picked);
}

// Rounds until `dense_rounding_limit` integers are left, relaxing the neighbourhood of each
// step's variables by local Gauss-Seidel, or re-solving the pinned system when that does not
// converge.
void round_with_gauss_seidel(RoundingState& s) {
  const int nr = s.reduced_size();
  detail::LocalGaussSeidel gs(s.problem.A, s.problem.b);
  for (int j = 0; j < nr; ++j)
    if (s.sys.fixed(j)) gs.fix(j);
  RoundingQueue queue(s.problem.A, s.options.rounding_cost);
  queue.rebuild(s);
  std::vector<int> picked, touched;
  std::vector<int> requeued(nr, -1);  // the step that last re-queued a variable
  while (s.left > s.options.dense_rounding_limit) {
    pick_step(queue, s, picked);
    for (int j : picked) {
      s.round_alone(j);
      gs.fix(j);
      --s.left;
    }
    ++s.res.rounding_steps;
    touched.clear();
    bool ok = s.options.local_updates &&
              gs.run(picked, s.y, s.options.local_max_iterations, s.options.local_tolerance, touched,
                     s.res.gauss_seidel_updates);
    if (ok) {
      ++s.res.local_solves;
      // One fresh entry per touched variable (the pop order depends only on the entries'
      // (cost, index), not on the order they were pushed in).
      for (int j : touched)
        if (s.problem.integer[j] && !s.sys.fixed(j) && requeued[j] != s.res.rounding_steps) {
          requeued[j] = s.res.rounding_steps;
          queue.push(j, s.y[j]);
        }
      s.y_exact = false;
      // Stale entries pile up (one per touch); compact the queue when they dominate.
      if (queue.size() > 4 * static_cast<size_t>(s.left) + 1024) queue.rebuild(s);
    } else {
      s.solve_pinned();
      queue.rebuild(s);
    }
    s.tick();
  }
  s.drop_fixed_from_remaining();
}

// Once every variable of the prepared local update is fixed, its neighbourhood takes the local
// solution of the chosen values: later updates start from it.
void commit_local_update(detail::FoldGuard& folds, const detail::PinnedSystem& sys, Eigen::VectorXd& y) {
  const std::vector<int>& vars = folds.prepared();
  if (vars.empty()) return;
  std::vector<double> values;
  for (int j : vars) {
    if (!sys.fixed(j)) return;
    values.push_back(y[j]);
  }
  folds.commit(values, y);
  folds.clear();
}

// A single rounding with the fold check prepared for variable j: among the floor, the ceiling
// and the rounding check's choice, the fewest folds, then the fewest check violations, then the
// least energy increase (v − y)² / (2 variance) win.
double choose_with_folds(const detail::FoldGuard& folds, detail::RoundingGuard& guard, int j,
                            double y, double variance, double guarded, int& rejections) {
  const double lower = std::floor(y);
  double best = guarded;
  int best_violations = guard.violations_with(j, guarded), best_folds = folds.folds({guarded});
  double best_cost = (guarded - y) * (guarded - y) / std::max(variance, 1e-300);
  for (double candidate : {lower, lower + 1}) {
    if (candidate == guarded) continue;
    const int violations = guard.violations_with(j, candidate);
    const int count = folds.folds({candidate});
    const double cost = (candidate - y) * (candidate - y) / std::max(variance, 1e-300);
    if (std::make_tuple(count, violations, cost) < std::make_tuple(best_folds, best_violations, best_cost)) {
      best = candidate, best_violations = violations, best_folds = count, best_cost = cost;
    }
  }
  if (best != guarded) ++rejections;
  return best;
}

// The dense phase: exact greedy rounding on the Schur complement of the continuous variables,
// the open integers (positions 0..k−1 of `remaining`) conditioned one by one. Expects y to
// solve the pinned system exactly.
class DenseRounding {
 public:
  // sigma: the covariance block (A_p^{-1})_{R,R} of the open integers R = s.remaining.
  DenseRounding(RoundingState& s, Eigen::MatrixXd sigma)
      : s_(s),
        remaining_(s.remaining),
        k_(static_cast<int>(s.remaining.size())),
        dc_(std::move(sigma)),
        yr_(k_),
        done_(k_, 0),
        open_(k_),
        apart_(s.guard, s.remaining, s.reduced_size(), largest_variance()) {
    for (int p = 0; p < k_; ++p) yr_[p] = s.y[remaining_[p]];
    // The fold check's local updates start from y: the open integers at their current means.
    position_.assign(s.folds.active() ? s.reduced_size() : 0, -1);
    for (int t = 0; t < k_ && s.folds.active(); ++t) position_[remaining_[t]] = t;
    view_ = {[this](int p) { return dc_.variance(p); },
             [this](int p, int q) { return dc_.covariance(p, q); },
             [this](int p, double target) { fix_position(p, target); },
             [this](int p) { return choose(p); },
             [this](int p, int q) {
               if (s_.folds.active()) prepare_folds(p, q);
             },
             [this](double a, double b) { return s_.folds.folds({a, b}); }};
    view_.folds_first = s.folds.active();
  }
  DenseRounding(const DenseRounding&) = delete;
  DenseRounding& operator=(const DenseRounding&) = delete;

  void run() {
    while (open_ > 0) {
      s_.res.apart_fixed += apart_.separate(view_, yr_);
      if (open_ == 0) break;
      greedy_step();
    }
  }

 private:
  double largest_variance() const {
    double scale = 0;
    for (int p = 0; p < k_; ++p) scale = std::max(scale, dc_.variance(p));
    return scale;
  }

  void fix_position(int p, double target) {
    const int j = remaining_[p];
    s_.guard.fix(j, target);
    dc_.fix(p, target, yr_);
    done_[p] = 1;
    s_.y[j] = target;
    s_.sys.fix(j, target);
    --open_;
    --s_.left;
    commit_local_update(s_.folds, s_.sys, s_.y);
  }

  // Sets up the fold check's local update of positions p and q (either may be −1).
  void prepare_folds(int p, int q) {
    for (int t = 0; t < k_; ++t)
      if (!done_[t]) s_.y[remaining_[t]] = yr_[t];
    // The other open integers follow the decided ones as the conditioning moves them:
    // [Σ_rp Σ_rq] V⁻¹ with V the decided ones' covariance.
    const int decided[2] = {p >= 0 ? p : q, p >= 0 ? q : -1};
    Eigen::Matrix2d V = Eigen::Matrix2d::Identity();
    V(0, 0) = dc_.variance(decided[0]);
    if (decided[1] >= 0) {
      V(1, 1) = dc_.variance(decided[1]);
      V(0, 1) = V(1, 0) = dc_.covariance(decided[0], decided[1]);
    }
    const Eigen::Matrix2d Vinv = V.inverse();
    const detail::FoldGuard::Response response = [&](int j, std::array<double, 2>& slope) {
      const int t = position_[j];
      if (t < 0 || done_[t]) return false;
      const Eigen::Vector2d c(dc_.covariance(t, decided[0]), decided[1] >= 0 ? dc_.covariance(t, decided[1]) : 0.0);
      const Eigen::Vector2d w = Vinv * c;
      slope = {w[0], decided[1] >= 0 ? w[1] : 0.0};
      return std::isfinite(w[0]) && std::isfinite(w[1]);
    };
    s_.folds.prepare({remaining_[decided[0]], decided[1] >= 0 ? remaining_[decided[1]] : -1}, s_.y,
                     s_.sys.fixed_flags(), response);
  }

  // The value of position p rounded alone. A variable the fixed ones determine has no other
  // candidate: moving it would break the relation the conditioning holds it to.
  double choose(int p) {
    const double nearest = std::round(yr_[p]);
    if (apart_.determined(view_, p)) return nearest;
    const double guarded = s_.guard.choose(remaining_[p], yr_[p]);
    if (!s_.folds.active()) return guarded;
    prepare_folds(p, -1);
    return choose_with_folds(s_.folds, s_.guard, remaining_[p], yr_[p], dc_.variance(p), guarded,
                             s_.res.fold_rejections);
  }

  // Fixes the `variables_per_step` open positions of least rounding cost.
  void greedy_step() {
    order_.clear();
    for (int p = 0; p < k_; ++p) {
      if (done_[p]) continue;
      double delta = std::round(yr_[p]) - yr_[p];
      double c = s_.options.rounding_cost == RoundingCost::Distance
                     ? std::abs(delta)
                     : delta * delta / std::max(dc_.variance(p), 1e-300);
      order_.emplace_back(c, p);  // positions ascend with the reduced index: stable ties
    }
    const int want = std::min(s_.options.variables_per_step, open_);
    std::partial_sort(order_.begin(), order_.begin() + want, order_.end());
    // Targets are taken before the step's updates: a step fixes its variables jointly.
    targets_.clear();
    for (int t = 0; t < want; ++t) {
      const int p = order_[t].second;
      targets_.emplace_back(p, choose(p));
      s_.guard.fix(remaining_[p], targets_.back().second);
      if (want > 1) s_.folds.clear();  // a step's local updates are not additive
    }
    for (const auto& [p, target] : targets_) fix_position(p, target);
    ++s_.res.rounding_steps;
    ++s_.res.dense_steps;
    s_.tick();
  }

  RoundingState& s_;
  const std::vector<int>& remaining_;
  const int k_;
  detail::DenseConditioning dc_;
  Eigen::VectorXd yr_;  // the current means of the positions
  std::vector<char> done_;
  int open_;
  detail::ApartRounding apart_;
  std::vector<int> position_;  // reduced index -> position, for the fold check
  detail::DenseView view_;
  std::vector<std::pair<double, int>> order_;
  std::vector<std::pair<int, double>> targets_;
};

// The final solve after the dense phase from the factorization the phase started with (see the
// file comment of mixed_integer_solver.h): y0 solved the pinned system with the open integers R
// free; once R is fixed too, a correction d of the free variables F solves A_FF d_F = r_F (the
// residual) with d_R = 0, i.e. d = A_p^{-1} (r + E_R mu) with Sigma mu = -(A_p^{-1} r)_R.
class FinalFromDenseFactor {
 public:
  FinalFromDenseFactor(const Eigen::MatrixXd& sigma, const Eigen::VectorXd& y0, const std::vector<int>& open)
      : llt_(sigma), y0_(y0), open_(open) {}

  // Whether to take this path: by the option, or when the dense Cholesky of Sigma (k^3/3
  // operations) and a few solves cost less than a new sparse factorization.
  static bool wanted(FinalSolve mode, int k, const SparseCholesky& chol) {
    if (mode != FinalSolve::Cheaper) return mode == FinalSolve::Reuse;
    return static_cast<double>(k) * k * k / 3.0 <= chol.factorization_flops();
  }

  // Sets s.y to the exact optimum with every integer fixed; false (s.y untouched) when the
  // refinement does not reach round-off.
  bool apply(RoundingState& s) const {
    if (llt_.info() != Eigen::Success) return false;
    const SpMat& A = s.problem.A;
    const Eigen::VectorXd& b = s.problem.b;
    const int n = s.reduced_size();
    Eigen::VectorXd y = y0_;
    for (int j : open_) y[j] = s.y[j];
    const double a_max = max_abs_coefficient(A);
    auto residual = [&](Eigen::VectorXd& r) {
      r = free_residual(A, b, y, s.sys);
      return r.norm();
    };
    Eigen::VectorXd r, e = Eigen::VectorXd::Zero(n), mu(open_.size());
    double norm = residual(r), previous = std::numeric_limits<double>::infinity();
    const SparseCholesky& chol = s.sys.cholesky();
    auto scale = [&]() { return b.norm() + a_max * y.norm() + 1e-300; };
    for (int it = 0; it < 6 && norm > 1e-15 * scale() && norm < 0.5 * previous; ++it) {
      Eigen::VectorXd d = chol.solve(r);
      for (size_t t = 0; t < open_.size(); ++t) mu[t] = -d[open_[t]];
      mu = llt_.solve(mu);
      for (size_t t = 0; t < open_.size(); ++t) e[open_[t]] = mu[t];
      d += chol.solve(e);
      for (int j = 0; j < n; ++j)
        if (!s.sys.fixed(j)) y[j] += d[j];
      previous = norm;
      norm = residual(r);
    }
    if (!(norm <= 1e-12 * scale())) return false;
    s.y = std::move(y);
    return true;
  }

 private:
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd y0_;
  std::vector<int> open_;
};

void round_densely(RoundingState& s) {
  if (!s.y_exact || s.sys.fixed_at_factorization() != s.sys.fixed_count()) s.solve_pinned();
  Eigen::MatrixXd sigma = s.sys.cholesky().inverse_block(s.remaining);
  std::optional<FinalFromDenseFactor> final_solve;
  if (!s.sys.regularized() &&
      FinalFromDenseFactor::wanted(s.options.final_solve, static_cast<int>(s.remaining.size()), s.sys.cholesky()))
    final_solve.emplace(sigma, s.y, s.remaining);
  const int factorizations = s.sys.cholesky().factorizations();
  DenseRounding dense(s, std::move(sigma));
  dense.run();
  s.y_exact = false;
  if (final_solve && s.sys.cholesky().factorizations() == factorizations && final_solve->apply(s)) {
    s.y_exact = true;
    s.res.final_solve_reused = true;
  }
}

// The continuous variables' exact optimum with every integer fixed, and the checks' counts.
void finish_rounding(RoundingState& s) {
  bool any_free = false;
  for (int j = 0; j < s.reduced_size() && !any_free; ++j) any_free = !s.sys.fixed(j);
  if (!s.y_exact && any_free) s.solve_pinned();
  s.res.regularized = s.sys.ever_regularized();
  s.res.check_rejections = s.guard.rejections();
  s.res.fold_checks = s.folds.checks();
  s.res.check_violations = s.guard.violations();
}

void back_substitute(const MixedIntegerProblem& problem, const ReducedProblem& rp, const Eigen::VectorXd& y,
                     MixedIntegerResult& res) {
  res.x = rp.el.P * y + rp.el.q;
  for (int i = 0; i < static_cast<int>(rp.integer_x.size()); ++i)
    if (rp.integer_x[i]) res.x[i] = std::round(res.x[i]);
  res.energy = 0.5 * res.x.dot(problem.H * res.x) - problem.g.dot(res.x);
  if (problem.C.rows() > 0) {
    res.max_constraint_residual = (problem.C * res.x - problem.d).lpNorm<Eigen::Infinity>();
  }
}

}  // namespace

MixedIntegerResult solve_mixed_integer(const MixedIntegerProblem& problem,
                                       const MixedIntegerOptions& options,
                                       const Progress& progress) {
  validate(problem);
  validate_options(options);
  MixedIntegerResult res;

  // 1. Eliminate the constraints: x = P y + q.
  auto t0 = Clock::now();
  report(progress, 0.0, "constraint elimination");
  const ReducedProblem rp = reduce(problem, res);
  RoundingState s(rp, options, progress, res);
  s.open_integers();
  res.seconds_elimination = seconds_since(t0);

  // 2. Relaxed solve.
  auto t1 = Clock::now();
  report(progress, 0.0, "relaxed solve");
  res.relaxed_given = problem.relaxed.size() > 0 && take_relaxed(problem.relaxed, rp, s);
  if (!res.relaxed_given) s.solve_pinned();
  res.relaxed_energy = 0.5 * s.y.dot(rp.A * s.y) - rp.b.dot(s.y) + rp.energy_constant;
  res.relaxed_x = rp.el.P * s.y + rp.el.q;
  if (options.check.relaxed) options.check.relaxed(res.relaxed_x);
  res.seconds_relaxed = seconds_since(t1);

  // 3. Rounding: all at once, or greedy by local updates and then exactly on the dense block.
  auto t2 = Clock::now();
  if (options.direct_rounding && s.left > 0) round_directly(s);
  if (s.left > options.dense_rounding_limit) round_with_gauss_seidel(s);
  if (s.left > 0) round_densely(s);
  finish_rounding(s);
  res.seconds_rounding = seconds_since(t2);
  report(progress, 1.0, kPhase);

  // 4. Back substitution.
  back_substitute(problem, rp, s.y, res);
  return res;
}

}  // namespace lq
