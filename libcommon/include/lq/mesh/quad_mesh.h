#pragma once
//! \file quad_mesh.h
//! \brief The polygon mesh lq-extract produces (paper §6); in the mesh module because extraction, metrics, relaxation and formats all use it.

#include <vector>

#include <Eigen/Core>

namespace lq {

//! \brief A polygon mesh: positions and faces as vertex index lists (counter-clockwise, outward).
struct QuadMesh {
  Eigen::MatrixX3d vertices;            //!< #V by 3, model units, on the input surface
  std::vector<std::vector<int>> faces;  //!< mostly quads; other sizes where extraction failed locally
};

}  // namespace lq
