#include "fold_guard.h"

#include <algorithm>


#include "lq/util/errors.h"

namespace lq::detail {
namespace {

//! Twice the signed area at or below which a triangle counts as folded (the threshold of the
//! parametrization's flip counts, in grid units²).
constexpr double kFoldedArea = 1e-10;

}  // namespace

FoldGuard::FoldGuard(const FoldCheck& check, const Eigen::SparseMatrix<double>& A,
                     const Eigen::VectorXd& b, const Eigen::SparseMatrix<double>& P,
                     const Eigen::VectorXd& q, const std::vector<char>& integer)
    : active_(check.active()), rings_(check.rings), A_(A), b_(b), q_(q) {
  if (!active_) return;
  hub_ = integer;
  known_.assign(A.cols(), 0);
  known_slope_.resize(A.cols());
  if (check.rings < 0) throw InputError("mixed-integer options: fold check rings < 0");
  P_ = P;
  const int nr = static_cast<int>(A.cols());
  triangles_of_.resize(nr);
  local_.assign(nr, -1);
  stamp_.assign(nr, 0);
  triangles_ = check.positive;
  tri_stamp_.assign(triangles_.size(), 0);
  for (size_t t = 0; t < triangles_.size(); ++t)
    for (int i : triangles_[t]) {
      if (i < 0 || i >= P_.rows())
        throw InputError("mixed-integer options: fold check variable " + std::to_string(i) + " out of range");
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(P_, i); it; ++it) {
        auto& list = triangles_of_[it.col()];
        if (list.empty() || list.back() != int(t)) list.push_back(int(t));
      }
    }
}

void FoldGuard::prepare(const std::vector<int>& vars, const Eigen::VectorXd& y,
                        const std::vector<char>& fixed, const Response& response) {
  if (!active_) return;
  ++checks_;
  for (int j : unknowns_) local_[j] = -1;
  vars_.clear();
  unknowns_.clear();
  for (int j : vars)
    if (j >= 0) vars_.push_back(j);
  if (vars_.size() > 2) throw SolverError("internal: fold check of more than two variables");
  const int round = ++round_;
  // Variables whose value is known as an affine function of the decided values t:
  // y_j + Σ_d slope_d (t_d − y_{vars_d}).
  for (size_t d = 0; d < vars_.size(); ++d) {
    known_[vars_[d]] = round;
    known_slope_[vars_[d]] = {0.0, 0.0};
    known_slope_[vars_[d]][d] = 1.0;
  }
  grow_neighbourhood(fixed, response, round);
  solve_neighbourhood(y, round);
  collect_triangles(y, round);
}

void FoldGuard::grow_neighbourhood(const std::vector<char>& fixed,
                                   const Response& response, int round) {
  // Breadth-first over A's graph from the decided variables. Fixed variables and the other open
  // integers end it (a seam's translation couples the whole seam): the open integers move as
  // the solver's exact conditioning says, the fixed ones not at all.
  std::vector<int>& frontier = frontier_;
  std::vector<int>& next = next_;
  frontier = vars_;
  for (int j : vars_) stamp_[j] = round;
  for (int ring = 0; ring < rings_ && !frontier.empty(); ++ring) {
    next.clear();
    for (int j : frontier)
      for (Eigen::SparseMatrix<double>::InnerIterator it(A_, j); it; ++it) {
        const int i = static_cast<int>(it.row());
        if (stamp_[i] == round) continue;
        stamp_[i] = round;
        if (fixed[i]) continue;
        if (hub_[i]) {
          if (response(i, known_slope_[i])) known_[i] = round;
          continue;
        }
        local_[i] = static_cast<int>(unknowns_.size());
        unknowns_.push_back(i);
        next.push_back(i);
      }
    frontier.swap(next);
  }
}

