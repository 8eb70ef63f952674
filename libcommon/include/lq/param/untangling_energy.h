#pragma once
//! \file untangling_energy.h
//! \brief The ε-regularised untangling energy of one triangle (Garanzha, Kaporin, Kudryavtseva,
//! Protais, Ray, Sokolov, "Foldover-free maps in 50 lines of code", 2021), as a function of the
//! 2×2 Jacobian J of the map relative to the face's target frame:
//!   f_ε(J) = [(1−λ) tr(JᵀJ)/2 + λ (det²J + 1)/2] / χ(det J, ε),   χ(D, ε) = (D + sqrt(ε² + D²))/2.
//! χ is positive for every D when ε > 0, so inverted triangles (D ≤ 0) have a finite, large
//! energy whose gradient pushes D up; as ε → 0 it becomes a barrier against D crossing 0. The
//! first term is conformal distortion (minimal, 1, at J a rotation times a scale), the second area
//! distortion (minimal at det J = 1); both are 1 at J = Id.
//!
//! Layout: j = (J00, J01, J10, J11), J_ab = ∂g_a/∂w_b.

#include <Eigen/Core>

namespace lq {

//! \brief χ(D, ε) = (D + sqrt(ε² + D²)) / 2: a smooth positive stand-in for max(D, 0).
double untangling_chi(double D, double epsilon);

//! \brief f_ε(J). \param[in] j (J00, J01, J10, J11) \param[in] lambda in [0,1] \param[in] epsilon > 0
double untangling_energy(const Eigen::Vector4d& j, double lambda, double epsilon);

//! \brief f_ε(J) with its gradient and a positive semi-definite approximation of its Hessian
//! (the exact Hessian with negative eigenvalues clamped to 0, Teran et al. 2005's projection). f
//! depends on J only through |conformal part|² and |anti-conformal part|², so the eigenvectors are
//! known but for one 2×2 block: the projection is computed in closed form, not by a 4×4
//! eigen-solver.
//! \param[out] gradient ∂f/∂j \param[out] hessian 4×4, symmetric positive semi-definite
//! \return f_ε(J)
double untangling_energy(const Eigen::Vector4d& j, double lambda, double epsilon,
                         Eigen::Vector4d& gradient, Eigen::Matrix4d& hessian);

//! \brief The exact Hessian of f_ε (indefinite in general); for tests of the derivatives.
Eigen::Matrix4d untangling_energy_exact_hessian(const Eigen::Vector4d& j, double lambda, double epsilon);

}  // namespace lq
