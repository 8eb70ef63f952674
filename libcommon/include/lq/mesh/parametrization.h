#pragma once
//! \file parametrization.h
//! \brief The integer-grid map as lq-param produces it and lq-extract consumes it (paper §5); in the mesh module because both sides (and formats) use it.
//!
//! Units: (u,v) are in grid units: an integer step is one quad edge, i.e. the target edge length s
//! in model units (or S(f) with a sizing field). Corner k of face f is the k-th vertex of the face
//! in halfedge order (the order of OpenMesh's fv_range and of the PLY's vertex_indices).
//! Across a seam the two sides' (u,v) are related by (u,v) -> R^r (u,v) + (t_u,t_v) with R a
//! rotation by 90 degrees and t integer; off seams the two sides agree.

#include <vector>

#include <Eigen/Core>

namespace lq {

//! \brief Per-corner (u,v) of a triangle mesh plus the seams of its cut graph.
struct Parametrization {
  Eigen::MatrixXd corner_uv;  //!< #F by 6: u0 v0 u1 v1 u2 v2
  std::vector<char> seam;     //!< #E, 1 for edges of the cut graph (boundary edges included)
  std::vector<char> flipped;  //!< #F, 1 where the map reverses orientation (negative uv area)
};

}  // namespace lq