void FoldGuard::solve_neighbourhood(const Eigen::VectorXd& y, int round) {
  // With everything outside the unknowns held (the known ones affine in t), the minimiser over
  // the unknowns: A_II y_I = b_I − A_{I,rest} y_rest, split into its constant and its slopes.
  const int m = static_cast<int>(unknowns_.size());
  s0_.setZero(m);
  for (auto& s : slope_) s.setZero(m);
  entries_.clear();
  for (int a = 0; a < m; ++a) {
    const int i = unknowns_[a];
    double r = b_[i];
    for (Eigen::SparseMatrix<double>::InnerIterator it(A_, i); it; ++it) {
      const int k = static_cast<int>(it.row());
      if (local_[k] >= 0) {
        entries_.emplace_back(local_[k], a, it.value());
        continue;
      }
      r -= it.value() * y[k];
      if (known_[k] == round)
        for (size_t d = 0; d < vars_.size(); ++d) slope_[d][a] -= it.value() * known_slope_[k][d];
    }
    s0_[a] = r;
  }
  if (m == 0) return;
  Eigen::SparseMatrix<double> block(m, m);
  block.setFromTriplets(entries_.begin(), entries_.end());
  ldlt_.compute(block);
  if (ldlt_.info() == Eigen::Success) {
    s0_ = ldlt_.solve(s0_);
    for (size_t d = 0; d < vars_.size(); ++d) slope_[d] = ldlt_.solve(slope_[d]);
  } else {  // a singular neighbourhood: hold it where it is
    for (int a = 0; a < m; ++a) s0_[a] = y[unknowns_[a]];
    for (auto& s : slope_) s.setZero();
  }
}

void FoldGuard::collect_triangles(const Eigen::VectorXd& y, int round) {
  // The triangles of the decided variables and of the unknowns (not those of the other open
  // integers: a whole seam side, judged where their own rounding acts), their corners as
  // base + Σ_d slope_d (t_d − y_{vars_d}).
  corners_.clear();
  auto value = [&](int j, double& base, std::array<double, 2>& slope) {
    slope = {0.0, 0.0};
    base = y[j];
    if (local_[j] >= 0) {
      base = s0_[local_[j]];
      for (size_t d = 0; d < vars_.size(); ++d) slope[d] = slope_[d][local_[j]];
    } else if (known_[j] == round) {
      slope = known_slope_[j];
    }
  };
  auto add_triangles = [&](int j) {
    for (int t : triangles_of_[j]) {
      if (tri_stamp_[t] == round) continue;
      tri_stamp_[t] = round;
      std::array<Corner, 3> tri;
      for (int k = 0; k < 3; ++k)
        for (int axis = 0; axis < 2; ++axis) {
          const int i = triangles_[t][2 * k + axis];
          double sum = q_[i];
          std::array<double, 2> ds = {0.0, 0.0};
          for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(P_, i); it; ++it) {
            double base;
            std::array<double, 2> slope;
            value(static_cast<int>(it.col()), base, slope);
            sum += it.value() * base;
            ds[0] += it.value() * slope[0];
            ds[1] += it.value() * slope[1];
          }
          (axis == 0 ? tri[k].u0 : tri[k].v0) = sum;
          (axis == 0 ? tri[k].du : tri[k].dv) = ds;
        }
      corners_.push_back(tri);
    }
  };
  for (int j : vars_) add_triangles(j);
  for (int j : unknowns_) add_triangles(j);
  origin_ = {0.0, 0.0};
  for (size_t d = 0; d < vars_.size(); ++d) origin_[d] = y[vars_[d]];
}

int FoldGuard::folds(const std::vector<double>& values) const {
  if (!active_) return 0;
  const double t0 = values.size() > 0 ? values[0] - origin_[0] : 0.0;
  const double t1 = values.size() > 1 ? values[1] - origin_[1] : 0.0;
  int count = 0;
  for (const auto& tri : corners_) {
    double u[3], v[3];
    for (int k = 0; k < 3; ++k) {
      u[k] = tri[k].u0 + tri[k].du[0] * t0 + tri[k].du[1] * t1;
      v[k] = tri[k].v0 + tri[k].dv[0] * t0 + tri[k].dv[1] * t1;
    }
    const double area = (u[1] - u[0]) * (v[2] - v[0]) - (u[2] - u[0]) * (v[1] - v[0]);
    count += !(area > kFoldedArea);
  }
  return count;
}

void FoldGuard::commit(const std::vector<double>& values, Eigen::VectorXd& y) const {
  if (!active_) return;
  for (size_t a = 0; a < unknowns_.size(); ++a) {
    double v = s0_[a];
    for (size_t d = 0; d < vars_.size(); ++d) v += slope_[d][a] * (values[d] - origin_[d]);
    y[unknowns_[a]] = v;
  }
  for (size_t d = 0; d < vars_.size(); ++d) y[vars_[d]] = values[d];
}

}  // namespace lq::detail
