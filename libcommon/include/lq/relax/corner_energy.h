#pragma once
//! \file corner_energy.h
//! \brief The energy of one quad corner that the relaxation minimizes: shape (conformal) plus size,
//! divided by a regularized area so that it is finite on folded corners while untangling and a
//! barrier once they are valid (Garanzha, Kaporin, Kudryavtseva, Protais, Ray, Sokolov 2021,
//! "Foldover-free maps in 50 lines of code", applied to the corner triangle of a quad).
//!
//! The corner at `a` with edges e1 = next - a, e2 = prev - a, measured in the plane normal to n
//! against legs of the reference length l:
//!   L = |e1| |e2| / l²,   F = (|e1|² + |e2|²) / l²,   D = ((e1 x e2) . n) / l²,
//! and the energy is
//!   f = ((1 - a) L + a F / 2 + w (D² + 1)) / chi(D, eps),   chi(D, eps) = (D + sqrt(eps² + D²)) / 2.
//! L / D = 1 / sin(angle) >= 1 with equality exactly at a right angle (shape: the figure the
//! scaled Jacobian measures); F / 2D >= 1 also asks for equal legs (Garanzha's conformal term,
//! weight a); (D² + 1) / D >= 2 with equality for the area of the reference (size, weight w). With
//! eps = 0, chi = D for D > 0 and the energy is +infinity for D <= 0: a descent step can never
//! fold a valid corner. The minimum, 1 + 2 w, is a right corner with legs l.
//!
//! A corner may aim at another angle phi (360 / k degrees at an interior vertex of k quads, where
//! right angles cannot all be): the shape term L is then (L - cos(phi) C) / sin(phi), C = (e1 . e2)
//! / l², so the shape part is (1 - cos(phi) cos(angle)) / (sin(phi) sin(angle)) >= 1, equality
//! exactly at angle = phi, still +infinity as the corner folds (phi = 90 degrees: the terms above).

#include <Eigen/Core>

namespace lq::relax {

//! \brief Parameters of the corner energy.
struct CornerEnergyParameters {
  double inverse_length2 = 1.0;  //!< 1 / l², l the reference edge length (model units)
  double size_weight = 0.05;     //!< w: weight of the size term against the shape term
  double aspect_weight = 0.0;    //!< a: share of the shape term that also asks for equal legs
  double epsilon = 0.0;          //!< eps: 0 is the barrier; > 0 the untangling regularization
  double robust_delta = 0.0;     //!< > 0: the shape term grows like |angle - phi| (smoothed by this, radians)
  double target_cos = 0.0;       //!< cos(phi), phi the angle the shape term aims at (0: a right angle), |.| < 1
};

//! \brief Value of the corner energy and, when g1/g2 are given, its gradient with respect to e1
//! and e2 (model units⁻¹). +infinity (gradients untouched) when eps = 0 and D <= 0.
double corner_energy(const Eigen::Vector3d& e1, const Eigen::Vector3d& e2, const Eigen::Vector3d& n,
                     const CornerEnergyParameters& p, Eigen::Vector3d* g1 = nullptr, Eigen::Vector3d* g2 = nullptr);

//! \brief Gradient and Hessian of the corner energy with respect to (e1, e2) (6 unknowns, e1
//! first), exact (the energy is a function of |e1|², |e2|², e1 . e2 and D, each quadratic in the
//! edges, so the chain rule closes in a few terms); what a Newton step of a vertex needs without
//! finite differences. The value is returned; +infinity (g, H untouched) when eps = 0 and D <= 0.
//! The gradient equals corner_energy()'s.
double corner_energy_hessian(const Eigen::Vector3d& e1, const Eigen::Vector3d& e2, const Eigen::Vector3d& n,
                             const CornerEnergyParameters& p, Eigen::Matrix<double, 6, 1>& g,
                             Eigen::Matrix<double, 6, 6>& H);

//! \brief The smallest value of the energy (a right corner with legs l): 1 + 2 w.
inline double corner_energy_minimum(const CornerEnergyParameters& p) { return 1.0 + 2.0 * p.size_weight; }

}  // namespace lq::relax
