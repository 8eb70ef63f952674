#include "lq/solver/constraint_elimination.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <sstream>
#include <string>

#include "lq/util/errors.h"

namespace lq {

namespace {

// Relative thresholds of the elimination. Entries below kNoise * (largest magnitude that entered
// the row during substitution) are cancellation noise and dropped; a row whose remaining
// coefficients are all below kDependent * that magnitude is linearly dependent on earlier rows.
constexpr double kNoise = 1e-14;
constexpr double kDependent = 1e-10;
constexpr double kRhsTolerance = 1e-9;
constexpr double kIntegerRatioTolerance = 1e-9;

// One eliminated row: x_pivot = rhs - sum_t coefs[t] * x_{vars[t]}.
struct EliminatedRow {
  int pivot = -1;
  int source_row = -1;
  std::vector<int> vars;
  std::vector<double> coefs;
  double rhs = 0;
};

// Dense accumulator over n variables with a list of touched entries, so that clearing costs only
// what was used.
struct Accumulator {
  std::vector<double> value;
  std::vector<char> touched;
  std::vector<int> list;
  double scale = 0;  // largest magnitude added

  explicit Accumulator(int n) : value(n, 0.0), touched(n, 0) {}

  // Returns true when v is touched for the first time.
  bool add(int v, double c) {
    scale = std::max(scale, std::abs(c));
    value[v] += c;
    if (touched[v]) return false;
    touched[v] = 1;
    list.push_back(v);
    return true;
  }
  void clear() {
    for (int v : list) {
      value[v] = 0;
      touched[v] = 0;
    }
    list.clear();
    scale = 0;
  }
};

bool near_integer(double x) {
  return std::abs(x - std::round(x)) <= kIntegerRatioTolerance * std::max(1.0, std::abs(x));
}

using RowMajor = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// The integer flags (all 0 when none are given) after checking every size and value.
std::vector<char> checked_integer_flags(const Eigen::SparseMatrix<double>& C, const Eigen::VectorXd& d,
                                        const std::vector<char>& is_integer) {
  const int n = static_cast<int>(C.cols());
  const int m = static_cast<int>(C.rows());
  if (d.size() != m)
    throw InputError("constraints: C has " + std::to_string(m) + " rows but d has " +
                     std::to_string(d.size()) + " entries");
  if (!is_integer.empty() && static_cast<int>(is_integer.size()) != n)
    throw InputError("constraints: integer flags of wrong size");
  if (!d.allFinite()) throw InputError("constraints: right-hand side d is not finite");
  return is_integer.empty() ? std::vector<char>(n, 0) : is_integer;
}

RowMajor checked_rows(const Eigen::SparseMatrix<double>& C) {
  RowMajor R = C;
  R.makeCompressed();
  for (Eigen::Index e = 0; e < R.nonZeros(); ++e)
    if (!std::isfinite(R.valuePtr()[e])) throw InputError("constraints: C has a non-finite entry");
  return R;
}

// A row's remaining terms over variables not yet eliminated.
struct Terms {
  std::vector<int> vars;
  std::vector<double> coefs;
};

// The right-hand side of a row after substituting the earlier rows, and the largest magnitude
// that entered it (for the consistency test).
struct SubstitutedRhs {
  double value = 0;
  double scale = 0;
};

// The forward pass: rows in order, each eliminating one variable in terms of the later ones.
class ForwardElimination {
 public:
  ForwardElimination(int n, const std::vector<char>& is_integer)
      : is_integer_(is_integer), order_of_(n, -1), acc_(n) {}

  // Row r of R: substitute, then either record it as redundant / rejected or eliminate a pivot.
  void add_row(const RowMajor& R, const Eigen::VectorXd& d, int r, std::vector<int>& redundant,
               std::vector<int>* rejected) {
    const SubstitutedRhs rhs = substitute_earlier(R, d, r);
    if (is_dependent()) {
      acc_.clear();
      if (std::abs(rhs.value) <= kRhsTolerance * std::max(1.0, rhs.scale)) {
        redundant.push_back(r);
        return;
      }
      if (rejected) {
        rejected->push_back(r);
        return;
      }
      std::ostringstream msg;
      msg << "constraint row " << r
          << " is inconsistent with the earlier rows: after eliminating them it reads 0 = " << rhs.value;
      throw SolverError(msg.str());
    }
    const Terms terms = surviving_terms();
    int best = continuous_pivot(terms);
    const bool integer_pivot = best < 0;
    if (integer_pivot) {
      best = integral_pivot(terms, rhs.value);
      if (best < 0 && rejected) {
        rejected->push_back(r);
        return;
      }
      if (best < 0) {
        std::ostringstream msg;
        msg << "constraint row " << r
            << " involves integer variables only and cannot be eliminated keeping integrality "
               "(its coefficients are not integer multiples of one of them, or its right-hand "
               "side is fractional)";
        throw SolverError(msg.str());
      }
    }
    eliminate(terms, best, rhs.value, r, integer_pivot);
  }

