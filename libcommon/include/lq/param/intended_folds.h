#pragma once
//! \file intended_folds.h
//! \brief Which fold-overs of a rounded map are the ones the paper intends (§6), and which only
//! wear their reversed crosses.
//!
//! A face whose normal points away from its filtered normal (nᵀn̂ < 0) gets a reversed projected
//! cross, and E_orient asks the map to flip it: a fold of the surface smaller than the filter,
//! whose flipped image cancels the overlapping regular one in the extraction. The paper's argument
//! for leaving such folds in the map is their scale: with σ = s/2 they are "on a scale well below
//! the target edge length s" (§6). Two things bound an intended fold's image: the energy asks each
//! of its faces for its projected area A(f̂)/S(f)² = |nᵀn̂| A(f)/S(f)², never more than its area in
//! space, and the fold it cancels is smaller than a grid cell. A fold (an edge-connected set of
//! flipped faces with reversed crosses) whose (u,v) area is both at least one grid cell and larger
//! than its own area in space (in cells) is neither: the least-squares map, not the surface, made
//! it that big, and no extraction cancels a flipped sheet that wide. Such a fold is refused: its
//! faces count as unintended fold-overs, and the injectivity repair is asked to unflip them.

#include <vector>

#include <Eigen/Core>

#include "lq/mesh/mesh_types.h"
#include "lq/param/projected_cross.h"

namespace lq {

//! \brief The folds of a map, intended or refused.
struct IntendedFolds {
  std::vector<char> refused;  //!< #F, 1 for the faces of refused folds (flipped, reversed cross)
  int folds = 0;              //!< folds: edge-connected sets of flipped faces with reversed crosses
  int refused_folds = 0;      //!< ... of them refused
  int refused_faces = 0;      //!< faces of the refused folds
  double largest_refused_cells = 0;  //!< (u,v) area of the largest refused fold, grid cells
};

//! \brief Classify the folds of a per-corner map.
//! \param[in] mesh            triangle mesh (model units)
//! \param[in] cross           its projected crosses (reversed: nᵀn̂ < 0)
//! \param[in] target_length   #F, S(f) in model units
//! \param[in] corner_uv       #F by 6, (u,v) of corner k of face f at columns 2k, 2k+1 (grid units)
//! \param[in] no_orientation  #F, 1 for faces without area in space (never part of a fold), or empty
//! \throw InputError if the array sizes do not match the mesh.
IntendedFolds classify_folds(const TriMesh& mesh, const ProjectedCross& cross, const Eigen::VectorXd& target_length,
                             const Eigen::MatrixXd& corner_uv, const std::vector<char>& no_orientation);

//! \brief The crosses the repair and the flip counts work with once refused folds are known: on
//! every refused face the frame is reflected (w̄_1 → −w̄_1) and the reversal withdrawn, so that
//! the face is asked to keep the orientation of its neighbours, like any other face.
ProjectedCross withdraw_refused_reversals(const ProjectedCross& cross, const IntendedFolds& folds);

}  // namespace lq
