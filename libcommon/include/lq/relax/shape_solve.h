#pragma once
//! \file shape_solve.h
//! \brief The global step of the relaxation's shape iterations (a local/global scheme in the
//! manner of ShapeUp, Bouaziz, Deuss, Schwartzburg, Weise, Pauly 2012, and as-rigid-as-possible
//! shape modelling): given a target square per quad (square_fit.h) it places all movable vertices
//! at once, the least-squares fit of every quad to its square plus a damping term:
//!
//!   E(x) = sum_q sum_i |x_{q,i} - c_q(x) - o_{q,i}|² + mu sum_{v movable} |x_v - y_v|²,
//!
//! c_q(x) the centroid of quad q's corners, o_{q,i} the target offsets (summing to zero), y the
//! current positions. Fixed vertices are eliminated (their positions enter the right-hand side).
//! The matrix depends on the connectivity and mu only: it is factored once and each step is
//! three back-substitutions (x, y, z). At a fixed point (x = y) the damping term vanishes: the
//! iterations converge to the undamped local/global minimizer; mu only limits each step.

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace lq::relax {

class ShapeSolve {
 public:
  //! \param[in] quads the quads' corner indices (counter-clockwise).
  //! \param[in] movable per vertex: 1 if the step may move it; vertices in no quad never move.
  //! \param[in] damping mu > 0 (dimensionless: a vertex of four quads has diagonal 3 without it).
  //! \throw InputError if mu <= 0 or an index is out of range.
  ShapeSolve(const std::vector<std::array<int, 4>>& quads, const std::vector<char>& movable, double damping);
  ~ShapeSolve();
  ShapeSolve(const ShapeSolve&) = delete;
  ShapeSolve& operator=(const ShapeSolve&) = delete;

  //! \brief The minimizer of E for the current positions y (all vertices, model units) and the
  //! target offsets (one array of four per quad, in the order of the constructor's quads).
  //! Vertices that are not movable keep their positions.
  std::vector<Eigen::Vector3d> solve(const std::vector<Eigen::Vector3d>& y,
                                     const std::vector<std::array<Eigen::Vector3d, 4>>& offsets) const;

 private:
  struct Factor;
  std::vector<std::array<int, 4>> quads_;
  std::vector<int> unknown_;  // per vertex: its unknown, or -1
  double damping_;
  std::unique_ptr<Factor> factor_;
};

}  // namespace lq::relax
