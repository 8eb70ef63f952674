#pragma once
//! \file mixed_integer_solver.h
//! \brief Mixed-integer least squares by greedy rounding (Bommes et al. 2009, "MIQ"; the CoMISo
//! approach), shared by lq-field (period jumps, paper §4.4) and lq-param (integer translations and
//! positions, paper §5).
//!
//! Problem: minimize E(x) = 1/2 x^T H x - g^T x   subject to   C x = d,   x_i integer for i in I.
//! Constraints are eliminated (never penalized), so they hold to round-off.
//!
//! The algorithm:
//! 1. Elimination (constraint_elimination.h): x = P y + q; the reduced problem over y is
//!    unconstrained, A = P^T H P, b = P^T (g - H q). Redundant rows are dropped and counted.
//! 2. Relaxed solve: A y = b by sparse Cholesky (sparse_cholesky.h), unless the problem brings
//!    its relaxed optimum (MixedIntegerProblem::relaxed).
//! 3. Greedy rounding: repeatedly fix the `variables_per_step` cheapest not yet rounded integer
//!    variables to their nearest integer and update the others. Two update engines:
//!    - Gauss-Seidel phase, while more than `dense_rounding_limit` integer variables are left
//!      (lq-field's tens of thousands of period jumps): the rounding cost is the energy estimate
//!      (round(y_j) - y_j)^2 A_jj; the neighbourhood of the fixed variables is relaxed by local
//!      Gauss-Seidel; if that does not converge within `local_max_iterations` updates, the system
//!      with the fixed variables pinned is re-factorized (numeric only, same pattern) and solved.
//!    - Dense phase, once at most `dense_rounding_limit` remain (lq-param's hundreds of
//!      translations and singularity positions): with Sigma = (A^{-1}) restricted to the remaining
//!      integer variables (one factorization, sparse forward substitutions), fixing y_j to v moves
//!      the others exactly by Sigma_{:,j} (v - y_j) / Sigma_jj and raises the energy by exactly
//!      (v - y_j)^2 / (2 Sigma_jj), the rounding cost used there. Each step is a rank-one update
//!      of Sigma, no sparse solve at all; this is the exact greedy MIQ rounding, fast.
//!    A final solve with all integers fixed gives the continuous variables their exact optimum.
//!    After a dense phase it can reuse that phase's factorization (MixedIntegerOptions::
//!    final_solve; by default only when asked): with y0 the exact solution before the phase and R its k integers, fixing y_R = v
//!    gives y0 + A_p^{-1} E_R lambda with Sigma lambda = v - y0_R (Sigma the phase's covariance
//!    block, one dense k by k Cholesky), then iterative refinement of the same form down to
//!    round-off; a new factorization only if the refinement does not get there.
//!    Rounding is to the nearest integer (std::round, halves away from zero); ties in cost go to
//!    the smaller variable index, so runs are deterministic.
//!    Validity (optional, MixedIntegerOptions::check): before a variable that decides a watched
//!    form is fixed, the candidates in order of energy increase (the nearest integer, the other
//!    neighbour, then one beyond each) are shown to the check until one counts no violation; the
//!    first with the fewest violations is taken, the nearest when none does better; a variable
//!    the fixed ones determine (no variance left) always takes its nearest. Pairs of forms that
//!    must not both round to 0 (RoundingCheck::apart) are rounded jointly in the dense phase.
//!    Without a check, or when the check never prefers another candidate and no apart pair
//!    comes near (0,0), the result is exactly the plain greedy one.
//!    Folds (optional, MixedIntegerOptions::folds, dense phase only): every rounding also weighs
//!    the fold-overs a local update shows for each candidate (see FoldCheck).
//! 4. Back substitution x = P y + q; eliminated integer variables are integral by construction.
//!
//! Degenerate cases, by design:
//! - no integer variables: one solve; all variables integer: no final solve; no constraints: P = I.
//! - A semi-definite H whose null space the constraints fix (a parametrization pinned at one
//!   vertex) is fine: the reduced A is positive definite.
//! - Variables that appear neither in the energy nor (after elimination) in any coupling term
//!   are set to 0 (integers included) and counted in `zero_energy_variables`.
//! - A reduced A singular on a component nothing fixes (e.g. a cross field with no constraint:
//!   rotating all crosses costs nothing) is detected by the factorization (non-positive pivot, or
//!   pivot ratio below 1e-14); the solver then factorizes A + eps I, eps = `regularization` times
//!   the mean |diagonal| of A, and iterates refinement y += (A + eps I)^{-1}(b - A y): this
//!   converges to the minimizer of E closest to the start (0 on the free component) and leaves
//!   the determined components exact. `regularized` reports it. If b is not orthogonal to the null
//!   space (E unbounded below), refinement cannot reduce the residual and SolverError is thrown.
//!   Integer variables that move along such a null direction see a huge variance in the dense
//!   phase (rounding them is nearly free), which is the right answer for them.
//!
//! Cost guide: the dense phase is O(k^3) in the number k of
//! integers it handles and needs one factorization; the Gauss-Seidel phase is ~ a few hundred
//! single-variable updates per rounded variable on the MIQ field system at local_tolerance 1e-3.

