#pragma once
//! \file alignment_constraints.h
//! \brief Hard alignment constraints of the cross field (paper §4.3): faces whose angle theta is
//! prescribed and therefore dropped from the unknowns.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "lq/field/feature_edges.h"
#include "lq/mesh/mesh_types.h"
#include "lq/util/progress.h"

namespace lq {

//! \brief What the field is aligned to (lq-field --alignment).
enum class FieldAlignment {
  None,       //!< smoothness only (boundary edges still constrain, see AlignmentOptions::boundary)
  Curvature,  //!< principal curvature directions where clearly anisotropic
  Features,   //!< sharp feature edges (or the user's edge list)
  Both,       //!< features first, curvature on the remaining faces
};

//! \brief Name of an alignment mode ("none", "curvature", "features", "both").
const char* to_string(FieldAlignment alignment);

//! \brief Parameters of the alignment constraints (defaults documented per field).
struct AlignmentOptions {
  FieldAlignment mode = FieldAlignment::None;
  //! Align the crosses of faces on a boundary edge to that edge (as MIQ does). Default on.
  bool boundary = true;
  //! Interior edges with |dihedral angle| > feature_angle_deg are sharp features. Degrees.
  double feature_angle_deg = 40.0;
  //! User feature edges as vertex pairs; when non-empty they replace the dihedral detection.
  //! Every pair must name an edge (InputError otherwise).
  std::vector<std::array<int, 2>> feature_edges;
  //! Radius of the shape operator neighbourhood, model units; negative = 2 sigma (the radius of
  //! the normal filter's ball, FieldOptions::sigma). 0 = one-ring.
  double curvature_radius = -1.0;
  //! A face gets a curvature constraint when the anisotropy |l0 - l1| / (|l0| + |l1|) of its
  //! projected shape operator (lq/field/principal_curvature.h) is at least this, in [0,1]
  //! (0.5: one principal curvature at least three times the other, or opposite signs) ...
  double anisotropy_threshold = 0.5;
  //! ... and its larger |eigenvalue| times the bounding-box diagonal is at least this (so flat
  //! regions, where the ratio is noise, stay free). Dimensionless.
  double min_curvature = 1.0;
  //! With features (--alignment both): a face keeps its curvature constraint only if the principal
  //! direction is within this many degrees (modulo a quarter turn) of the smoothest field that the
  //! feature and boundary constraints alone give; elsewhere curvature yields to the features.
  //! Degrees in [0, 45]; 45 or more keeps every curvature constraint.
  double curvature_yield_deg = 20.0;
  //! Curvature constraints only on patches the grid can follow: a connected set of curvature-
  //! constrained faces (across edges) whose area is below this many (2 sigma)^2 (about s^2, one
  //! grid cell) is left free. 0 = keep every patch.
  double curvature_min_patch = 0.0;
  //! A dangling feature branch in an acute wedge with another feature (drop_feature_spurs,
  //! feature_edges.h) loses only its part within this many 2 sigma (about s) of the other branch,
  //! the rest is kept if at least that long. 0 = drop the whole branch.
  double spur_keep_distance = 1.0;
};

//! \brief The constraints: per face whether theta is fixed and to what.
struct AlignmentConstraints {
  std::vector<char> constrained;  //!< #F, 1 where theta is prescribed
  Eigen::VectorXd theta;          //!< #F radians from d_i, meaningful where constrained
  std::vector<char> feature_edge; //!< #E, the sharp (or user) feature edges that were used
  int boundary_faces = 0;         //!< faces constrained by a boundary edge
  int feature_faces = 0;          //!< faces constrained by a feature edge
  int curvature_faces = 0;        //!< faces constrained by the curvature
  int curvature_yielded = 0;      //!< anisotropic faces left free: their direction fights the features'
  int curvature_small_patch = 0;  //!< anisotropic faces left free: their patch is below curvature_min_patch
  FeatureSpurs spurs;             //!< feature branches dropped before use (feature_edges.h)
};

//! \brief Build the constraints. A face on several boundary/feature edges follows the longest of
//! them; the edge direction is projected into the filtered plane of each adjacent face along n̂
//! (theta = angle(d_i, p_n̂(e))). Curvature constraints only go to faces without an edge
//! constraint: theta = angle(d_i, m_i) for the principal direction m_i already in that plane, and
//! not to faces with a vertex within the curvature radius (2 sigma = s by default; the one ring
//! at radius 0) of a feature edge, where the feature decides (--alignment both).
//! \param[in] normals #F by 3 filtered unit normals. \param[in] reference #F by 3 d_i.
//! \param[in] sigma the filter's sigma (model units), for the default curvature radius.
//! \param[in] boundary_rotation optional #E angles (lq/field/boundary_turning.h edge_rotation): a
//!            boundary edge's direction is turned by this about the face normal before it is used,
//!            so the crosses follow the boundary filtered at sigma.
//! \throw InputError for bad options or user edges that do not exist (naming them).
AlignmentConstraints alignment_constraints(const TriMesh& mesh, const Eigen::MatrixX3d& normals,
                                           const Eigen::MatrixX3d& reference,
                                           const AlignmentOptions& options, double sigma,
                                           const Progress& progress = {},
                                           const Eigen::VectorXd* boundary_rotation = nullptr);

}  // namespace lq
