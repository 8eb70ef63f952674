#pragma once
//! \file map_validity.h
//! \brief Branch points of an integer-grid map: vertices whose (u,v) corner angles do not sum to
//! what their cross-field index implies, although none of their faces is flipped.
//!
//! A seamless map rotates by quarter turns across seams, so at an interior vertex of index q/4
//! the signed (u,v) corner angles of its faces (each measured in its own face's chart) sum to
//! 2π − q π/2 plus a whole number of turns; at a boundary vertex whose boundary edges lie on
//! iso-lines they sum to π − q π/2 plus a multiple of π. A locally injective map has exactly the
//! index's sum. Anything else with every face of the ring unflipped is a branch point: a regular
//! vertex whose ring winds round it twice (720°), a −1/4 cone whose corners sum to 90° (its
//! missing turn shows up at a neighbour), a boundary vertex whose ring folds back over the
//! boundary. The flip count misses all of them, and the extraction has to split the even faces
//! they leave (lq/extract/split_even_faces.h). Summed over a closed surface without flipped faces
//! the excesses cancel (Σ_v (2π − angle_v) = 2π χ = Σ_v q_v π/2): branch points come in pairs of
//! opposite excess, or with flips.
//!
//! A vertex is judged only if every face around it has an orientation: twice its (u,v) area above
//! 1e-10 grid units² (the threshold of the flip counts) and an area in space. Next to a flipped or
//! collapsed face the corner angles say nothing the flip count does not.

#include <vector>

#include <Eigen/Core>

#include "lq/field/cross_field.h"
#include "lq/mesh/mesh_types.h"

namespace lq {

//! \brief Winding of the map around every vertex.
struct VertexWindings {
  //! #V, Σ of the (u,v) corner angles around v minus the sum its index implies, in quarter turns
  //! rounded to the nearest (0 where not judged). A multiple of 4 inside, of 2 on an aligned
  //! boundary.
  std::vector<int> excess_quarters;
  std::vector<char> judged;  //!< #V, 1 where every face around v has an orientation
  std::vector<int> branch;   //!< judged vertices with |excess| >= 2 quarters, in index order
  int boundary_branch = 0;   //!< ... of them on the boundary
  int unjudged = 0;          //!< vertices with a flipped, collapsed or zero-area face around them
};

//! \brief The windings of a per-corner map.
//! \param[in] mesh             triangle mesh
//! \param[in] corner_uv        #F by 6, (u,v) of corner k of face f at columns 2k, 2k+1 (grid units)
//! \param[in] quarters         #V, the cross-field index of every vertex in quarter turns (+1 is
//!                             valence 3); empty for all 0
//! \param[in] no_orientation   #F, 1 for faces without area in space (OrientationEnergy::degenerate),
//!                             or empty
//! \param[in] boundary_aligned judge boundary vertices (their boundary edges lie on iso-lines);
//!                             otherwise their angle is free and they are left out (not unjudged)
//! \throw InputError if the array sizes do not match the mesh.
VertexWindings vertex_windings(const TriMesh& mesh, const Eigen::MatrixXd& corner_uv,
                               const std::vector<int>& quarters, const std::vector<char>& no_orientation,
                               bool boundary_aligned);

//! \brief #V quarter-turn indices of the field's singular vertices (0 elsewhere).
std::vector<int> vertex_quarters(const TriMesh& mesh, const std::vector<Singularity>& singularities);

}  // namespace lq