#include <array>
#include <functional>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "lq/solver/sparse_cholesky.h"
#include "lq/util/progress.h"

namespace lq {

//! \brief The quadratic problem. n variables, m constraints.
struct MixedIntegerProblem {
  Eigen::SparseMatrix<double> H;  //!< n by n, symmetric positive semi-definite (both triangles stored)
  Eigen::VectorXd g;              //!< n
  Eigen::SparseMatrix<double> C;  //!< m by n linear equality constraints (may be 0 by n; may be redundant)
  Eigen::VectorXd d;              //!< m
  std::vector<int> integer_variables;  //!< indices in [0,n) that must take integer values (duplicates ignored)
  //! Optional (empty: the solver computes it): the relaxed optimum, a minimizer of E subject to
  //! C x = d with integrality ignored, for callers that know it in closed form (lq-field's
  //! transport along the dual spanning forest). It replaces the relaxed factorization when it
  //! checks out (C x = d and a vanishing reduced gradient, to round-off); otherwise it is ignored.
  Eigen::VectorXd relaxed;
};

//! \brief How the rounding estimates the cost of rounding one variable (Gauss-Seidel phase; the
//! dense phase uses the exact energy increase unless `Distance` is chosen).
enum class RoundingCost {
  Distance,  //!< |round(x) - x|, as in CoMISo / MIQ
  Energy,    //!< (round(x) - x)^2 A_jj (GS phase), exact energy increase (dense phase)
};

//! \brief An optional validity test of the rounding, kept generic: it sees the values of the
//! linear forms of x it watches, never the solver's internals.
//!
//! Implementations: cone_separation_check (lq/param/cone_separation.h: no two nearby singular
//! vertices of the parametrization on one integer point).
struct RoundingCheck {
  //! A linear form of x: Σ coefficient · x[index] over its terms.
  using Form = std::vector<std::pair<int, double>>;
  //! The forms the test reads. Empty: no check. A form is decided as soon as every free
  //! variable it depends on after the elimination is fixed: a difference x_a − x_b of two
  //! variables that move together is decided before either of them.
  std::vector<Form> watched;
  //! Number of violations for the given values of the watched forms: value[k] is form k's value
  //! once decided, NaN while it is open or depends on a continuous variable. Must count only
  //! what the decided values show, so that fixing a variable can only add violations.
  std::function<int(const std::vector<double>& value)> violations;
  //! Pairs (k, l) of watched forms that must not both end within half a unit of 0: the two
  //! coordinate differences of two points that must not coincide. The dense phase rounds such a
  //! pair as one decision once its current value rounds to (0,0) while it is open: its other
  //! integers as the greedy would, then its last one or two jointly to the integers of least
  //! exact energy increase that keep the points apart (apart_rounding.h). Pairs decided in the
  //! Gauss-Seidel phase, or over continuous variables, are left to `violations` alone.
  std::vector<std::pair<int, int>> apart;
  //! Optional: called once with the relaxed optimum x, before the first rounding, so that
  //! `violations` can judge the rounded values against the relaxed ones.
  std::function<void(const Eigen::VectorXd& relaxed_x)> relaxed;

