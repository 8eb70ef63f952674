#pragma once
// Internal to the normals module: groups the source faces of the Gaussian filter into small
// geodesic clusters, so that one geodesic chart (lq/normals/geodesic_chart.h) serves every face of
// a cluster.

#include <vector>

#include "front_propagation.h"

namespace lq {
namespace detail {

struct SourceClusters {
  std::vector<int> start;     // cluster c owns members[start[c] .. start[c+1])
  std::vector<int> members;   // local face indices (GeodesicBallMesh::face_order()); seed first
  std::vector<double> reach;  // upper bound of the geodesic distance from the seed's barycenter
                              // to the barycenter of every member (model units)
  int size() const { return static_cast<int>(start.size()) - 1; }
};

// Deterministic clustering: the local (Morton) order is cut into a fixed number of ranges; in each,
// seeds are a maximal packing of faces at least fraction · radius[seed] apart, and every face joins
// its nearest seed. Distances are shortest paths through edge midpoints inside the range, an upper
// bound of the geodesic distance, so `reach` bounds the geodesic distance too. Faces with radius 0
// belong to no cluster. The result does not depend on `threads`.
// radius: per local face, the kernel radius r(f) (model units, >= 0). fraction > 0.
SourceClusters cluster_sources(const GeodesicBallMesh::Data& d, const std::vector<double>& radius,
                               double fraction, int threads);

}  // namespace detail
}  // namespace lq
