#pragma once
//! \file compute_parametrization.h
//! \brief The scale-aware integer-grid parametrization, the entry point of stage 3 (paper §5;
//! MIQ, Bommes et al. 2009).
//!
//! Steps: cut graph through all singularities and combing (cut_graph.h), vertex copies
//! (cut_mesh.h), crosses projected onto the faces along the filtered normals (projected_cross.h),
//! E_orient (orientation_energy.h), MIQ constraints (seamless_constraints.h), greedy
//! mixed-integer solve (lq/solver/mixed_integer_solver.h), optional stiffening, injectivity repair
//! with the integers fixed (repair_injectivity.h).

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "lq/field/cross_field.h"
#include "lq/mesh/mesh_types.h"
#include "lq/mesh/parametrization.h"
#include "lq/param/handle_loops.h"
#include "lq/param/repair_injectivity.h"
#include "lq/solver/mixed_integer_solver.h"
#include "lq/util/progress.h"

namespace lq {

//! \brief Parameters of compute_parametrization.
struct ParamOptions {
  //! Target edge length s in model units (> 0): one integer step of (u,v).
  double edge_length = 0;
  //! Optional per-face target edge length S(f) in model units (#F, > 0); empty: s everywhere.
  Eigen::VectorXd sizing;
  //! At most this many rounds of Bommes 2009 stiffening (re-weighting distorted faces, then
  //! re-solving); rounds stop early once no unintended fold-over is left, and the round with the
  //! fewest unintended fold-overs is returned. 0 = off, as in the paper. Intended fold-overs
  //! (reversed projected crosses) have a reversed target and are not stiffened away.
  int stiffening_iterations = 0;
  //! Stiffening: w_f += min(stiffening_c |Σ_g (δ_f − δ_g)|, stiffening_max) over the edge
  //! neighbours g, with δ_f = ‖J_f − Id‖_F the distortion in the projected cross frame.
  double stiffening_c = 1.0;
  double stiffening_max = 5.0;
  //! Sharp feature edges (vertex index pairs, order irrelevant) to put on integer iso-lines.
  std::vector<std::pair<int, int>> feature_edges;
  //! Put boundary edges on integer iso-lines (MIQ); off only for experiments.
  bool align_boundary = true;
  //! Lower bound on |nᵀn̂| in the projection (see projected_cross.h).
  double min_cosine = 1e-3;
  //! Keep nearby singular vertices off one integer point while rounding (cone_separation.h).
  //! Off by default: without an inversion-aware update, the forced integer moves it makes fold
  //! more faces than the collisions they avoid. The collisions are counted either way.
  bool separate_cones = false;
  //! Judge every rounding of the solver's dense phase by the unintended fold-overs a local update
  //! shows around it, before its energy (rounding_folds.h, FoldCheck in mixed_integer_solver.h);
  //! with separate_cones, a nearby pair's joint choices too (fewest folds before apart). Off by
  //! default: it leaves fewer folds and cone collisions on most maps, but the extraction of some
  //! of them has more boundary edges or non-quad faces than plain rounding gives
  //! (docs/RESULTS.md).
  bool fold_aware_rounding = false;
  //! Count branch points (map_validity.h: vertices whose (u,v) corner angles do not sum to what
  //! their index implies, with no flipped face around them) as invalid next to the unintended
  //! fold-overs wherever that count decides: the stiffening round kept and its early stop, and the
  //! repair, which is undone when it leaves more of both together than the rounded map had
  //! (untangling can turn a fold into a branch point). Off by default (docs/RESULTS.md).
  bool branch_points_invalid = false;
  //! Keep the period of every short handle loop without holonomy rotation on the floor or the
  //! ceiling of its relaxed value while rounding (handle_period_check.h). Off by default
  //! (docs/RESULTS.md).
  bool keep_handle_periods = false;
  //! Find the short handle loops and report them (ParamStats::handle_loops ...) even without
  //! keep_handle_periods; off by default, as the search costs about a quarter of a solve on a
  //! high-genus mesh.
  bool report_handle_loops = false;
  //! Refuse the folds of the rounded map that are not the paper's intended ones (intended_folds.h:
  //! a fold of reversed crosses whose (u,v) area is at least one grid cell and more than its area
  //! in space): they count as unintended and the repair is asked to unflip them. Judged on the
  //! rounded map and again on the repaired one (a second repair pass unflips the folds the first
  //! one stretched; compute_parametrization.cpp says why).
  //! Off by default: on the map where such folds were found (lucy at 2%) they appear only in the
  //! repair, and its second pass does not unflip them, so the output stays as it was while the
  //! figures count them as unintended (docs/RESULTS.md).
  bool refuse_large_folds = false;
  //! Neighbourhood radius of that local update, in rings of the reduced system's graph.
  int fold_rings = 3;
  //! Rounding strategy of the mixed-integer solver. The default differs from
  //! MixedIntegerOptions{} in one point: the CHOLMOD backend, whose supernodal factorization
  //! pays on the parametrization's larger, denser systems (timings in docs/RESULTS.md).
  MixedIntegerOptions solver = default_solver_options();
  //! Injectivity repair after rounding (repair_injectivity.h): with the integers fixed, untangle
  //! the faces that are not in their target orientation. Off: the rounded map as it is.
  bool repair = true;
  RepairOptions repair_options;
  //! An optional cap on the repair's processor time: this fraction of the processor time spent
  //! before it (setup and solve), but at least repair_min_seconds; <= 0 (default): no time cap, so
  //! that the map depends on the input alone; RepairOptions' step and work caps bound the cost.
  double repair_time_fraction = 0;
  double repair_min_seconds = 1.0;

