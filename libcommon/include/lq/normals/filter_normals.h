#pragma once
//! \file filter_normals.h
//! \brief The filtered normal field n̂ of paper §3 (scale-aware Gaussian filter of the face
//! normals over geodesic balls), and its implicit diffusion alternative. Entry point of lq-normals.
//!
//! Gaussian (the paper's definition):
//!   n̂(f) = normalize( Σ_{f' ∈ B_r(f)} N(f') G_σ(dist(c(f), c(f'))) A_{f'} ),  r = radius_factor·σ,
//! with geodesic distances and A_{f'} = area(f' ∩ B_r(f)) from lq/normals/geodesic_ball.h (see its
//! accuracy statement). G_σ(x) = exp(-x²/2σ²) (the constant factor cancels in the normalization).
//! Paper default: σ = s/2 for a target edge length s, r = 2σ; with a sizing field S(f), σ(f) = S(f)/2.
//!
//! How the geodesic distances are found (NormalFilterOptions::cluster_radius):
//! - 0: one truncated fast marching per face (GeodesicBall). Distances and rim areas as stated in
//!   geodesic_ball.h.
//! - > 0 (default 1): faces are grouped into clusters of faces within cluster_radius · r of a seed,
//!   and one geodesic chart from the seed's barycenter (geodesic_chart.h) serves every member.
//!   - The distance from member m to f' is the chart distance between their barycenters.
//!   - The area of f' inside B_r(m) is the chart triangle clipped by the disk (exact clipping),
//!     scaled to the true area.
//!   - A member whose disk reaches a boundary face, or a chart tear, is filtered with its own
//!     GeodesicBall instead. A tear is a face whose chart edges are more than 1.5× longer or
//!     shorter than its true ones: fronts that went around a thin part or a cone meet there.
//!     Near a boundary, straight chart lines would cut across holes that geodesics go around.
//!   - When the average ball holds fewer than about 20 faces (π r² over the mean face area),
//!     GeodesicBall is used throughout: charts do not pay there.
//!   - Identical to the per-face method on developable surfaces (tested: 1e-5° on a cylinder).
//!   - Against it on curved surfaces the angle between the two n̂ is small on average and largest
//!     on faces whose normal the filter turns far (figures: docs/RESULTS.md).
//!
//! Diffusion: backward-Euler heat flow of the three coordinates of the face normal field,
//!   (M + L_κ) u = M N,  u = n̂ before renormalization,
//! with M = diag(face areas) and L_κ the face-based (dual-edge, two-point flux) Laplacian whose
//! edge weight is κ_e |e| / |c_i - c_j| (|c_i - c_j| = barycenter distance through the edge,
//! unfolded), κ_e = (σ_i² + σ_j²)/4: for uniform σ this is one step of time t = σ²/2, the heat
//! kernel whose variance matches G_σ. Solved by conjugate gradients (default: fastest) or by one sparse Cholesky factorization
//! (Solver::Direct; CHOLMOD when the library is built with LQ_HAVE_CHOLMOD, else Eigen's
//! SimplicialLDLT) and 3·diffusion_steps solves. The one-step resolvent kernel has the same
//! variance as G_σ but heavier tails; diffusion_steps > 1 splits t into equal steps (closer to
//! the Gaussian). Against the Gaussian method (angle between the two n̂; tested on a smooth torus:
//! mean < 1°, max < 2°; figures on the shared meshes: docs/RESULTS.md) the two agree on
//! smooth regions and differ near sharp and thin features (the resolvent's heavier tails reach
//! past the Gaussian's truncation radius), so diffusion flips fewer faces on thin parts.
//!
//! Cost (scripts/bench-normals; figures in docs/RESULTS.md): diffusion is the cheapest, the
//! Gaussian with clustered charts next, one ball per face the dearest on large balls. The Gaussian cost grows with the ball size, i.e. with (σ / edge length)². The charts' share of
//! it falls with the cluster size; what remains is per face pair (one exp) and per rim face (one
//! exact clip).
//!
//! Conventions and special cases (normative):
//! - Output n̂ is #F by 3, unit length, in the model frame, one row per face index.
//! - σ(f) = 0 gives exactly the input unit normal N(f) of a non-degenerate face (bitwise).
//! - Degenerate (zero-area) faces have no input normal and never contribute (A = 0). They get the
//!   filtered normal of their neighbourhood: the filter result at their barycenter if nonzero, else
//!   (σ = 0, or a neighbourhood of degenerate faces only) the normalized sum of the area-weighted
//!   normals of the nearest faces in edge-adjacency order with a nonzero normal; (0,0,1) if their
//!   whole connected component is degenerate. Never NaN. Counted in `fallback_faces`.
//! - Output is bitwise identical for any thread count (each face is computed by one thread in a
//!   fixed order; threads only split the face range).

#include <Eigen/Core>

