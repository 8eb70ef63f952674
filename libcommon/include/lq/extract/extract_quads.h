#pragma once
//! \file extract_quads.h
//! \brief Fold-over tolerant extraction of the quad mesh induced by an integer-grid map (paper §6,
//! in the manner of QEx, Ebke et al. 2013).
//!
//! Steps (each a function in extract_quads.cpp):
//! 1. sanitize: derive each edge's transition (rotation by a multiple of 90 degrees plus an integer
//!    translation) from the two sides' corner (u,v), then snap every (u,v) to fixed point (2^-20 grid
//!    units) and propagate it around each vertex through the transitions, so that both sides of every
//!    edge agree exactly and all predicates below are exact integer arithmetic;
//! 2. find every integer grid point on vertices, inside edges and inside faces (exact orientation
//!    tests, so a point on an edge or vertex is found exactly once); seams need no special case: an
//!    edge's grid points are enumerated once, in the chart of the face left of the edge;
//! 3. trace, from every grid point, its outgoing iso-line directions through the triangles and across
//!    seams to the next grid point; in a triangle whose orientation differs from the previous one the
//!    direction is reversed, so that a trace passing a fold-over continues on the surface and the
//!    folded (negative) sheet cancels against the regular ones (paper §6, Fig. 8);
//! 4. unify copies of one grid point that a fold produced (traces of parametric length zero join
//!    them; then, Stallings-style, two edges leaving one set of copies in the same direction join
//!    their ends, which completes folds wider than a grid step; a +1/4 and a -1/4 singularity
//!    folded onto one grid point cancel into a regular vertex this way). The Stallings joins unite
//!    only true copies: never two points farther apart in 3-D than max_copy_distance grid units,
//!    only with a copy on a flipped sheet, away from cones, in short chains; when they still run
//!    away (round cap, or more than max_fold_share of the grid points) they are undone and
//!    stats.fold_merging_fell_back says so. Two grid points whose traces end in the same slot of a
//!    third one are copies as well (the map squashed the surface between them, e.g. around two
//!    cones on one integer point), joined when at most max_copy_distance apart; so are the grid
//!    points at one (u,v) on the edges and corners of a triangle flattened onto a segment (exactly,
//!    as the triangle covers no area). Then keep one
//!    outgoing edge per neighbour ordered by angle around the surface normal (around the centre of
//!    the neighbours; two neighbouring edges of a grid point to one set of copies are one edge; where
//!    that order pinches the face cycles through a set of copies, another cyclic order in which
//!    they all close as quads is taken), and build faces by
//!    turning at each grid point to the next edge clockwise of the arriving one (a face cycle that
//!    crosses a boundary or a dead-end direction, or has more than max_face_size vertices, is not
//!    emitted, it is counted and its position kept);
//! 5. map every grid point to 3-D by barycentric interpolation on its host triangle;
//! 6. keep the mesh an oriented manifold (keep_manifold.h): spikes around cones whose fan the map
//!    folded are taken out, face/reverse pairs cancelled, faces that are not disks or sit on a
//!    non-manifold edge or vertex dropped (a hole, with its position kept); then dissolve interior
//!    valence-2 vertices (dissolve_valence_two.h);
//! 7. split the even faces that a branch point of the map leaves (a vertex whose (u,v) 1-ring
//!    winds around it twice, though no triangle is flipped) into quads by chords
//!    (split_even_faces.h).

#include <map>
#include <vector>

#include <Eigen/Core>

#include "lq/mesh/quad_mesh.h"
#include "lq/mesh/mesh_types.h"
#include "lq/mesh/parametrization.h"
#include "lq/util/progress.h"

