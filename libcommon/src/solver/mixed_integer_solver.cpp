#include "lq/solver/mixed_integer_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <queue>
#include <string>
#include <tuple>

#include <Eigen/LU>

#include "lq/solver/constraint_elimination.h"
#include "lq/util/errors.h"
#include "apart_rounding.h"
#include "fold_guard.h"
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

// Local Gauss-Seidel on A y = b with pinned variables, seeded by the neighbours of the variables
// just fixed (MIQ's local update). Returns false when it needs more than max_updates updates.
// Hot loop of the field stage (tens of millions of updates): one state byte per variable (free,
// queued, fixed), a ring buffer as queue and precomputed inverse diagonals.
class LocalGaussSeidel {
 public:
  LocalGaussSeidel(const SpMat& A, const Eigen::VectorXd& b)
      : A_(A), b_(b), state_(A.rows(), kFree), ring_(std::max<Eigen::Index>(16, A.rows() + 1)) {
    inv_diag_.assign(A.rows(), 0.0);
    for (int j = 0; j < A.outerSize(); ++j)
      for (SpMat::InnerIterator it(A, j); it; ++it)
        if (it.row() == j && it.value() > 0) inv_diag_[j] = 1.0 / it.value();
  }

  void fix(int j) { state_[j] = kFixed; }

  bool run(const std::vector<int>& seeds, Eigen::VectorXd& y, int max_updates, double tolerance,
           std::vector<int>& touched, int& updates) {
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

 private:
  enum : char { kFree = 0, kQueued = 1, kFixed = 2 };
  void push(int i) {
    if (state_[i] != kFree) return;  // fixed, or queued already (this includes i itself)
    state_[i] = kQueued;
    ring_[tail_] = i;
    tail_ = tail_ + 1 == ring_.size() ? 0 : tail_ + 1;
  }
  const SpMat& A_;
  const Eigen::VectorXd& b_;
  std::vector<double> inv_diag_;
  std::vector<char> state_;
  std::vector<int> ring_;  // at most one entry per variable: n + 1 slots never overflow
  size_t head_ = 0, tail_ = 0;
};

double rounding_cost(RoundingCost kind, double y, double stiffness) {
  double r = std::round(y) - y;
  return kind == RoundingCost::Distance ? std::abs(r) : r * r * stiffness;
}

// Greedy conditioning of a Gaussian: Sigma is the covariance (A^{-1} block) of the remaining
// integer variables. Fixing position p to v moves y by Sigma_{:,p} (v - y_p) / Sigma_pp and
// replaces Sigma by Sigma - Sigma_{:,p} Sigma_{p,:} / Sigma_pp. The rank-one downdates are
// delayed and applied in blocks (one matrix product per `kBlock` fixes): the current column is
// Sigma_{:,p} - U U_{p,:}^T with U the pending scaled columns. Only the lower triangle of Sigma
// is kept, and each block drops the rows of the positions it fixed (their variance is gone), so
// the work shrinks with the positions left.
class DenseConditioning {
 public:
  explicit DenseConditioning(Eigen::MatrixXd sigma)
      : S_(std::move(sigma)), U_(S_.rows(), kBlock), var_(S_.diagonal()) {
    const Eigen::Index k = S_.rows();
    row_of_.resize(k);
    pos_of_.resize(k);
    for (Eigen::Index i = 0; i < k; ++i) row_of_[i] = pos_of_[i] = static_cast<int>(i);
  }

  double variance(int p) const { return var_[p]; }

  //! The current covariance of positions p and q (0 once either is fixed and compacted away).
  double covariance(int p, int q) const {
    const int rp = row_of_[p], rq = row_of_[q];
    if (rp < 0 || rq < 0) return 0.0;
    double c = rq >= rp ? S_(rq, rp) : S_(rp, rq);
    if (pending_ > 0) c -= U_.row(rq).head(pending_).dot(U_.row(rp).head(pending_));
    return c;
  }

