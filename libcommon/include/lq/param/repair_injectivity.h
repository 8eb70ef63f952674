#pragma once
//! \file repair_injectivity.h
//! \brief Injectivity repair of a rounded integer-grid map (issue 10's "robust step"): with the
//! integers fixed, move the continuous variables so that every face takes its target orientation,
//! keeping every linear constraint of the seamless map exactly.
//!
//! Target orientation: J is the Jacobian of the map in the face's projected cross frame scaled by
//! S(f) (orientation_energy.h: frame_jacobians), so det J > 0 means "oriented as the field asks".
//! A face with a reversed projected cross (nᵀn̂ < 0, paper §6) is asked to flip; if the rounded
//! map flipped it, it must stay flipped (det J > 0 in its own frame); if the rounded map left it
//! unflipped, its frame is reflected so that it stays unflipped. Every other face must come out
//! with positive (u,v) area. A face is "bad" when its (u,v) area in the target orientation is at
//! most 1e-10 grid units² (the threshold ParamStats uses for flips). Faces of zero area in space have
//! no frame: they are never bad, and their vertices never move (lq-param's spring term holds their
//! coincident corners together; moving them here would pull those apart).
//!
//! Method: the ε-regularised untangling energy (untangling_energy.h) of Garanzha et al. 2021,
//! Σ_f A(f̂)/S(f)² f_ε(J_f), minimised with ε decreased over outer iterations by the paper's rule
//! (ε_{k+1} = 2 sqrt(μ(μ − D_min)) with μ = (1 − σ) χ(D_min, ε_k), σ = max(1 − E_k/E_{k−1}, 0.1))
//! until no face is bad. Inner iterations are Newton steps with per-face Hessians projected to
//! positive semi-definite (in closed form, untangling_energy.h), on the reduced variables y of
//! x = P y + q (constraint_elimination.h), assembled as Pᵀ H P into a sparsity pattern fixed per
//! region (so the Cholesky factorization's symbolic analysis is done once per region), with a
//! backtracking line search that keeps the energy decreasing. With `converging_schedule`, ε starts
//! from the worst det (0.2 |D_min|, as the paper's code does) and each ε gets more Newton steps.
//!
//! Locality: only the vertices within `region_radius` target edge lengths (graph distance along
//! edges, in units of S) of a bad face move; the rest of the map, the optimum of E_orient, stays as
//! it was. The integer variables and every vertex outside the region are pinned by extra rows
//! ahead of C before the elimination. If bad faces remain, the region radius doubles, up to
//! `max_rounds` rounds; a round that orients no more faces than the last ends the repair.
//!
//! Parts (with `separate_parts`; otherwise the region is one part): the region falls apart into
//! groups of faces that share no free variable (one per fold, as a rule). Each part is untangled on its own, with its own ε schedule, line search and stall
//! test, and kept only if it has fewer bad faces and no more unintended flips than before, so one
//! fold that no move can undo (two cones rounded onto one point) neither holds back the line
//! search of the others nor takes their repair down with it. With the vertex indices given, a
//! part whose result makes a new branch point (a fold turned into a ring that winds twice round a
//! vertex, next to a cone whose ring winds too little: no face flipped, yet not locally injective)
//! is untangled again with E_orient's rotation term ‖J − Id‖² added, and rejected if it still
//! makes one (with `reject_branch_points`). The map that comes back is never worse: unless the number of bad faces drops, x0 is
//! returned unchanged.

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "lq/mesh/mesh_types.h"
#include "lq/param/cut_mesh.h"
#include "lq/param/projected_cross.h"
#include "lq/solver/sparse_cholesky.h"