  bool active() const { return !watched.empty() && bool(violations); }
};

//! \brief An optional validity test of the rounding against fold-overs of a 2D map held in x:
//! triangles whose signed area, (u1 − u0)(v2 − v0) − (u2 − u0)(v1 − v0), must stay positive.
//!
//! In the dense phase each candidate of a rounding (the floor and the ceiling, the check's
//! choice, or a pair's joint choices) is judged after a cheap local update: with the candidate
//! fixed, the free variables within `rings` steps of the decided ones in the graph of the reduced
//! system are re-solved (everything beyond held at its current value), and the listed triangles
//! that touch them and end with an area of at most 1e-10 are counted. Candidates are ranked by
//! RoundingCheck violations, then that count, then energy increase; the chosen candidate's local
//! solution is kept as the new current value of its neighbourhood.
struct FoldCheck {
  //! Per triangle, the indices in x of u0, v0, u1, v1, u2, v2.
  std::vector<std::array<int, 6>> positive;
  //! Neighbourhood radius of the local update, in steps of the reduced system's graph.
  int rings = 3;

  bool active() const { return !positive.empty(); }
};

//! \brief How the final solve after a dense phase is done (see the file comment).
enum class FinalSolve {
  Refactorize,  //!< always a new factorization
  Cheaper,      //!< reuse the dense phase's factorization when k^3/3 <= the sparse factorization's flops
  Reuse,        //!< always reuse it (a new factorization only if the refinement fails)
};

//! \brief How the rounding proceeds.
struct MixedIntegerOptions {
  //! Integer variables fixed per rounding step (the cheapest ones first). 1 = classic MIQ.
  int variables_per_step = 1;
  //! After each rounding, update the neighbourhood by Gauss-Seidel instead of a full re-solve
  //! when it converges within local_max_iterations; a direct CHOLMOD solve otherwise.
  //! false: re-solve after every Gauss-Seidel phase step (slow; for comparisons).
  bool local_updates = true;
  //! Maximum number of single-variable Gauss-Seidel updates per rounding step (CoMISo's
  //! default budget); beyond it the step falls back to a re-factorization.
  int local_max_iterations = 100000;
  //! Gauss-Seidel stops updating a variable once its update |r_i / A_ii| is at most this
  //! (in the variables' own units: radians for lq-field, grid cells for lq-param). The greedy
  //! order only needs approximate values and the final solve makes the continuous variables
  //! exact, so 1e-3 suffices; much tighter values make Gauss-Seidel crawl on the MIQ field system
  //! (free period jumps make it badly conditioned) and fall back to re-factorizations.
  double local_tolerance = 1e-3;
  //! Multiple rounding (CoMISo's idea, per variable here): 0 = off (plain greedy). Otherwise each
  //! Gauss-Seidel phase step, after its `variables_per_step` greedy picks, also fixes every next
  //! variable of the greedy order whose current value is within this distance of its nearest
  //! integer, up to the first one that is not (all of them may go, past dense_rounding_limit).
  //! Variables the relaxation already decides are then rounded in a few steps instead of one per
  //! step; ambiguous ones stay greedy (and go to the dense phase as usual). Rounding targets are
  //! the nearest integers either way, so on a problem where every value is within the threshold
  //! of the integer greedy would pick, the result is the same.
  double multiple_rounding_threshold = 0;
  //! Round all integer variables at once after the relaxed solve (fast and crude), then re-solve
  //! the continuous ones.
  bool direct_rounding = false;
  //! Switch to the exact dense rounding phase once at most this many integer variables are left
  //! unrounded (memory 8 * limit^2 bytes, time ~ limit^3 / 3 flops). 0 disables the dense phase.
  int dense_rounding_limit = 1000;
  //! Cost used to pick the variables to round first.
  RoundingCost rounding_cost = RoundingCost::Energy;
  //! Relative Tikhonov weight used only when the reduced system is singular (see file comment).
  double regularization = 1e-8;
  //! Sparse factorization backend (default Eigen's SimplicialLDLT; CHOLMOD on request).
  SparseCholesky::Backend linear_solver = SparseCholesky::Backend::Default;
  //! The final solve after a dense phase: the same result to round-off either way. The default
  //! keeps a new factorization, whose round-off lq-param's maps were measured with (its
  //! injectivity repair amplifies round-off on a few meshes); lq-field takes Cheaper.
  FinalSolve final_solve = FinalSolve::Refactorize;
  //! Optional validity test of each rounding choice (see RoundingCheck and the file comment).
  RoundingCheck check;
  //! Optional fold test of each rounding choice in the dense phase (see FoldCheck).
  FoldCheck folds;
};

//! \brief Solution and figures of the run.
struct MixedIntegerResult {
  Eigen::VectorXd x;              //!< n, integer variables exactly integral
  int rounding_steps = 0;         //!< number of greedy steps taken
  int full_solves = 0;            //!< direct sparse (re-)factorizations
  bool relaxed_given = false;     //!< the problem's relaxed optimum was used (no relaxed solve)
  bool final_solve_reused = false;  //!< the final solve reused the dense phase's factorization
  int local_solves = 0;           //!< steps settled by Gauss-Seidel alone
  int redundant_constraints = 0;  //!< constraint rows found linearly dependent and dropped
  double energy = 0;              //!< E(x) at the solution
  double max_constraint_residual = 0;  //!< max |C x - d|

