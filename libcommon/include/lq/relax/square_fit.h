#pragma once
//! \file square_fit.h
//! \brief The local step of the relaxation's global shape step (shape_solve.h): the square that
//! best fits a quad in the plane normal to a given normal, in the least-squares sense over its four
//! corners (2D Procrustes: the rotation in closed form, the side either fitted or prescribed).
//!
//! With the corners p_i centred at their mean c and written in an orthonormal basis (u, w) of the
//! plane, and the unit square's corners S_i = (-1/2,-1/2), (1/2,-1/2), (1/2,1/2), (-1/2,1/2)
//! (counter-clockwise about n), the rotation angle is atan2(sum S_i x p_i, sum S_i . p_i), and the
//! best side is |(sum S_i . p_i, sum S_i x p_i)| / sum |S_i|² (= /2). A rectangle a by b gets
//! side (a + b) / 2; a square gets itself.

#include <Eigen/Core>

namespace lq::relax {

//! \brief The best-fitting square of the quad p[0..3] in the plane normal to `n` (unit), as the
//! four corners' offsets from the quad's centroid (model units; they sum to zero and lie in that
//! plane). Its side is (1 - size_weight) * fitted side + size_weight * `length`.
//! A quad with all corners at its centroid gets a square of side size_weight * length in an
//! arbitrary but deterministic orientation.
void best_fitting_square(const Eigen::Vector3d p[4], const Eigen::Vector3d& n, double length, double size_weight,
                         Eigen::Vector3d offsets[4]);

}  // namespace lq::relax