#include "lq/mesh/mesh_types.h"
#include "lq/util/progress.h"

namespace lq {

//! \brief Parameters of filter_normals (defaults as the paper advertises, given σ).
struct NormalFilterOptions {
  //! Standard deviation σ of the kernel, model units (>= 0). 0 = unfiltered input normals exactly
  //! (the MIQ baseline). lq-normals sets σ = s/2 for a target edge length s.
  double sigma = 0;
  //! Kernel truncation: the ball radius is r = radius_factor · σ (paper: r = 2σ). > 0.
  double radius_factor = 2.0;
  //! Optional per-face σ(f) (#F entries, >= 0, model units), e.g. S(f)/2 from a sizing field S.
  //! When non-empty it overrides `sigma`.
  Eigen::VectorXd face_sigma;
  enum class Method {
    Gaussian,   //!< explicit geodesic Gaussian (the paper's definition)
    Diffusion,  //!< implicit heat flow (the fast alternative; ignores radius_factor)
  };
  Method method = Method::Gaussian;
  //! Gaussian only: how the geodesic distances are found. > 0: the sources are grouped into
  //! clusters of faces within cluster_radius · r of a seed face, and one geodesic chart from the
  //! seed (geodesic_chart.h) gives the distances of all of them (much faster on large balls; the
  //! same result on developable surfaces, see the accuracy note above). 0: one geodesic ball per
  //! face (geodesic_ball.h). In [0, 2].
  double cluster_radius = 1.0;
  //! Diffusion only: number of equal backward-Euler steps splitting t = σ²/2 (>= 1).
  int diffusion_steps = 1;
  enum class Solver {
    Iterative,  //!< conjugate gradients (Jacobi), relative residual 1e-6, multi-threaded
    Direct,     //!< one sparse Cholesky factorization, 3·diffusion_steps solves
  };
  //! Diffusion only: how (M + t L) u = M N is solved. Both give the same field to ~1e-3 degrees.
  Solver diffusion_solver = Solver::Iterative;
  //! Worker threads (>= 0). 0 = std::thread::hardware_concurrency(). Output is identical
  //! for any value.
  int threads = 0;
};

//! \brief Figures of a run (lq-normals' sidecar "stats").
struct NormalFilterStats {
  int flipped_faces = 0;       //!< faces with N(f)·n̂(f) < 0 (fold-overs, paper Fig. 5/8)
  double mean_angle_deg = 0;   //!< mean angle between N(f) and n̂(f), degrees, non-degenerate faces
  double max_angle_deg = 0;    //!< max of the same
  double mean_ball_faces = 0;  //!< Gaussian: mean number of faces in B_r(f) (0 for diffusion or σ = 0)
  double mean_cluster_faces = 0;  //!< Gaussian with cluster_radius > 0: mean faces per chart
  int exact_ball_faces = 0;  //!< Gaussian with cluster_radius > 0: faces near a tear or boundary of
                             //!< their chart, filtered with their own geodesic ball instead
  int degenerate_faces = 0;    //!< zero-area faces in the input
  int fallback_faces = 0;      //!< faces whose weighted sum vanished (see conventions above)
  int threads = 1;             //!< threads actually used
  double seconds = 0;          //!< wall time of filter_normals
};

//! \brief Compute the filtered normal field n̂ of paper §3 (or its diffusion variant).
//! \param[in] mesh triangle mesh (boundaries, several components and degenerate faces allowed).
//! \param[in] options see NormalFilterOptions.
//! \param[in] progress called with the fraction done and phase "filtering normals" (Gaussian) or
//!            "assembling" or "factorizing", then "diffusing normals" (diffusion), from the calling
//!            thread only, about
//!            every 1% of the work; returning false cancels.
//! \param[out] stats optional figures of the run.
//! \return #F by 3 unit filtered normals n̂ (conventions above).
//! \throw InputError for an empty mesh, a negative or non-finite σ (or face_sigma entry), a
//!        face_sigma of the wrong size, radius_factor <= 0, diffusion_steps < 1 or threads < 0.
//! \throw SolverError if the diffusion factorization fails.
//! \throw Cancelled if progress returned false (no result).
Eigen::MatrixX3d filter_normals(const TriMesh& mesh, const NormalFilterOptions& options,
                                const Progress& progress = {}, NormalFilterStats* stats = nullptr);

//! \brief Angle statistics between two unit normal fields of the same mesh (e.g. Gaussian versus
//!        diffusion), in degrees: {mean, max, 95th percentile}.
//! \param[in] A,B #F by 3 unit normals.  \pre A.rows() == B.rows() > 0.
//! \throw InputError if the sizes differ or are zero.
Eigen::Vector3d normal_angle_stats_deg(const Eigen::MatrixX3d& A, const Eigen::MatrixX3d& B);

}  // namespace lq
