#pragma once
//! \file tangent_newton.h
//! \brief One global Newton step of a sum of corner energies (corner_energy.h) over all movable
//! vertices at once, each vertex moving in its own tangent directions (2 on the surface, 1 along a
//! curve, 0 when fixed): the projected Newton method (Teran, Sifakis, Irving, Fedkiw 2005). Each
//! corner's Hessian, reduced to the tangent directions of its three vertices, has its negative
//! eigenvalues set to zero before assembly, so the sum is positive semi-definite and, with the
//! damping, the step is a descent direction. Gauss-Seidel sweeps of single vertices move a
//! smooth error across the mesh by about one ring per sweep; this step moves it everywhere at once.

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace lq::relax {

class TangentNewton {
 public:
  //! \param[in] vertices number of vertices.
  explicit TangentNewton(int vertices);

  //! \brief Vertex v moves along the first `dims` columns of `basis` (orthonormal; dims 0, 1 or 2).
  //! Every vertex starts fixed (dims 0); set each movable vertex's basis once, before adding corners.
  void set_basis(int v, const Eigen::Matrix<double, 3, 2>& basis, int dims);
  //! \brief Add one corner: vertex `at` with edges e1 = next - at and e2 = prev - at, the corner
  //! energy's gradient g and Hessian H with respect to (e1, e2) (corner_energy_hessian()).
  void add_corner(int at, int next, int prev, const Eigen::Matrix<double, 6, 1>& g, const Eigen::Matrix<double, 6, 6>& H);
  //! \brief The step d minimizing g . d + d^T (H + damping * mean(diag H) * I) d / 2 over the
  //! tangent directions (model units per vertex; zero for fixed vertices), solved inexactly
  //! (conjugate gradients to a relative residual of 1e-3). Clears the corners. Returns all zeros
  //! if no vertex moves or the solve fails.
  std::vector<Eigen::Vector3d> solve(double damping);
  //! \brief Number of free directions (unknowns) set.
  int unknowns() const { return unknowns_; }

 private:
  std::vector<Eigen::Matrix<double, 3, 2>> basis_;
  std::vector<int> dims_, first_;  // per vertex: its directions and its first unknown (-1: fixed)
  int unknowns_ = 0;
  Eigen::VectorXd gradient_;
  std::vector<Eigen::Triplet<double>> triplets_;
};

}  // namespace lq::relax
