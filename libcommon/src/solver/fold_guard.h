#pragma once
//! \file fold_guard.h
//! \brief The rounding side of MixedIntegerOptions::folds (private to the solver): the local
//! update that shows, for each candidate value of the one or two reduced variables about to be
//! fixed, how many of the watched triangles end folded or collapsed nearby.
//!
//! prepare() takes the decided variables D and the current state (values y, fixed flags). The
//! neighbourhood R is every variable within FoldCheck::rings steps of D in the graph of A, never
//! expanding through a fixed variable; its unknowns I = R minus the fixed ones and D. With
//! everything outside I held at y except the open integers it reaches (they follow D as the
//! solver's exact conditioning says, the Response), the minimiser over I is affine in the values
//! t of D (one sparse factorization, 1 + |D| solves). The neighbourhood never grows through an
//! integer: a seam's translation couples the whole seam. Each triangle that touches I or D has corner
//! coordinates affine in t as well, so a candidate costs one pass over those triangles.

#include <array>
#include <functional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "lq/solver/mixed_integer_solver.h"

namespace lq::detail {

class FoldGuard {
 public:
  //! \param check  the user's fold check (may be inactive: then the guard does nothing)
  //! \param A, b   the reduced system (nr by nr, symmetric, compressed)
  //! \param P, q   the elimination x = P y + q (n by nr)
  //! \param integer per reduced variable, 1 for integers (the neighbourhood does not grow through
  //!                them)
  FoldGuard(const FoldCheck& check, const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
            const Eigen::SparseMatrix<double>& P, const Eigen::VectorXd& q, const std::vector<char>& integer);

  bool active() const { return active_; }

  //! How an open integer j other than the decided ones follows them: its slopes (per decided
  //! variable) of the solver's exact conditional mean; false if it does not (held at y).
  using Response = std::function<bool(int j, std::array<double, 2>& slope)>;
  //! Set up the local update for fixing `vars` (1 or 2 reduced variables, −1 entries ignored),
  //! with y the current values (the open integers at their current means).
  void prepare(const std::vector<int>& vars, const Eigen::VectorXd& y, const std::vector<char>& fixed,
               const Response& response);
  //! Triangles of the prepared neighbourhood with area ≤ 1e-10 when vars take `values`.
  int folds(const std::vector<double>& values) const;
  //! Write the prepared neighbourhood's local solution for `values` into y (I and the vars).
  void commit(const std::vector<double>& values, Eigen::VectorXd& y) const;
  //! Forget the prepared neighbourhood.
  void clear() { vars_.clear(); }
  //! The variables last prepared (empty if none).
  const std::vector<int>& prepared() const { return vars_; }
  int checks() const { return checks_; }

 private:
  struct Corner {  // u and v of one corner as base + Σ_d slope_d t_d
    double u0, v0;
    std::array<double, 2> du, dv;
  };

  void grow_neighbourhood(const std::vector<char>& fixed, const Response& response, int round);
  void solve_neighbourhood(const Eigen::VectorXd& y, int round);
  void collect_triangles(const Eigen::VectorXd& y, int round);

  bool active_ = false;
  int rings_ = 3;
  const Eigen::SparseMatrix<double>& A_;
  const Eigen::VectorXd& b_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> P_;
  const Eigen::VectorXd& q_;
  std::vector<std::array<int, 6>> triangles_;
  std::vector<std::vector<int>> triangles_of_;  // per reduced variable: triangles depending on it
  std::vector<char> hub_;                       // per reduced variable: integer
  std::vector<int> local_;                      // per reduced variable: index in I, −1 outside
  std::vector<int> stamp_;                      // per reduced variable: BFS / membership stamp
  std::vector<int> tri_stamp_;
  int round_ = 0;

  std::vector<int> vars_, unknowns_;
  std::vector<int> known_;                      // per reduced variable: stamp, affine in t
  std::vector<std::array<double, 2>> known_slope_;
  std::vector<int> frontier_, next_;
  std::array<double, 2> origin_ = {0.0, 0.0};   // the decided variables' values in y
  Eigen::VectorXd s0_;
  std::vector<Eigen::Triplet<double>> entries_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  std::array<Eigen::VectorXd, 2> slope_;
  std::vector<std::array<Corner, 3>> corners_;  // the prepared triangles
  int checks_ = 0;
};

}  // namespace lq::detail