namespace lq {

//! \brief Options of extract_quads().
struct ExtractOptions {
  //! Unify the copies of a grid point that a fold-over produces (step 4). Off: every copy stays a
  //! vertex of its own (useful to see the raw traces).
  bool merge_fold_copies = true;
  //! Join the grid points on the edges and corners of a triangle that the map flattens onto a
  //! segment, at each integer point of the segment (step 4): they are one point of the cancelled
  //! map. Off only to show in tests what the join prevents.
  bool unite_across_flat_faces = true;
  //! Largest number of triangles one trace may cross before it is given up
  //! (0: 1000 + 20 sqrt(#F)); a trace given up counts as a dead end.
  int max_trace_steps = 0;
  //! Model length of one grid unit (the target edge length s, which lq-param records); 0: estimated
  //! from the map as the median over faces of sqrt(3-D area / (u,v) area).
  double grid_unit = 0.0;
  //! Largest 3-D distance between two grid points that a Stallings or shared-arrival join puts
  //! into one set of copies of one point (every member of one set against every member of the
  //! other, so joins cannot chain farther), in grid units (lq-extract accepts at most 1; larger values only show in tests what the
  //! guard prevents). A copy that a small fold (paper §6) produces lies inside the fold, within one
  //! grid cell of its twin; distinct grid points are a cell apart or more.
  double max_copy_distance = 1.0;
  //! Stallings joins that may build on each other (a fold a few grid steps wide needs a few).
  int max_fold_depth = 3;
  //! Rounds of Stallings joining; still joining after them counts as runaway (joins undone).
  int max_fold_rounds = 16;
  //! Share of the grid points the Stallings joins may unify before it counts as runaway.
  double max_fold_share = 0.03;
  //! Faces with more vertices are not emitted (counted as unclosed; the quads PLY stores face sizes
  //! as uint8).
  int max_face_size = 255;
  //! Dissolve interior valence-2 vertices (step 6).
  bool dissolve_valence_two = true;
  //! Split faces of 6 to max_split_face_size corners (an even number) into quads (step 7).
  bool split_even_faces = true;
  //! Largest face split in step 7 (a face of 4w corners surrounds a point the map winds w times).
  int max_split_face_size = 12;
};

//! \brief What extract_quads() found; every count is exact (no sampling).
struct ExtractStats {
  int grid_points_on_vertices = 0;  //!< vertices with integer (u,v)
  int grid_points_on_edges = 0;     //!< integer points strictly inside an edge
  int grid_points_in_faces = 0;     //!< integer points strictly inside a face
  int flipped_faces = 0;            //!< faces with negative (u,v) area after snapping
  int degenerate_faces = 0;         //!< faces with zero (u,v) area after snapping
  int seam_edges = 0;               //!< edges whose transition is not the identity
  int ambiguous_transitions = 0;    //!< edges degenerate in (u,v) whose rotation had to be guessed
  int inconsistent_vertices = 0;    //!< vertices whose transitions around them do not close up
  int singular_vertices = 0;        //!< vertices whose transitions compose to a rotation (cones)
  //! Interior vertices without holonomy whose (u,v) corner angles sum to 720 degrees or more: the
  //! map winds their 1-ring around them twice (a branch point), without any flipped triangle.
  int branch_vertices = 0;
  int traced_half_edges = 0;        //!< traces started (one per outgoing grid direction)
  int dead_end_traces = 0;          //!< traces that ran into the mesh boundary or got lost
  int lost_grid_points = 0;         //!< traces ending on a point that step 2 did not find (bug guard)
  int zero_length_edges = 0;        //!< traces through a fold back to the same (u,v) (step 4)
  int merged_grid_points = 0;       //!< grid point copies unified with another copy
  int folded_copies = 0;            //!< ... of them found by folding equal-direction edges (wide folds)
  int unmatched_half_edges = 0;     //!< traced edges whose reverse trace does not come back
  //! neighbouring edges of a grid point that end at one set of unified copies, taken as one edge
  int parallel_edges_joined = 0;
  //! sets of unified copies whose edges were put in another cyclic order than their angles around
  //! the surface normal, because it closes more face cycles through them as quads
  int unified_orders_changed = 0;
  int missing_face_cycles = 0;      //!< face cycles left open (near holes/unaligned boundaries)
  int boundary_loops = 0;           //!< open cycles that follow a grid-aligned boundary
  int degenerate_cycles = 0;        //!< closed cycles of fewer than 3 edges (dropped)
  int oversized_cycles = 0;          //!< closed cycles with more than max_face_size vertices (dropped)
  //! 3-D positions (mean of the grid points met) of the face cycles that could not be closed or
  //! were dropped (missing_face_cycles + oversized_cycles; at most 1000 kept).
  std::vector<Eigen::Vector3d> unclosed_face_positions;
  double grid_unit = 0.0;            //!< model length of one grid unit used (given or estimated)
  bool grid_unit_estimated = false;  //!< grid_unit came from the map, not from options
  int exact_copy_joins = 0;          //!< copies joined by zero-length traces or collapsed edges
  //! copies joined because they lie at one (u,v) on the edges of a triangle flattened to a segment
  int flat_face_joins = 0;
  //! copies joined because traces from both ended in the same slot of one grid point
  int shared_arrival_joins = 0;
  int rejected_far_joins = 0;        //!< Stallings joins refused: copies farther than max_copy_distance
  int rejected_cone_joins = 0;       //!< copy sets not folded from: a copy is a cone
  int rejected_unflipped_joins = 0;  //!< Stallings joins refused: no copy on a flipped sheet or fold
  int rejected_deep_joins = 0;       //!< copy sets not folded further: max_fold_depth reached
  int fold_rounds = 0;               //!< rounds of Stallings joining run
  bool fold_merging_capped = false;  //!< still joining after max_fold_rounds (undone)
  bool fold_merging_too_many = false;  //!< Stallings joins above max_fold_share (undone)
  bool fold_merging_fell_back = false; //!< the Stallings joins were undone (capped or too many)
  double max_copy_distance_found = 0.0;  //!< largest 3-D distance between members of two sets a guarded join united, model units
  int spikes_removed = 0;            //!< dangling edges taken out of face cycles (step 6)
  int spiked_hexagons_split = 0;     //!< hexagons left by a spike split into two quads (step 6)
  int cancelled_face_pairs = 0;      //!< face pairs over the same vertices in opposite senses (step 6)
  int non_manifold_faces_dropped = 0;  //!< faces dropped as not a disk or not manifold (step 6)
  //! 3-D positions (face centres) of those dropped faces, at most 1000 kept.
  std::vector<Eigen::Vector3d> dropped_face_positions;
  int dissolved_valence_two = 0;     //!< interior valence-2 vertices dissolved (step 6)
  int valence_two_vertices = 0;      //!< interior valence-2 vertices left in the output
  int even_faces_split = 0;          //!< even non-quad faces split into quads by chords (step 7)
  int valence_six_plus_vertices = 0; //!< interior vertices of valence 6 or more in the output
  std::map<int, int> faces_by_size;  //!< number of output faces per vertex count
  double seconds = 0.0;              //!< wall time of the extraction
};

//! \brief Extract the quad mesh induced by the integer grid of an integer-grid map (paper §6).
//! \param[in] mesh the input triangle mesh (the computational domain), #F faces.
//! \param[in] param per-corner (u,v) in grid units, #F by 6, corners in halfedge (fv_range) order;
//!   across an edge the two sides may differ by any rotation by k*90 degrees plus an integer
//!   translation (derived per edge, the seam flags are not needed); flipped faces are allowed.
//! \param[in] options see ExtractOptions.
//! \param[in] progress called per phase; returning false throws Cancelled.
//! \param[out] stats optional: counts of what was found and what went missing.
//! \return the polygon mesh (mostly quads, counter-clockwise as the input's faces); near holes or
//!   where the map is broken some faces are missing or not quads: that is reported in stats, not
//!   thrown.
//! \pre mesh is a triangle mesh with param.corner_uv.rows() == #F; |u|,|v| < 2^30.
//! \throw InputError if corner_uv has the wrong shape or holds non-finite or too large values, or
//!   if the triangles' (u,v) bounding boxes sum to more than 4e8 grid cells.
//! \throw Cancelled if progress asked to stop.
QuadMesh extract_quads(const TriMesh& mesh, const Parametrization& param, const ExtractOptions& options = {},
                       const Progress& progress = {}, ExtractStats* stats = nullptr);

}  // namespace lq
