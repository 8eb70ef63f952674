#pragma once
//! \file cube_sides.h
//! \brief The unit cube of test_meshes.h's make_cube, side by side: for tests that give each
//! side its own chart (rotation seams across the cube's edges) or need the cube as quads.

#include <array>

#include <Eigen/Core>

#include "lq/mesh/quad_mesh.h"

namespace lq::test {

//! \brief The sides of the unit cube in make_cube's order: origin o and in-plane axes a, b with
//! a x b pointing outward; side s is {o + i a + j b : i, j in [0, 1]}.
const std::array<std::array<Eigen::Vector3d, 3>, 6>& cube_sides();
//! \brief The quads of make_cube(n) (size 1): each side an n by n grid, outward; shared vertices merged.
QuadMesh make_quad_cube(int n);

}  // namespace lq::test
