#pragma once
//! \file edge_length_by_sizing.h
//! \brief Achieved against asked edge length, per region of a sizing field (issue 12): how closely
//! the quad edges follow a per-face target edge length S(f).
//!
//! Every undirected edge of the quad mesh is counted once. Its asked length is S of the input face
//! nearest to its midpoint (closest point on the input surface). The edges are then grouped:
//! - when S takes at most `max_distinct` distinct values over the input faces, one region per
//!   distinct value that some edge asks for (regions in increasing order of S);
//! - otherwise `bins` quantile bins of the edges' asked S: the edges sorted by asked S are cut into
//!   `bins` runs of (nearly) equal count, a cut never splitting edges of one asked value, so a bin
//!   can be larger and there can be fewer bins.
//! A region's `asked` is the mean asked S of its edges (the value itself for a distinct value).

#include <vector>

#include <Eigen/Core>

#include "lq/mesh/quad_mesh.h"
#include "lq/mesh/mesh_types.h"

namespace lq {

//! \brief One region of the sizing field and the quad edges that lie in it (model units).
struct SizingRegion {
  double asked = 0.0;          //!< mean asked S of the region's edges
  double asked_min = 0.0;      //!< smallest asked S in the region
  double asked_max = 0.0;      //!< largest asked S in the region
  double achieved_mean = 0.0;  //!< mean length of the region's edges
  double achieved_std = 0.0;   //!< standard deviation of their lengths
  double achieved_over_asked_mean = 0.0;  //!< mean of length / asked S over the region's edges
  int edges = 0;               //!< edges in the region
};

//! \brief The regions, and the mean of length / asked S over all edges.
struct EdgeLengthBySizing {
  std::vector<SizingRegion> regions;
  double achieved_over_asked_mean = 0.0;
  int edges = 0;  //!< edges counted (all edges of the quad mesh)
};

//! \brief Options of edge_length_by_sizing().
struct SizingRegionOptions {
  int max_distinct = 8;  //!< at most this many distinct S values: one region per value
  int bins = 5;          //!< otherwise this many quantile bins of the edges' asked S
};

//! \brief Group the quad edges by the asked S near them. \param sizing S(f), one positive value per
//! face of \p input. Throws InputError if the sizes disagree; an empty quad mesh gives no region.
EdgeLengthBySizing edge_length_by_sizing(const QuadMesh& quads, const TriMesh& input, const Eigen::VectorXd& sizing,
                                         const SizingRegionOptions& options = {});

}  // namespace lq
