#pragma once
//! \file seamless_constraints.h
//! \brief The integer-grid-map constraints of MIQ (Bommes et al. 2009 §4-5; paper §5) over the
//! cut-mesh copies: seamless transitions across the seams, singular vertices at integer
//! positions, boundary and feature edges on integer iso-lines, and the gauge.
//!
//! Variables (layout shared with orientation_energy.h): x[2c], x[2c+1] = (u,v) of copy c, then
//! x[2·copies + 2t], x[2·copies + 2t + 1] = the translation of seam chain t.
//!
//! A seam chain is a maximal path of seam edges (non-boundary cut edges) whose inner vertices are
//! regular (not singular, not on the boundary, two seam edges). Along a chain the rotation and the
//! translation of the transition are the same, so each chain has one integer translation:
//!   g(copy_B) = R^q g(copy_A) + t,   R(u,v) = (−v,u),
//! for the copies of every chain vertex on side A (left of the chain's direction) and B.
//!
//! Iso-lines: along a boundary or feature edge the coordinate transverse to the edge (the one
//! that the ideal frame map changes least along it) is constant and integer.

#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "lq/mesh/mesh_types.h"
#include "lq/param/cut_graph.h"
#include "lq/param/cut_mesh.h"
#include "lq/param/projected_cross.h"

namespace lq {

//! \brief One seam chain: g(B) = R^rotation g(A) + t for every (A,B) copy pair.
struct SeamChain {
  int rotation = 0;                         //!< q in {0,1,2,3}, quarter turns counter-clockwise
  std::vector<std::pair<int, int>> copies;  //!< (copy on side A, copy on side B)
  std::vector<int> edges;                   //!< mesh edges of the chain
};

//! \brief The linear constraints C x = d and the integer variables.
struct SeamlessConstraints {
  Eigen::SparseMatrix<double> C;        //!< m by n_variables
  Eigen::VectorXd d;                    //!< m
  std::vector<int> integer_variables;   //!< indices into x
  std::vector<SeamChain> chains;        //!< translation of chain t at 2·copies + 2t
  //! Copy coordinates (2c + a) that must be integer: singular copies and iso-line coordinates
  //! (all members, not only the variables handed to the solver); for checking residuals.
  std::vector<int> integer_coordinates;
  std::vector<int> pinned;              //!< coordinates fixed to 0 by the gauge
  Eigen::Index n_variables = 0;         //!< 2·copies + 2·chains
  std::vector<int> row_feature_edge;    //!< per row of C: the feature edge whose iso-line it states, or -1
};

//! \brief Build the constraints.
//! \param[in] mesh           triangle mesh
//! \param[in] graph          its cut graph (combed jumps, components)
//! \param[in] cut            vertex copies of the cut mesh
//! \param[in] cross          projected combed crosses, to tell which coordinate a boundary or
//!                           feature edge keeps constant
//! \param[in] singular       #V, 1 for singular vertices (integer positions)
//! \param[in] feature_edges  mesh edges to put on integer iso-lines (besides the boundary)
//! \param[in] align_boundary put boundary edges on integer iso-lines
//! \return constraints, rows in this order: the gauge's pins (x_k = 0), the seam transitions, the
//!         boundary iso-lines, the feature iso-lines (row_feature_edge names each). The gauge pins, per component, a singular copy at (0,0) if there is one,
//!         otherwise one iso-line coordinate per axis at 0 (or any copy when there is none).
//!         Integer translations are symmetries of the problem, so pinning a coordinate that must
//!         be integer anyway loses nothing. The last case (no singularity, no iso-line) is exact
//!         when no seam rotates (a torus or cylinder with a translational field); with rotating
//!         seams but no singularity (rare: a field with holonomy around a handle) the pin removes
//!         a fractional translation the rounding could have used.
SeamlessConstraints seamless_constraints(const TriMesh& mesh, const CutGraph& graph,
                                         const CutMesh& cut, const ProjectedCross& cross,
                                         const std::vector<char>& singular,
                                         const std::vector<int>& feature_edges,
                                         bool align_boundary = true);

//! \brief Apply R^q to (u,v): R(u,v) = (−v,u).
Eigen::Vector2d rotate_quarters(const Eigen::Vector2d& uv, int q);

}  // namespace lq
