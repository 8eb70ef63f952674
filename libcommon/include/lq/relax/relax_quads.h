#pragma once
//! \file relax_quads.h
//! \brief Element quality by relaxation on the input surface (issue 13, lq-relax): the vertices
//! of a quad mesh move tangentially, the connectivity stays exactly as it is.
//!
//! Each sweep visits the movable vertices in index order (Gauss-Seidel, deterministic) and takes
//! one damped Newton step of the sum of corner energies (corner_energy.h) of the corners that the
//! vertex belongs to, in its tangent plane (surface vertices) or along its curve (feature and
//! boundary vertices, feature_curves.h), then projects the vertex back onto the input triangles
//! by a walk from where it was (input_surface.h: it stays on its own sheet) or onto its curve. A trial position is accepted only if
//!  - the energy decreases (eps = 0 is a barrier: a valid corner never folds),
//!  - it stays within max_displacement * s of the vertex's original position (untangling steps),
//!    or within min(max_displacement, smoothing_displacement) * s (steps of valid neighbourhoods),
//!  - no incident quad's scaled Jacobian falls below min(its value in the input, max(keep_jacobian,
//!    the smallest value over the input's quads)): no quad below where it started unless it stays
//!    above keep_jacobian, and the mesh's minimum never decreases,
//!  - no incident edge becomes shorter than min(its current length, 5% of s) (vertices never merge),
//!  - no incident quad's centre gets farther from the input surface than deviation_share allows,
//!  - the input stays as close to the quads as hausdorff_growth allows (coverage_guard.h);
//! else the step is halved, and after 12 halvings the vertex stays where it is (steps of valid
//! corners away from low or folded quads first try over_relaxation times the Newton step). The first full_sweeps sweeps visit
//! every vertex that moved or has a moving neighbour; the later ones only those near quads that
//! are still below 0.2 scaled Jacobian or folded. Corners that start
//! folded get the regularized energy (eps > 0, halved every sweep down to 1e-3) until they unfold:
//! the untangling phase of Garanzha et al. 2021, applied vertex by vertex.
//! Vertices that stay put: the corners of the curve network, vertices of non-quad faces, quad
//! mesh boundary vertices that are not on an input boundary (holes of the extraction).

#include "lq/mesh/quad_mesh.h"
#include "lq/mesh/mesh_types.h"
#include "lq/util/progress.h"

