#pragma once
//! \file compute_cross_field.h
//! \brief Entry point of lq-field: the scale-aware cross field of paper §4 in the filtered tangent
//! planes, with its period jumps and singularities.
//!
//! Steps (one concept per header):
//! 1. reference directions d_i ⟂ n̂_i (reference_frames.h);
//! 2. transport angles kappa_e through the hinge axis n̂_i x n̂_j (transport_angle.h, §4.1);
//! 3. weights w_e, uniform or projected dual cotangent (smoothness_weights.h, §4.2);
//! 4. alignment constraints: boundary, sharp features, principal curvature (alignment_constraints.h,
//!    §4.3);
//! 5. the field: MIQ with integer period jumps (miq_field.h, §4.4) or the globally smoothest
//!    4-RoSy field with jumps read off (smoothest_field.h, period_jumps.h);
//! 6. Gaussian curvature from the filtered normals and vertex indices (gaussian_curvature.h,
//!    singularity_index.h, §4.5).

#include <map>

#include <Eigen/Core>

#include "lq/field/alignment_constraints.h"
#include "lq/field/cone_spacing.h"
#include "lq/field/cross_field.h"
#include "lq/field/smoothness_weights.h"
#include "lq/mesh/mesh_types.h"
#include "lq/solver/mixed_integer_solver.h"
#include "lq/util/progress.h"

namespace lq {

//! \brief Which optimizer builds the field (lq-field --solver).
enum class FieldSolver {
  Miq,        //!< mixed-integer E_smooth, greedy rounding (the paper's choice)
  Smoothest,  //!< Knöppel et al. 2013 globally smoothest field, jumps by rounding (fast)
};

//! \brief Name of a solver ("miq", "smoothest").
const char* to_string(FieldSolver solver);

//! \brief Parameters of compute_cross_field (defaults documented per field).
struct FieldOptions {
  FieldWeights weights = FieldWeights::Uniform;  //!< uniform (paper default) or cotan (§4.2)
  AlignmentOptions alignment;                    //!< constraints (§4.3); default: boundary only
  FieldSolver solver = FieldSolver::Miq;         //!< miq (default) or smoothest
  //! The sigma the filtered normals were made with (model units, >= 0; lq-normals' sidecar). Only
  //! sets the default curvature neighbourhood radius 2 sigma.
  double sigma = 0;
  //! Scale of the boundary turning (lq/field/boundary_turning.h), model units; negative = sigma, so
  //! the boundary is seen at the normals' scale. 0 = the raw polygon (every vertex turn counts).
  double boundary_sigma = -1;
  //! The target edge length s, model units (lq-normals' sidecar); 0 = unknown, taken as 2 sigma.
  double edge_length = 0;
  //! Opposite-sign cone pairs closer than cone_spacing x s are cancelled (lq/field/cone_spacing.h);
  //! 0 = off. Units of s.
  double cone_spacing = 1.0;
  //! After the spreading, move a cone out of every close pair the curvature does not force
  //! (ConeSpacingOptions::move_unforced): such a pair is not the geometry's, and two cones closer
  //! than s cannot sit on distinct integer points without folding the map.
  bool move_unforced_cones = true;
  //! Rounding strategy of the MIQ solver (lq/solver/mixed_integer_solver.h). Multiple rounding
  //! (rounding.multiple_rounding_threshold, lq-field --multiple-rounding) is off by default: it
  //! takes far fewer rounding steps, but the re-factorizations it needs cost as much as the
  //! Gauss-Seidel updates it saves. The final solve reuses the dense phase's factorization where
  //! that is cheaper (FinalSolve::Cheaper; the field is the same to round-off).
  MixedIntegerOptions rounding = field_rounding_options();