  double relaxed_energy = 0;       //!< E at the relaxed (continuous) optimum: a lower bound
  Eigen::VectorXd relaxed_x;       //!< n, the relaxed (continuous) optimum, before any rounding
  int reduced_variables = 0;       //!< size of the reduced (unconstrained) problem
  int eliminated_variables = 0;    //!< variables eliminated by constraints (= independent rows)
  int integer_free = 0;            //!< integer variables left free by the elimination (rounded)
  int integer_eliminated = 0;      //!< integer variables eliminated (integral by construction)
  int dense_steps = 0;             //!< rounding steps done in the dense phase
  int zero_energy_variables = 0;   //!< free variables with no energy term, set to 0
  int gauss_seidel_updates = 0;    //!< single-variable Gauss-Seidel updates, all steps together
  bool regularized = false;        //!< the reduced system was singular (see file comment)
  int check_rejections = 0;        //!< roundings where the check made the other candidate win
  int check_violations = 0;        //!< violations the check counts in the final assignment
  int apart_fixed = 0;             //!< RoundingCheck::apart pairs rounded jointly off (0,0)
  int fold_rejections = 0;         //!< roundings where FoldCheck made a non-nearest candidate win
  int fold_checks = 0;             //!< local updates FoldCheck ran
  double seconds_elimination = 0;  //!< wall time of constraint elimination and reduction
  double seconds_relaxed = 0;      //!< wall time of the relaxed solve
  double seconds_rounding = 0;     //!< wall time of rounding and the final solve
};

//! \brief Solve the mixed-integer problem by greedy rounding (or direct rounding).
//! \param[in] problem H, g, C, d, integer_variables as documented in MixedIntegerProblem.
//! \param[in] options rounding strategy; defaults are classic MIQ with energy-aware costs.
//! \param[in] progress called per rounding step batch with phase "mixed-integer rounding".
//! \return x with C x = d to round-off (max_constraint_residual) and x_i integral for i in I.
//! \throw InputError if sizes disagree, an index is out of range, an entry is not finite or H is
//!        not symmetric.
//! \throw SolverError if the constraints are inconsistent (naming the row), if a row over integer
//!        variables only cannot keep integrality (see constraint_elimination.h), or if the energy
//!        is unbounded below on a component no constraint fixes.
//! \throw Cancelled if progress asks to stop.
MixedIntegerResult solve_mixed_integer(const MixedIntegerProblem& problem,
                                       const MixedIntegerOptions& options = {},
                                       const Progress& progress = {});

}  // namespace lq