namespace lq::relax {

//! \brief Options of relax_quads(); each default is the one lq-relax --help shows.
struct RelaxOptions {
  int max_sweeps = 30;             //!< bound on the Gauss-Seidel sweeps
  //! Sweeps over all vertices; the later ones (up to max_sweeps) visit only the vertices of quads
  //! below 0.2 scaled Jacobian or with a folded corner and the vertices sharing a quad with them
  //! (opt-in, e.g. 15: fewer sweeps' work, at some cost in angle deviation)
  int full_sweeps = 30;
  //! Steps of vertices whose corners are all valid, away from quads below 0.2 or folded, first
  //! try this multiple of the Newton step (successive over-relaxation), then the Newton step and
  //! its halvings; in [1, 2), 1: plain (opt-in: it changes which of the folds get undone)
  double over_relaxation = 1.0;
  double max_displacement = 1.0;   //!< largest distance of a vertex from its original position, fraction of s
  //! The same bound for steps of vertices whose corners are all valid (not untangling), fraction of s
  double smoothing_displacement = 1.0;
  double keep_jacobian = 0.5;      //!< a quad may lose scaled Jacobian down to this (never below its input value nor the input's minimum)
  double size_weight = 0.05;       //!< weight of the size term (edge length s) against the shape term (right angles), untangling
  double smoothing_size_weight = 0.01;  //!< the same weight for steps of vertices whose corners are all valid
  double aspect_weight = 0.0;      //!< share of the shape term that also asks for equal edges at a corner
  //! A quad's centre may get as far from the input surface as it was in the input, or this share
  //! of the largest such distance over the input quads, not farther (keeps the Hausdorff distance).
  double deviation_share = 0.5;
  //! The input -> quads distance at the input's vertices and face centroids may grow to (1 + this)
  //! times the raw extraction's largest, not farther (coverage_guard.h)
  double hausdorff_growth = 0.05;
  double feature_angle_deg = 40;   //!< input edges sharper than this (dihedral, degrees) are feature curves; 180: none
  double reference_length = 0;     //!< edge length the energy aims at, model units; 0: s
  //! Local/global shape iterations before the sweeps (square_fit.h, shape_solve.h); 0: none
  int shape_iterations = 10;
  double shape_damping = 0.5;      //!< mu of shape_solve.h: larger takes shorter global steps
  //! Share of the target squares' side that is the reference length (the rest is the fitted side)
  double shape_size_weight = 0.0;
  //! Global projected Newton steps of all valid vertices at once after the shape iterations and
  //! before the sweeps (tangent_newton.h), each with a line search under the same bounds; 0: none
  int newton_iterations = 0;
  //! Passes after the sweeps over the vertices of quads below keep_jacobian, each vertex moved
  //! by a compass search to raise the smallest scaled Jacobian of its quads (same bounds); 0: none
  int jacobian_polish_passes = 3;
  //! Corners at an interior vertex of k != 4 quads aim at 360 / k degrees (corner_energy.h), not 90
  bool valence_targets = false;
  //! > 0: while smoothing valid corners, the shape term grows like |angle - target| (smoothed by
  //! this many radians) instead of its square, so that deviation gathers where it is forced
  double robust_angles = 0.0;
};

//! \brief What the relaxation did.
struct RelaxStats {
  int surface_vertices = 0;  //!< moved on the surface
  int curve_vertices = 0;    //!< moved along a feature or boundary curve
  int fixed_vertices = 0;    //!< kept in place (corners, non-quad faces, holes of the extraction)
  int watched_samples = 0;   //!< input samples the Hausdorff bound checks (coverage_guard.h)
  int watched_cells = 0;     //!< the cells they are checked in
  int shape_iterations = 0;  //!< local/global shape iterations run
  long shape_taken_back = 0; //!< vertex moves of the shape and Newton iterations taken back (a bound broken)
  int newton_iterations = 0; //!< global Newton iterations run
  int polish_passes = 0;     //!< passes of the scaled Jacobian polish run
  long polish_moves = 0;     //!< vertex moves of the polish
  int sweeps = 0;            //!< sweeps run
  int local_sweeps = 0;      //!< of those, sweeps over the low quads' region only (after full_sweeps)
  long accepted_steps = 0;   //!< vertex moves accepted
  long rejected_steps = 0;   //!< vertex solves where no trial position was acceptable
  double max_displacement = 0;  //!< largest distance moved from the original position, fraction of s
  int folded_corners_before = 0;  //!< quad corners folded about their quad's reference normal, input
  int folded_corners_after = 0;   //!< the same, output
  int low_quads = 0;         //!< quads left with a scaled Jacobian below 0.2
  int low_quads_forced = 0;  //!< of those, quads with a fixed vertex or a vertex in at most 2 faces
  bool converged = false;    //!< the last sweep moved no vertex by more than 1e-3 s
  double setup_seconds = 0;  //!< of `seconds`: the set-up on the input (closest-point search, curves, roles)
  double setup_cpu_seconds = 0;  //!< of `cpu_seconds`: the set-up
  double shape_cpu_seconds = 0;  //!< of `cpu_seconds`: the shape iterations
  double newton_cpu_seconds = 0; //!< of `cpu_seconds`: the global Newton iterations
  double seconds = 0;        //!< wall time of the relaxation (without reading and quality figures)
  double cpu_seconds = 0;    //!< processor time of the same (single-threaded: wall time on an idle machine)
};

//! \brief Relax `quads` on the surface of `input`.
//! \param[in] quads polygon mesh on (or near) the input surface; non-quad faces are kept and
//!   their vertices stay in place.
//! \param[in] input the triangle mesh the quads were extracted from.
//! \param[in] s target edge length, model units (> 0).
//! \return the same faces, vertices moved.
//! \param[in] face_sizing optional S(f), one positive target edge length per input face (model
//!   units): each vertex's corners then aim at S of the input face under it instead of the
//!   reference length (the size term; the shape term does not depend on it). Bounds stay in s.
//! \throw InputError if s <= 0, an option is out of range or the sizing does not fit the input.
QuadMesh relax_quads(const QuadMesh& quads, const TriMesh& input, double s, const RelaxOptions& options = {},
                     const Progress& progress = {}, RelaxStats* stats = nullptr,
                     const Eigen::VectorXd& face_sizing = Eigen::VectorXd());

}  // namespace lq::relax