  static MixedIntegerOptions field_rounding_options() {
    MixedIntegerOptions o;
    o.final_solve = FinalSolve::Cheaper;
    return o;
  }
};

//! \brief Figures of a run (lq-field's sidecar "stats").
struct FieldStats {
  int vertices = 0, edges = 0, faces = 0;  //!< vertices: those used by a face
  int boundary_loops = 0;       //!< closed loops of boundary edges
  int euler_characteristic = 0; //!< chi = V - E + F of the surface (isolated vertices not counted)
  int singularities = 0;        //!< vertices with nonzero index
  std::map<int, int> singularities_by_quarters;  //!< index (in quarters) -> count, nonzero only
  int boundary_singularities = 0;  //!< singular vertices on the boundary
  int boundary_corners = 0;     //!< boundary corners at scale boundary_sigma (boundary_turning.h)
  int index_sum_quarters = 0;   //!< 4 sum_v I(v): 4 chi at sigma = 0; 4 x effective chi otherwise
  //! sum_v K(v) / 2 pi with K from the filtered normals (gaussian_curvature.h), unrounded: the
  //! effective Euler characteristic at the filter's scale (paper §1.2, Fig. 12). Equals the index
  //! sum for closed meshes and boundary-aligned fields.
  double effective_euler_characteristic = 0;
  double worst_index_deviation = 0;
  int cone_pairs_found = 0;      //!< opposite-sign cone pairs closer than the spacing after the solve
  int cones_cancelled = 0;       //!< cones removed by cancelling pairs (two per pair)
  int cones_moved = 0;           //!< crowded cones moved at least one spacing from the others
  int cones_moved_unforced = 0;  //!< of those, moved out of pairs the curvature does not force
  double spacing = 0;            //!< the spacing threshold, model units (0 = off)
  double unit = 0;               //!< s, model units, the unit of the nearest-cone distances
  double nearest_cone_min = 0;   //!< smallest distance from a cone to its nearest cone, units of s
  double nearest_cone_median = 0;  //!< median of those distances, units of s
  int cones_below_spacing = 0;   //!< cones with another cone closer than the spacing (s when off)
  //! Each crowded cone with its nearest cone, and whether the curvature there forces them
  //! (lq/field/cone_spacing.h, close_cone_pairs).
  std::vector<ClosePair> close_pairs;
  int cones_below_spacing_unforced = 0;  //!< crowded cones whose pair with their nearest cone is not forced
  int constrained_faces = 0, boundary_faces = 0, feature_faces = 0, curvature_faces = 0;
  int curvature_small_patch = 0;  //!< anisotropic faces left free: their patch is below the minimum (alignment_constraints.h)
  int curvature_yielded = 0;  //!< anisotropic faces left free where they fight the features (alignment_constraints.h)
  int feature_edges = 0;        //!< feature edges used for alignment
  //! Dangling feature branches dropped at acute wedges, their edges, and the acute wedges left
  //! between branches that end at junctions (drop_feature_spurs, feature_edges.h).
  int feature_spurs = 0, feature_spur_edges = 0, feature_wedges_left = 0;
  int feature_spurs_trimmed = 0;  //!< of feature_spurs, those cut back near the wedge only (spur_keep_distance)
  int integer_variables = 0;    //!< MIQ period jumps left to the solver (0 for smoothest)
  int fixed_jumps = 0;          //!< MIQ jumps fixed between constrained faces
  int rounding_steps = 0;       //!< MIQ greedy steps
  int rounding_full_solves = 0; //!< MIQ sparse factorizations (relaxed, re-solves, final)
  int solver_iterations = 0;    //!< smoothest: inverse power iterations
  double energy = 0;            //!< E_smooth = sum_e w_e gamma_e^2 of the final field and jumps
  double max_deviation = 0;     //!< max_e |gamma_e|, radians
  double seconds_setup = 0;     //!< frames, transport, weights
  double seconds_alignment = 0; //!< constraints (curvature included)
  double seconds_solve = 0;     //!< MIQ or smoothest
  double seconds_index = 0;     //!< curvature and indices
  double seconds = 0;
};

//! \brief Compute the cross field of paper §4 on the filtered tangent planes.
//! \param[in] mesh triangle mesh (closed or with boundary, any genus, several components).
//! \param[in] filtered_normals #F by 3 filtered normals n̂ (lq-normals; or face_normals(mesh) for
//!            the unfiltered baseline); rows are renormalized.
//! \param[in] options see FieldOptions.
//! \param[in] progress phases "field: ..."; returning false cancels.
//! \param[out] stats optional figures of the run.
//! \return the field: normals (renormalized), reference, theta, period jumps, singularities,
//!         constrained flags (conventions of lq/field/cross_field.h).
//! \throw InputError for an empty mesh, a non-manifold vertex (several fans of faces), normals of
//!        the wrong size, non-finite or zero normals (naming the face), bad options, user feature edges that do not exist (naming them).
//! \throw SolverError if the solve fails. \throw Cancelled if progress asks to stop.
CrossField compute_cross_field(const TriMesh& mesh, const Eigen::MatrixX3d& filtered_normals,
                               const FieldOptions& options, const Progress& progress = {},
                               FieldStats* stats = nullptr);

}  // namespace lq
