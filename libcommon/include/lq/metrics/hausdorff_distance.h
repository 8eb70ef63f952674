#pragma once
//! \file hausdorff_distance.h
//! \brief Distance between the extracted quad mesh and the input surface, one-sided both ways,
//! by sampling and exact closest-point queries on AABB trees (lq/metrics/surface_projector.h).
//! The queries run in parallel (HausdorffOptions::threads); the figures are the same for any
//! thread count.

#include "lq/mesh/quad_mesh.h"
#include "lq/mesh/mesh_types.h"
#include "lq/metrics/surface_projector.h"

namespace lq {

//! \brief Sampled Hausdorff distances, all as fractions of the input's bounding-box diagonal.
struct HausdorffDistance {
  double output_to_input = 0.0;  //!< max over samples of the quad mesh of the distance to the input
  double input_to_output = 0.0;  //!< max over samples of the input of the distance to the quad mesh
  double symmetric = 0.0;        //!< the larger of the two
  double mean_output_to_input = 0.0;  //!< mean of the first one-sided distances
  double bbox_diagonal = 0.0;    //!< of the input, model units (the unit of the fractions)
  int output_samples = 0;        //!< points sampled on the quad mesh
  int input_samples = 0;         //!< points sampled on the input
};

//! \brief Options of hausdorff_distance().
struct HausdorffOptions {
  //! Samples per triangle edge: each quad is split into triangles (fan) and each triangle sampled
  //! at the barycentric points (i/r, j/r), i + j <= r, which include its vertices and edges.
  int output_resolution = 4;
  //! Same on the input's triangles; 1 samples the vertices only, 0 vertices and centroids.
  int input_resolution = 0;
  //! Threads for the closest-point queries; 0 = one per hardware thread.
  int threads = 0;
};

//! \brief One-sided distances in both directions between a quad mesh and the input triangle mesh.
//! \param[in] quads the extracted mesh (faces of any size, triangulated as fans for distances).
//! \param[in] input the input triangle mesh, model units.
//! \param[in] options sampling density.
//! \return distances as fractions of the input's bounding-box diagonal; an empty quad mesh gives
//!   output_to_input = 0 and input_to_output = infinity.
//! \throw InputError if the input has no faces.
HausdorffDistance hausdorff_distance(const QuadMesh& quads, const TriMesh& input, const HausdorffOptions& options = {});

//! \brief The same with the input's closest-point tree built by the caller (`surface` must be
//! a SurfaceProjector of `input`), for callers that measure several quad meshes against one input.
HausdorffDistance hausdorff_distance(const QuadMesh& quads, const TriMesh& input, const SurfaceProjector& surface,
                                     const HausdorffOptions& options = {});

}  // namespace lq