namespace lq {

//! \brief Limits and parameters of repair_injectivity.
struct RepairOptions {
  //! Weight λ of the area term against the conformal term (the paper's θ = 1/128).
  double lambda = 1.0 / 128;
  //! Radius of the first region around the bad faces, in target edge lengths S(f).
  double region_radius = 2.0;
  //! ε of the first outer iteration, in units of det J (1 at the ideal map).
  double initial_epsilon = 1.0;
  //! ε shrinks at least by this factor per outer iteration (the paper's rule alone can take
  //! dozens of updates when a fold is hard to undo).
  double max_epsilon_ratio = 0.5;
  //! Rounds of region growth (the radius doubles each round).
  int max_rounds = 4;
  //! ε updates per round.
  int max_outer_iterations = 30;
  //! A round stops after this many ε updates without fewer bad faces.
  int stall_iterations = 6;
  //! Newton steps per ε (the paper minimises to convergence for each ε; a few steps per ε and
  //! more ε updates untangle with fewer steps in all).
  int max_newton_iterations = 3;
  //! Newton steps per ε stop when one lowers E_ε by less than this fraction.
  double newton_tolerance = 1e-6;
  //! The converging schedule (experimental, off): ε_0 = epsilon_per_min_det · |min det J| as in
  //! Garanzha et al.'s code instead of initial_epsilon, converging_newton_iterations Newton steps
  //! per ε, the parts untangled separately (separate_parts) and a work cap of at least
  //! converging_max_work. Far fewer folds left on coarse maps, but more boundary edges after
  //! the extraction on several, and slower on large tangles.
  bool converging_schedule = false;
  double epsilon_per_min_det = 0.2;
  int converging_newton_iterations = 5;
  double converging_max_work = 100;
  //! Newton steps of the whole repair, all rounds together; a step on one part of a region
  //! counts as that part's share of the region's faces.
  int max_total_newton_iterations = 300;
  //! Work of the whole repair, in Newton steps over the whole mesh: the faces of the region summed
  //! over all Newton steps stay below max_work · #F. Unlike a time cap it gives the same map on
  //! every machine, and it bounds the cost of leftovers no move can orient (a region that keeps
  //! growing around them).
  double max_work = 20;
  //! Cap on the processor time of the process in seconds, counted from the start of the repair
  //! and checked between Newton steps; <= 0: none.
  double max_seconds = 0;
  //! Sparse factorization backend of the Newton systems.
  SparseCholesky::Backend linear_solver = SparseCholesky::Backend::Cholmod;
  //! Untangle the independent parts of a region one by one, each with its own ε schedule, line
  //! search, stall test and acceptance (see the file comment); false: the region as one problem.
  bool separate_parts = false;
  //! Weight ρ of E_orient's term ‖J − Id‖² next to the untangling energy (reduced_untangling.h)
  //! on the first try of every part; 0: the untangling energy alone.
  double rotation_weight = 0;
  //! ρ of the second try of a part whose first result made a new branch point; <= 0: no second try.
  double branch_rotation_weight = 1;
  //! A part's result that makes a new branch point (map_validity.h) is tried again with the
  //! rotation term, and rejected if it still does. Needs vertex_quarters.
  bool reject_branch_points = false;
  //! #V, the cross-field index of every vertex in quarter turns (map_validity.h's vertex_quarters),
  //! for reject_branch_points; empty: branch points are not checked.
  std::vector<int> vertex_quarters;
  //! Boundary edges lie on iso-lines, so boundary vertices have a winding to check (map_validity.h).
  bool boundary_aligned = true;
};

//! \brief What the repair did.
struct RepairStats {
  int bad_before = 0;          //!< faces not in their target orientation in x0
  int bad_after = 0;           //!< ... in the returned x
  int unintended_before = 0;   //!< flipped faces without a reversed cross in x0 (ParamStats::flipped_other)
  int unintended_after = 0;    //!< ... in the returned x
  int rounds = 0;              //!< regions tried
  int outer_iterations = 0;    //!< ε updates, all rounds
  int newton_iterations = 0;   //!< Newton steps, all rounds
  int region_vertices = 0;     //!< movable vertices in the last round
  int parts = 0;               //!< independent parts untangled, all rounds
  int parts_accepted = 0;      //!< ... whose result was kept
  int parts_branch_rejected = 0;  //!< ... rejected because they made a new branch point
  double epsilon = 0;          //!< ε of the last outer iteration (0 if none ran)
  double max_constraint_residual = 0;  //!< max |C x − d| and max |x_i − x0_i| over the fixed variables
  bool accepted = false;       //!< false: x0 was returned (nothing to repair, or no improvement)
  double seconds = 0;          //!< wall time
};

//! \brief Repair the orientation of a map over a cut mesh.
//! \param[in] mesh, cut, cross  the mesh, its vertex copies and projected crosses (#F)
//! \param[in] target_length     #F, S(f) in model units
//! \param[in] C, d              the linear constraints C x = d of the map (x0 satisfies them)
//! \param[in] fixed             indices of x to keep at their x0 values (the rounded integers)
//! \param[in] x0                the map: u, v of copy c at x0[2c], x0[2c+1]; other entries are
//!                              the constraints' extra variables (translations)
//! \param[in] options           see RepairOptions
//! \param[out] stats            optional figures
//! \return the repaired x, or x0 (see the file comment); C x = d and the fixed entries hold to
//!         round-off either way (a result that does not is discarded).
Eigen::VectorXd repair_injectivity(const TriMesh& mesh, const CutMesh& cut, const ProjectedCross& cross,
                                   const Eigen::VectorXd& target_length, const Eigen::SparseMatrix<double>& C,
                                   const Eigen::VectorXd& d, const std::vector<int>& fixed,
                                   const Eigen::VectorXd& x0, const RepairOptions& options = {},
                                   RepairStats* stats = nullptr);

}  // namespace lq
