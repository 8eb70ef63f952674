#pragma once
//! \file smoothness_weights.h
//! \brief The edge weights w_ij of the smoothness energy E_smooth (paper §4.1, §4.2).

#include <Eigen/Core>

#include "lq/mesh/mesh_types.h"

namespace lq {

//! \brief Which w_ij the smoothness energy uses.
enum class FieldWeights {
  Uniform,  //!< w_ij = 1 (the paper's choice for all its results)
  Cotan,    //!< projected dual cotangent weights (paper §4.2)
};

//! \brief Name of a weighting ("uniform", "cotan").
const char* to_string(FieldWeights weights);

//! \brief Smoothness weight of every edge (paper §4.2).
//!
//! cotan: w_ij = 1 / (cot phi'_ij + cot phi'_ji), phi'_ij the angle at the corner of face i
//! opposite the edge after projecting the corner's two edge vectors into the filtered tangent plane
//! of n̂_i (along n̂_i), and likewise phi'_ji in face j. Where the cotangent sum is small or negative
//! (obtuse pairs; the dual edge degenerates) it is clamped to 0.05 so that every weight stays
//! positive and finite. The cotan weights are then divided by their mean, so both variants give
//! energies of the same scale.
//! \param[in] normals #F by 3 filtered unit normals (only used by cotan).
//! \return #E weights, 0 on boundary edges.
Eigen::VectorXd smoothness_weights(const TriMesh& mesh, const Eigen::MatrixX3d& normals,
                                   FieldWeights weights);

}  // namespace lq