  // Back substitution to reduced row echelon form: afterwards each expression holds free
  // variables only. Rows are finalized from the last one down, so every later pivot an
  // expression refers to is final already.
  void back_substitute() {
    for (int k = static_cast<int>(rows_.size()) - 1; k >= 0; --k) {
      EliminatedRow& e = rows_[k];
      bool needs = false;
      for (int v : e.vars) needs = needs || order_of_[v] >= 0;
      if (!needs) continue;
      double rhs = e.rhs;
      for (size_t t = 0; t < e.vars.size(); ++t) {
        int v = e.vars[t];
        int j = order_of_[v];
        if (j < 0) {
          acc_.add(v, e.coefs[t]);
          continue;
        }
        const EliminatedRow& f = rows_[j];
        rhs -= e.coefs[t] * f.rhs;
        for (size_t s = 0; s < f.vars.size(); ++s) acc_.add(f.vars[s], -e.coefs[t] * f.coefs[s]);
      }
      const bool integer_pivot = is_integer_[e.pivot];
      const double noise = kNoise * acc_.scale;
      e.vars.clear();
      e.coefs.clear();
      for (int v : acc_.list) {
        double c = acc_.value[v];
        if (integer_pivot) c = std::round(c);
        if (std::abs(c) <= noise || c == 0.0) continue;
        e.vars.push_back(v);
        e.coefs.push_back(c);
      }
      e.rhs = integer_pivot ? std::round(rhs) : rhs;
      acc_.clear();
    }
  }

  // x = P y + q from the (back-substituted) rows.
  void assemble(ConstraintElimination& out) const {
    const int n = static_cast<int>(order_of_.size());
    out.reduced_index.assign(n, -1);
    out.eliminating_row.assign(n, -1);
    out.eliminated_integer.assign(n, 0);
    for (int v = 0; v < n; ++v) {
      if (order_of_[v] >= 0) continue;
      out.reduced_index[v] = static_cast<int>(out.free_variables.size());
      out.free_variables.push_back(v);
    }
    const int nf = static_cast<int>(out.free_variables.size());
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(nf);
    out.q = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < nf; ++k) trip.emplace_back(out.free_variables[k], k, 1.0);
    for (const EliminatedRow& e : rows_) {
      out.q[e.pivot] = e.rhs;
      out.eliminating_row[e.pivot] = e.source_row;
      out.eliminated_integer[e.pivot] = is_integer_[e.pivot];
      for (size_t t = 0; t < e.vars.size(); ++t)
        trip.emplace_back(e.pivot, out.reduced_index[e.vars[t]], -e.coefs[t]);
    }
    out.P.resize(n, nf);
    out.P.setFromTriplets(trip.begin(), trip.end());
  }

 private:
  // Loads row r into the accumulator and substitutes the earlier pivots in elimination order;
  // row k's expression only holds variables eliminated after k, so every push is larger than
  // the current top and each pops once.
  SubstitutedRhs substitute_earlier(const RowMajor& R, const Eigen::VectorXd& d, int r) {
    SubstitutedRhs rhs{d[r], std::abs(d[r])};
    for (RowMajor::InnerIterator it(R, r); it; ++it) {
      if (it.value() == 0.0) continue;
      if (acc_.add(static_cast<int>(it.col()), it.value()) && order_of_[it.col()] >= 0)
        heap_.push(order_of_[it.col()]);
    }
    int last = -1;
    while (!heap_.empty()) {
      int k = heap_.top();
      heap_.pop();
      if (k == last) continue;
      last = k;
      const EliminatedRow& e = rows_[k];
      double a = acc_.value[e.pivot];
      acc_.value[e.pivot] = 0.0;
      if (a == 0.0) continue;
      rhs.value -= a * e.rhs;
      rhs.scale = std::max(rhs.scale, std::abs(a * e.rhs));
      for (size_t t = 0; t < e.vars.size(); ++t) {
        int v = e.vars[t];
        if (acc_.add(v, -a * e.coefs[t]) && order_of_[v] >= 0) heap_.push(order_of_[v]);
      }
    }
    return rhs;
  }