  void fix(int p, double target, Eigen::VectorXd& y) {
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

 private:
  // Applies the pending downdates and drops the rows and columns of the positions fixed so far:
  // later steps never read them again, so the update shrinks with the positions left.
  void flush() {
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

  static constexpr int kBlock = 48;
  Eigen::MatrixXd S_;
  Eigen::MatrixXd U_;
  Eigen::VectorXd var_;
  std::vector<int> row_of_, pos_of_, fixed_;
  int pending_ = 0;
};

struct HeapEntry {
  double cost;
  int var;
  int version;
  bool operator>(const HeapEntry& o) const { return cost != o.cost ? cost > o.cost : var > o.var; }
};

using RoundingHeap = std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<HeapEntry>>;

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

// Multiple rounding: after the step's greedy picks, every next variable in the greedy order whose
// relaxed value lies within `threshold` of its nearest integer joins the step (the relaxed
// solution decides it); the first one farther away ends the batch and stays queued.
void take_unambiguous(RoundingHeap& heap, const std::vector<int>& version, const Eigen::VectorXd& y,
                      double threshold, const detail::PinnedSystem& sys, std::vector<int>& picked) {
  while (!heap.empty()) {
    const HeapEntry h = heap.top();
    if (sys.fixed(h.var) || h.version != version[h.var]) {
      heap.pop();
      continue;
    }
    if (!(std::abs(std::round(y[h.var]) - y[h.var]) <= threshold)) return;
    heap.pop();
    picked.push_back(h.var);
  }
}

}  // namespace

MixedIntegerResult solve_mixed_integer(const MixedIntegerProblem& problem,
                                       const MixedIntegerOptions& options,
                                       const Progress& progress) {
  validate(problem);
  if (options.variables_per_step < 1) throw InputError("mixed-integer options: variables_per_step < 1");
  if (options.local_max_iterations < 0) throw InputError("mixed-integer options: local_max_iterations < 0");
  if (options.dense_rounding_limit < 0) throw InputError("mixed-integer options: dense_rounding_limit < 0");
  if (!(options.regularization > 0)) throw InputError("mixed-integer options: regularization must be > 0");
  if (!(options.multiple_rounding_threshold >= 0 && options.multiple_rounding_threshold <= 0.5))
    throw InputError("mixed-integer options: multiple_rounding_threshold must be in [0, 0.5]");

  MixedIntegerResult res;
  const int n = static_cast<int>(problem.H.rows());
  auto t0 = Clock::now();
  report(progress, 0.0, "constraint elimination");

  std::vector<char> is_integer(n, 0);
  for (int i : problem.integer_variables) is_integer[i] = 1;

  // 1. Eliminate the constraints: x = P y + q.
  SpMat C = problem.C;
  if (C.cols() != n) C.resize(0, n);
  ConstraintElimination el = eliminate_constraints(C, problem.d, is_integer);
  res.redundant_constraints = static_cast<int>(el.redundant_rows.size());
  const int nr = static_cast<int>(el.free_variables.size());
  res.reduced_variables = nr;
  res.eliminated_variables = n - nr;

  SpMat identity(nr, nr);
  identity.setIdentity();
  SpMat A;
  Eigen::VectorXd b;
  if (nr == n) {
    A = problem.H + 0.0 * identity;  // keeps every diagonal entry in the pattern
    b = problem.g;
  } else {
    SpMat HP = problem.H * el.P;
    A = SpMat(el.P.transpose()) * HP + 0.0 * identity;
    b = el.P.transpose() * (problem.g - problem.H * el.q);
  }
  A.makeCompressed();
  const double energy_constant = 0.5 * el.q.dot(problem.H * el.q) - problem.g.dot(el.q);

  std::vector<char> red_integer(nr, 0);
  for (int i = 0; i < n; ++i) {
    if (!is_integer[i]) continue;
    if (el.reduced_index[i] >= 0)
      red_integer[el.reduced_index[i]] = 1;
    else
      ++res.integer_eliminated;
  }

  detail::FoldGuard folds(options.folds, A, b, el.P, el.q, red_integer);
  detail::PinnedSystem sys(A, b, options.regularization, options.linear_solver);
  detail::RoundingGuard guard(options.check, el.P, el.q);
  // Free variables without any energy term are undetermined: pin them to 0.
  for (int j = 0; j < nr; ++j) {
    bool empty = true;
    for (SpMat::InnerIterator it(A, j); it && empty; ++it) empty = it.value() == 0.0;
    if (empty) {
      sys.fix(j, 0.0);
      guard.fix(j, 0.0);
      ++res.zero_energy_variables;
    }
  }
  std::vector<int> remaining;  // free integer variables not yet rounded, ascending
  for (int j = 0; j < nr; ++j)
    if (red_integer[j]) {
      ++res.integer_free;
      if (!sys.fixed(j)) remaining.push_back(j);
    }
  res.seconds_elimination = seconds_since(t0);

  // 2. Relaxed solve.
  auto t1 = Clock::now();
  report(progress, 0.0, "relaxed solve");
  Eigen::VectorXd y = Eigen::VectorXd::Zero(nr);
  sys.factorize();
  ++res.full_solves;
  y = sys.solve(y);
  res.relaxed_energy = 0.5 * y.dot(A * y) - b.dot(y) + energy_constant;
  res.seconds_relaxed = seconds_since(t1);

  // 3. Rounding.
  auto t2 = Clock::now();
  const int total = static_cast<int>(remaining.size());
  int left = total;
  int last_reported = 0;
  auto tick = [&]() {
    if (total == 0) return;
    int done = total - left;
    if (done - last_reported >= std::max(1, total / 100) || left == 0) {
      last_reported = done;
      report(progress, static_cast<double>(done) / total, kPhase);
    }
  };
  bool y_exact = true;  // y solves the pinned system exactly (no pending change)

  if (options.direct_rounding && left > 0) {
    for (int j : remaining) {
      y[j] = guard.choose(j, y[j]);
      guard.fix(j, y[j]);
      sys.fix(j, y[j]);
    }
    left = 0;
    res.rounding_steps = 1;
    y_exact = false;
    tick();
  }

  // 3a. Gauss-Seidel phase.
  const int dense_limit = options.dense_rounding_limit;
  if (left > dense_limit) {
    LocalGaussSeidel gs(A, b);
    for (int j = 0; j < nr; ++j)
      if (sys.fixed(j)) gs.fix(j);
    std::vector<double> stiffness(nr, 0.0);
    for (int j = 0; j < A.outerSize(); ++j)
      for (SpMat::InnerIterator it(A, j); it; ++it)
        if (it.row() == j) stiffness[j] = it.value();
    std::vector<int> version(nr, 0);
    RoundingHeap heap;
    auto rebuild = [&]() {
      heap = {};
      for (int j : remaining)
        if (!sys.fixed(j)) heap.push({rounding_cost(options.rounding_cost, y[j], stiffness[j]), j, ++version[j]});
    };
    rebuild();
    std::vector<int> picked, touched;
    std::vector<int> requeued(nr, -1);  // the step that last re-queued a variable
    while (left > dense_limit) {
      picked.clear();
      const int want = std::min(options.variables_per_step, left - dense_limit);
      while (static_cast<int>(picked.size()) < want && !heap.empty()) {
        HeapEntry h = heap.top();
        heap.pop();
        if (sys.fixed(h.var) || h.version != version[h.var]) continue;
        picked.push_back(h.var);
      }
      if (picked.empty()) throw SolverError("internal: rounding queue ran dry");
      if (options.multiple_rounding_threshold > 0)
        take_unambiguous(heap, version, y, options.multiple_rounding_threshold, sys, picked);
      for (int j : picked) {
        y[j] = guard.choose(j, y[j]);
        guard.fix(j, y[j]);
        sys.fix(j, y[j]);
        gs.fix(j);
        --left;
      }
      ++res.rounding_steps;
      touched.clear();
      bool ok = options.local_updates &&
                gs.run(picked, y, options.local_max_iterations, options.local_tolerance, touched,
                       res.gauss_seidel_updates);
      if (ok) {
        ++res.local_solves;
        // One fresh entry per touched variable (the pop order depends only on the entries'
        // (cost, index), not on the order they were pushed in).
        for (int j : touched)
          if (red_integer[j] && !sys.fixed(j) && requeued[j] != res.rounding_steps) {
            requeued[j] = res.rounding_steps;
            heap.push({rounding_cost(options.rounding_cost, y[j], stiffness[j]), j, ++version[j]});
          }
        y_exact = false;
        // Stale entries pile up (one per touch); compact the queue when they dominate.
        if (heap.size() > 4 * static_cast<size_t>(left) + 1024) rebuild();
      } else {
        sys.factorize();
        y = sys.solve(y);
        ++res.full_solves;
        y_exact = true;
        rebuild();
      }
      tick();
    }
    std::vector<int> still;
    for (int j : remaining)
      if (!sys.fixed(j)) still.push_back(j);
    remaining.swap(still);
  }

  // 3b. Dense phase: exact greedy rounding on the Schur complement of the continuous variables.
  if (left > 0) {
    if (!y_exact || sys.fixed_at_factorization() != sys.fixed_count()) {
      sys.factorize();
      y = sys.solve(y);
      ++res.full_solves;
    }
    const int k = static_cast<int>(remaining.size());
    DenseConditioning dc(sys.cholesky().inverse_block(remaining));
    Eigen::VectorXd yr(k);
    for (int p = 0; p < k; ++p) yr[p] = y[remaining[p]];
    std::vector<char> done(k, 0);
    std::vector<std::pair<double, int>> order;
    std::vector<std::pair<int, double>> targets;
    int r = k;
    auto fix_position = [&](int p, double target) {
      guard.fix(remaining[p], target);
      dc.fix(p, target, yr);
      done[p] = 1;
      y[remaining[p]] = target;
      sys.fix(remaining[p], target);
      --r;
      --left;
      commit_local_update(folds, sys, y);
    };
    double scale = 0;
    for (int p = 0; p < k; ++p) scale = std::max(scale, dc.variance(p));
    detail::ApartRounding apart(guard, remaining, nr, scale);
    // The fold check's local updates start from y: the open integers at their current means.
    std::vector<int> position(folds.active() ? nr : 0, -1);
    for (int t = 0; t < k && folds.active(); ++t) position[remaining[t]] = t;
    auto prepare = [&](int p, int q) {
      for (int t = 0; t < k; ++t)
        if (!done[t]) y[remaining[t]] = yr[t];
      // The other open integers follow the decided ones as the conditioning moves them:
      // [Σ_rp Σ_rq] V⁻¹ with V the decided ones' covariance.
      const int decided[2] = {p >= 0 ? p : q, p >= 0 ? q : -1};
      Eigen::Matrix2d V = Eigen::Matrix2d::Identity();
      V(0, 0) = dc.variance(decided[0]);
      if (decided[1] >= 0) {
        V(1, 1) = dc.variance(decided[1]);
        V(0, 1) = V(1, 0) = dc.covariance(decided[0], decided[1]);
      }
      const Eigen::Matrix2d Vinv = V.inverse();
      const detail::FoldGuard::Response response = [&](int j, std::array<double, 2>& slope) {
        const int r = position[j];
        if (r < 0 || done[r]) return false;
        const Eigen::Vector2d c(dc.covariance(r, decided[0]), decided[1] >= 0 ? dc.covariance(r, decided[1]) : 0.0);
        const Eigen::Vector2d w = Vinv * c;
        slope = {w[0], decided[1] >= 0 ? w[1] : 0.0};
        return std::isfinite(w[0]) && std::isfinite(w[1]);
      };
      folds.prepare({remaining[decided[0]], decided[1] >= 0 ? remaining[decided[1]] : -1}, y,
                    sys.fixed_flags(), response);
    };
    detail::DenseView view{[&](int p) { return dc.variance(p); },
                           [&](int p, int q) { return dc.covariance(p, q); }, fix_position, {},
                           [&](int p, int q) {
                             if (folds.active()) prepare(p, q);
                           },
                           [&](double a, double b) { return folds.folds({a, b}); }};
    view.folds_first = folds.active();
    view.choose = [&](int p) {
      const double nearest = std::round(yr[p]);
      if (apart.determined(view, p)) return nearest;
      const double guarded = guard.choose(remaining[p], yr[p]);
      if (!folds.active()) return guarded;
      prepare(p, -1);
      return choose_with_folds(folds, guard, remaining[p], yr[p], dc.variance(p), guarded,
                                  res.fold_rejections);
    };
    while (r > 0) {
      res.apart_fixed += apart.separate(view, yr);
      if (r == 0) break;
      order.clear();
      for (int p = 0; p < k; ++p) {
        if (done[p]) continue;
        double delta = std::round(yr[p]) - yr[p];
        double c = options.rounding_cost == RoundingCost::Distance
                       ? std::abs(delta)
                       : delta * delta / std::max(dc.variance(p), 1e-300);
        order.emplace_back(c, p);  // positions ascend with the reduced index: stable ties
      }
      const int want = std::min(options.variables_per_step, r);
      std::partial_sort(order.begin(), order.begin() + want, order.end());
      // Targets are taken before the step's updates: a step fixes its variables jointly.
      targets.clear();
      for (int t = 0; t < want; ++t) {
        const int p = order[t].second;
        // A variable the fixed ones determine has no other candidate: moving it would break
        // the relation the conditioning holds it to.
        targets.emplace_back(p, view.choose(p));
        guard.fix(remaining[p], targets.back().second);
        if (want > 1) folds.clear();  // a step's local updates are not additive
      }
      for (const auto& [p, target] : targets) fix_position(p, target);
      ++res.rounding_steps;
      ++res.dense_steps;
      tick();
    }
    y_exact = false;
  }

  // Final solve of the continuous variables with every integer fixed.
  bool any_free = false;
  for (int j = 0; j < nr && !any_free; ++j) any_free = !sys.fixed(j);
  if (!y_exact && any_free) {
    sys.factorize();
    y = sys.solve(y);
    ++res.full_solves;
  }
  res.regularized = sys.ever_regularized();
  res.check_rejections = guard.rejections();
  res.fold_checks = folds.checks();
  res.check_violations = guard.violations();
  res.seconds_rounding = seconds_since(t2);
  report(progress, 1.0, kPhase);

  // 4. Back substitution.
  res.x = el.P * y + el.q;
  for (int i = 0; i < n; ++i)
    if (is_integer[i]) res.x[i] = std::round(res.x[i]);
  res.energy = 0.5 * res.x.dot(problem.H * res.x) - problem.g.dot(res.x);
  if (problem.C.rows() > 0) {
    res.max_constraint_residual = (problem.C * res.x - problem.d).lpNorm<Eigen::Infinity>();
  }
  return res;
}

}  // namespace lq
