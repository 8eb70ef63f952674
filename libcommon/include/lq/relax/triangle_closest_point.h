#pragma once
//! \file triangle_closest_point.h
//! \brief The point of a triangle closest to a query point (Voronoi regions of the vertices,
//! edges and interior, as in Ericson, "Real-Time Collision Detection", §5.1.5).

#include <Eigen/Core>

namespace lq::relax {

//! \brief The closest point to `x` of the closed triangle (a, b, c). A degenerate triangle gives
//! the closest point of its longest edge (or a, when all three coincide).
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c);

}  // namespace lq::relax
