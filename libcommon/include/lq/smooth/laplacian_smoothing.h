#pragma once
//! \file laplacian_smoothing.h
//! \brief Explicit Laplacian smoothing of a triangle mesh's vertex positions: the pre-smoothing
//! baseline of paper §7, Fig. 10 ("0, 30 and 100 iterations of Laplacian smoothing" before stock
//! Mixed-Integer Quadrangulation), after Taubin 1995 / Desbrun et al. 1999.
//!
//! One iteration moves every free vertex i towards the weighted mean of its one-ring:
//!   x_i ← x_i + λ (Σ_j w_ij x_j / Σ_j w_ij − x_i),
//! all vertices at once from the previous iteration's positions (Jacobi order, so the result does
//! not depend on the vertex order). Normalizing by Σ_j w_ij makes every step a convex
//! combination for 0 < λ ≤ 1, so the explicit scheme is stable for any triangle sizes.
//! Boundary vertices stay fixed, so open surfaces do not shrink from their rims.

#include <Eigen/Core>

#include "lq/mesh/mesh_types.h"
#include "lq/util/progress.h"

namespace lq {

//! \brief Parameters of laplacian_smoothing().
struct LaplacianSmoothingOptions {
  //! How each neighbour j of vertex i is weighted.
  enum class Weights {
    Uniform,  //!< w_ij = 1 (the "umbrella" operator; also evens out triangle sizes)
    Cotan,    //!< w_ij = (cot α_ij + cot β_ij)/2 of the angles opposite edge ij, recomputed every
              //!< iteration; negative weights (obtuse triangles) are clamped to 0, and a vertex
              //!< whose weights sum to ~0 falls back to uniform weights for that iteration
  };
  int iterations = 10;               //!< number of explicit steps, >= 0 (0 returns the input)
  Weights weights = Weights::Uniform;
  double lambda = 0.5;               //!< step size λ, in (0, 1]
  bool fix_boundary = true;          //!< keep boundary vertices where they are
};

//! \brief Figures of a laplacian_smoothing() run (lq-smooth's report).
struct LaplacianSmoothingStats {
  int iterations = 0;           //!< steps done
  int fixed_vertices = 0;       //!< vertices that were not moved (boundary)
  double max_displacement = 0;  //!< largest distance a vertex moved from its input position
  double mean_displacement = 0; //!< mean distance over all vertices
  double seconds = 0;           //!< wall time
};

//! \brief Smooth the vertex positions of `mesh` by explicit Laplacian steps.
//! \param[in] mesh triangle mesh (connectivity and input positions); not modified.
//! \param[in] options iterations, weights, step size, boundary handling.
//! \param[in] progress reports after each iteration ("smoothing"); may cancel.
//! \param[out] stats optional figures of the run.
//! \return #V by 3 smoothed vertex positions (model units), vertex order kept; faces are unchanged
//!         (the caller writes them with mesh's faces).
//! \pre mesh has at least one face.
//! \throw InputError if iterations < 0, λ is not in (0, 1], or the mesh has no faces.
//! \throw Cancelled if progress asked to stop.
Eigen::MatrixX3d laplacian_smoothing(const TriMesh& mesh, const LaplacianSmoothingOptions& options,
                                     const Progress& progress = {}, LaplacianSmoothingStats* stats = nullptr);

}  // namespace lq