  //! \brief The solver options compute_parametrization uses unless told otherwise.
  static MixedIntegerOptions default_solver_options() {
    MixedIntegerOptions o;
    o.linear_solver = SparseCholesky::Backend::Cholmod;
    return o;
  }
};

//! \brief Figures of one run (for the sidecar).
struct ParamStats {
  int vertex_copies = 0;         //!< (u,v) pairs of the cut mesh
  int seam_edges = 0;            //!< cut edges with two faces
  int cut_edges = 0;             //!< seam edges plus boundary edges
  int seam_chains = 0;           //!< transitions (one integer translation each)
  int singularities = 0;         //!< singular vertices (integer positions)
  int integer_variables = 0;     //!< handed to the mixed-integer solver
  int constraints = 0;           //!< rows of C (transitions, iso-lines, gauge)
  int rounding_steps = 0;        //!< greedy rounding steps of the last solve
  int full_solves = 0;           //!< direct factorizations of the last solve
  double energy = 0;             //!< E_orient at the solution (grid units² · model area / length²)
  double relative_energy = 0;    //!< energy / Σ_f A(f̂)/S(f)² (0 = every face ideal)
  int flipped = 0;               //!< faces with negative (u,v) area (below -1e-10 grid units²)
  int degenerate = 0;            //!< faces collapsed in (u,v) (|area| <= 1e-10) or without area
                                 //!< in space (degenerate_faces): not counted as flipped
  int flipped_intended = 0;      //!< ... of them with a reversed projected cross (nᵀn̂ < 0)
  int flipped_other = 0;         //!< ... the others (least-squares fold-overs)
  int reversed_crosses = 0;      //!< faces with nᵀn̂ < 0 (asked to flip)
  int folds = 0;                 //!< folds of the rounded map (intended_folds.h)
  int folds_refused = 0;         //!< ... of them refused as too large (refuse_large_folds)
  int fold_faces_refused = 0;    //!< faces of those, counted in flipped_other, not flipped_intended
  double max_constraint_residual = 0;  //!< largest violation of the integer-grid conditions
  double uv_extent = 0;          //!< largest side of the (u,v) bounding box, grid units
  int stiffening_done = 0;       //!< stiffening rounds run (re-solves after the first)
  int pinned_variables = 0;      //!< free variables with no energy at all, set to 0 by the solver
  int degenerate_faces = 0;      //!< zero-area faces, given the umbrella smoothing (orientation_energy.h)
  int nearby_cone_pairs = 0;     //!< nearby cone copy pairs (cone_separation.h), kept apart if separate_cones
  int cones_on_one_point = 0;    //!< ... of them on one integer point in the result
  int cone_rejections = 0;       //!< single roundings where that check chose another candidate
  int cones_kept_apart = 0;      //!< pairs whose last integers that check rounded jointly off one point
  int fold_rejections = 0;       //!< roundings where the fold check chose another candidate
  int branch_vertices = 0;       //!< branch points of the map (map_validity.h), boundary included
  int branch_vertices_boundary = 0;  //!< ... of them on the boundary
  int branch_vertices_rounded = 0;   //!< branch points of the rounded map, before the repair
  int winding_unjudged_vertices = 0; //!< vertices next to a flipped or collapsed face (not judged)
  bool repair_undone_for_branch_points = false;  //!< branch_points_invalid undid the repair
  int handle_loops = 0;          //!< short handle loops found (handle_loops.h): 2·genus, when searched
  double handle_loop_shortest_over_s = 0;  //!< the shortest one's length / mean S(f) (0 if none)
  int handle_loops_rotating = 0; //!< ... of them with a holonomy rotation (periods not watched)
  int handle_periods_moved = 0;  //!< non-rotating period coordinates a unit or more from relaxed
  std::vector<HandleLoopFigures> handle_loop_list;  //!< each loop, shortest first (when searched)
  //! What the figures above show to be broken (empty when fine), one sentence each.
  std::vector<std::string> warnings;
  double relaxed_energy = 0;     //!< E_orient of the relaxed optimum of the last solve (a lower
                                 //!< bound of energy; stiffening weights included if any)
  RepairStats repair;            //!< injectivity repair (all zero when off)
  double seconds_setup = 0;      //!< cut graph, projection, energy and constraint assembly
  double seconds_solve = 0;      //!< mixed-integer solves (all stiffening rounds)
  double seconds = 0;            //!< wall time of compute_parametrization
};

//! \brief Compute the integer-grid map of a mesh guided by its cross field.
//! \param[in] mesh     triangle mesh (model units), manifold, may have boundaries
//! \param[in] field    its cross field (lq/field/cross_field.h): #F normals, reference, theta;
//!                     #E period jumps; the singular vertices
//! \param[in] options  see ParamOptions; edge_length is required
//! \param[in] progress optional progress callback (phases "param: ...")
//! \param[out] stats   optional figures of the run
//! \return per-corner (u,v) in grid units, cut edges, flipped flags (lq/mesh/parametrization.h)
//! \throw InputError if s <= 0 or not finite, if the field's array sizes do not match the mesh,
//!        if a singularity or feature edge names no element of the mesh, if the singularities do
//!        not match the period jumps, or if s is so large that the mesh spans less than one quad.
//! \throw SolverError if the mixed-integer solve fails.
//! \throw Cancelled if progress asks to stop.
Parametrization compute_parametrization(const TriMesh& mesh, const CrossField& field,
                                        const ParamOptions& options, const Progress& progress = {},
                                        ParamStats* stats = nullptr);

}  // namespace lq