  // Whether every coefficient left on a free variable is negligible.
  bool is_dependent() const {
    double max_abs = 0;
    for (int v : acc_.list)
      if (order_of_[v] < 0) max_abs = std::max(max_abs, std::abs(acc_.value[v]));
    return max_abs <= kDependent * acc_.scale || acc_.list.empty();
  }

  // The accumulated terms on free variables above the noise level; clears the accumulator.
  Terms surviving_terms() {
    const double noise = kNoise * acc_.scale;
    Terms out;
    for (int v : acc_.list) {
      if (order_of_[v] >= 0) continue;
      double c = acc_.value[v];
      if (std::abs(c) <= noise) continue;
      out.vars.push_back(v);
      out.coefs.push_back(c);
    }
    acc_.clear();
    return out;
  }

  // The continuous variable of largest |coefficient| (ties: smallest index), or -1.
  int continuous_pivot(const Terms& terms) const {
    const auto& vars = terms.vars;
    const auto& coefs = terms.coefs;
    int best = -1;
    for (size_t t = 0; t < vars.size(); ++t) {
      if (is_integer_[vars[t]]) continue;
      if (best < 0 || std::abs(coefs[t]) > std::abs(coefs[best]) ||
          (std::abs(coefs[t]) == std::abs(coefs[best]) && vars[t] < vars[best]))
        best = static_cast<int>(t);
    }
    return best;
  }

  // Integer variables only: x_e must be an integer combination of the others plus an integer.
  // The term of smallest |coefficient| that divides all others and the rhs, or -1.
  static int integral_pivot(const Terms& terms, double rhs) {
    const auto& vars = terms.vars;
    const auto& coefs = terms.coefs;
    std::vector<int> cand(vars.size());
    for (size_t t = 0; t < vars.size(); ++t) cand[t] = static_cast<int>(t);
    std::sort(cand.begin(), cand.end(), [&](int a, int b) {
      if (std::abs(coefs[a]) != std::abs(coefs[b])) return std::abs(coefs[a]) < std::abs(coefs[b]);
      return vars[a] < vars[b];
    });
    for (int t : cand) {
      bool ok = near_integer(rhs / coefs[t]);
      for (size_t s = 0; ok && s < vars.size(); ++s) ok = near_integer(coefs[s] / coefs[t]);
      if (ok) return t;
    }
    return -1;
  }

  // Records x_{vars[best]} = rhs / c - sum of the other terms / c (rounded for an integer pivot).
  void eliminate(const Terms& terms, int best, double rhs, int r, bool integer_pivot) {
    EliminatedRow e;
    e.pivot = terms.vars[best];
    e.source_row = r;
    const double cp = terms.coefs[best];
    e.rhs = rhs / cp;
    if (integer_pivot) e.rhs = std::round(e.rhs);
    for (size_t t = 0; t < terms.vars.size(); ++t) {
      if (static_cast<int>(t) == best) continue;
      double c = terms.coefs[t] / cp;
      if (integer_pivot) c = std::round(c);
      if (c == 0.0) continue;
      e.vars.push_back(terms.vars[t]);
      e.coefs.push_back(c);
    }
    order_of_[e.pivot] = static_cast<int>(rows_.size());
    rows_.push_back(std::move(e));
  }

  const std::vector<char>& is_integer_;
  std::vector<EliminatedRow> rows_;
  std::vector<int> order_of_;  // index into rows_ of the row that eliminated x_v
  Accumulator acc_;
  std::priority_queue<int, std::vector<int>, std::greater<int>> heap_;
};

}  // namespace

ConstraintElimination eliminate_constraints(const Eigen::SparseMatrix<double>& C, const Eigen::VectorXd& d,
                                            const std::vector<char>& is_integer_in,
                                            std::vector<int>* rejected_rows) {
  const std::vector<char> is_integer = checked_integer_flags(C, d, is_integer_in);
  const RowMajor R = checked_rows(C);
  ConstraintElimination out;
  ForwardElimination elimination(static_cast<int>(C.cols()), is_integer);
  for (int r = 0; r < static_cast<int>(C.rows()); ++r)
    elimination.add_row(R, d, r, out.redundant_rows, rejected_rows);
  elimination.back_substitute();
  elimination.assemble(out);
  return out;
}

}  // namespace lq
