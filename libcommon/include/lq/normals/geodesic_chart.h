#pragma once
//! \file geodesic_chart.h
//! \brief A geodesic polar chart (discrete exponential map) around a face barycenter: the truncated
//! front propagation of geodesic_ball.h that also carries, for every vertex it reaches, a 2-D chart
//! position u(v) with |u(v)| = the geodesic distance from c(source) to v.
//!
//! Why: distances from *any* point near the source follow from one chart, |u(x) - u(y)| for points
//! x, y of the chart, so one propagation serves a whole cluster of source faces (the clustered
//! Gaussian filter of filter_normals.h) instead of one propagation per face.
//!
//! Method: the chart is the source face's own 2-D frame (its barycenter at the origin). Each
//! fast-marching triangle update (virtual-source form, see geodesic_ball.h) unfolds the triangle
//! into the plane of its virtual source S; the chart position of the updated corner is S->p_k
//! rotated by the rotation that takes S->p_i and S->p_j to the chart positions u_i, u_j of the two
//! corners it came from (blended by where the ray crosses their edge). An update through an edge
//! only (Dijkstra) extends the chart position radially.
//! Accuracy (tests/unit/normals/geodesic_chart_test.cpp): on a developable surface (a plane, a
//! cylinder) the chart is an isometry, |u(x) - u(y)| equals the distance in the unrolled surface up
//! to rounding; on a sphere of radius R the distance between two chart points at geodesic distance
//! up to ρ from the source is off by O(ρ²/R²) relative (measured in the test). Across thin folds
//! and handles, chart positions are reached only along the surface, so their distances are
//! geodesic, not Euclidean.

#include <memory>
#include <vector>

#include "lq/normals/geodesic_ball.h"

namespace lq {

//! \brief One face of a chart: every corner reached by the front.
struct ChartFace {
  int face = -1;      //!< face index (OpenMesh idx)
  int local = -1;     //!< position of `face` in GeodesicBallMesh::face_order()
  double u[3][2]{};   //!< chart positions of its corners (model units); corner k is the source
                      //!< vertex of the face's k-th halfedge (OpenMesh fh_range order)
};

//! \brief The workspace of one thread (like GeodesicBall): not thread-safe, one per thread.
class GeodesicChart {
 public:
  //! \param[in] mesh the compact mesh; must outlive this object.
  explicit GeodesicChart(const GeodesicBallMesh& mesh);
  ~GeodesicChart();
  GeodesicChart(GeodesicChart&&) noexcept;
  GeodesicChart(const GeodesicChart&) = delete;
  GeodesicChart& operator=(const GeodesicChart&) = delete;

  //! \brief Propagate from c(source) up to geodesic distance `radius` and chart what it reaches.
  //! \param[in] source face index in [0, #F). \param[in] radius >= 0, model units.
  //! \return the faces of geodesic_ball(source, radius) (same order) whose three corners were
  //!         reached, with their corner chart positions. Valid until the next compute() call.
  //! \throw InputError if source is out of range or radius is negative or not finite.
  const std::vector<ChartFace>& compute(int source, double radius);

  //! \brief Geodesic distance from c(source) to vertex v after compute() (+inf if not reached).
  double vertex_distance(int v) const;
  //! \brief Chart position of vertex v after compute() (meaningful when vertex_distance is finite).
  void vertex_chart(int v, double u[2]) const;

  struct Work;  //!< implementation detail (defined in the .cpp)

 private:
  const GeodesicBallMesh* mesh_;
  std::unique_ptr<Work> work_;
};

}  // namespace lq
