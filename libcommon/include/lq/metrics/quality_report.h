#pragma once
//! \file quality_report.h
//! \brief All quality figures of an extracted quad mesh that the lq-extract sidecar (and the
//! lq-stats tool) report: topology of input and output, element quality, distance to the input
//! (DESIGN.md, "What good means").

#include "lq/mesh/quad_mesh.h"
#include "lq/mesh/mesh_types.h"
#include "lq/metrics/element_quality.h"
#include "lq/metrics/hausdorff_distance.h"
#include "lq/metrics/mesh_topology.h"

namespace lq {

//! \brief Quality of a quad mesh relative to its input and the target edge length s.
struct QualityReport {
  MeshTopology output;  //!< topology of the quad mesh
  MeshTopology input;   //!< topology of the input triangle mesh
  int quads = 0;        //!< faces with 4 vertices
  int other_faces = 0;  //!< faces of any other size
  double quad_fraction = 0.0;  //!< quads / faces (0 for an empty mesh)
  double edge_length_mean = 0.0;  //!< mean edge length divided by s
  double edge_length_std = 0.0;   //!< standard deviation of the edge length divided by s
  double angle_deviation_mean_deg = 0.0;  //!< mean |corner angle - 90| over quad corners, degrees
  double angle_deviation_max_deg = 0.0;   //!< largest |corner angle - 90| over quad corners, degrees
  double scaled_jacobian_min = 0.0;   //!< smallest per-quad scaled Jacobian (1 square, <= 0 inverted)
  double scaled_jacobian_mean = 0.0;  //!< mean over quads of the per-quad minimum
  double scaled_jacobian_p1 = 0.0;    //!< 1st percentile of the per-quad scaled Jacobian (element_quality.h)
  double angle_deviation_p99_deg = 0.0;  //!< 99th percentile of |corner angle - 90| over quad corners, degrees
  int inverted_quads = 0;             //!< quads with scaled Jacobian <= 0
  HausdorffDistance distance;         //!< to and from the input, fractions of its bbox diagonal
};

//! \brief The full report.
//! \param[in] quads the extracted mesh.
//! \param[in] input the input triangle mesh.
//! \param[in] s target edge length, model units (edge lengths are reported divided by it).
//! \param[in] options sampling of the distance computation.
//! \throw InputError if s <= 0 or the input has no faces.
QualityReport quality_report(const QuadMesh& quads, const TriMesh& input, double s,
                             const HausdorffOptions& options = {});

//! \brief The same with the input's closest-point tree built by the caller (`surface` must be a
//! SurfaceProjector of `input`), for callers that score several quad meshes against one input.
QualityReport quality_report(const QuadMesh& quads, const TriMesh& input, double s, const SurfaceProjector& surface,
                             const HausdorffOptions& options = {});

}  // namespace lq
