#pragma once
//! \file element_quality.h
//! \brief Shape figures of the elements of a polygon mesh: scaled Jacobian, corner angles and
//! edge lengths relative to s, with the tails (percentiles) that a minimum and a mean hide.

#include <vector>

#include "lq/mesh/quad_mesh.h"

namespace lq {

//! \brief Element shape of a polygon mesh. Angles and Jacobians over quads only; edge lengths
//! over the distinct edges of all faces.
struct ElementQuality {
  int quads = 0;                       //!< faces with 4 vertices
  int inverted_quads = 0;              //!< quads whose scaled Jacobian is <= 0 (a concave or folded corner)
  double scaled_jacobian_min = 0.0;    //!< smallest per-quad scaled Jacobian (0 without quads)
  double scaled_jacobian_p1 = 0.0;     //!< 1st percentile (nearest rank) of the per-quad scaled Jacobian
  double scaled_jacobian_mean = 0.0;   //!< mean of the per-quad scaled Jacobian
  double angle_deviation_mean_deg = 0.0;  //!< mean over quad corners of |angle - 90°|, degrees
  double angle_deviation_p99_deg = 0.0;   //!< 99th percentile (nearest rank) of |angle - 90°|, degrees
  double angle_deviation_max_deg = 0.0;   //!< largest |angle - 90°|, degrees
  double edge_length_mean = 0.0;       //!< mean edge length divided by s
  double edge_length_std = 0.0;        //!< standard deviation of edge length divided by s
};

//! \brief Scaled Jacobian of one quad: min over its corners of ((e_next x e_prev) . n) /
//! (|e_next| |e_prev|), n the quad's (Newell) unit normal. 1 for a square, <= 0 for a corner that
//! folds over or a degenerate quad.
//! \param[in] p the 4 corners, counter-clockwise, model units.
double scaled_jacobian(const Eigen::Vector3d p[4]);

//! \brief The corner angle at p[i] of the polygon p (radians, in [0, π]), between the edges to
//! its two neighbours; 0 when an edge has zero length.
double corner_angle(const Eigen::Vector3d& at, const Eigen::Vector3d& next, const Eigen::Vector3d& prev);

//! \brief Nearest-rank percentile: the smallest value v of `values` such that at least
//! `percent` % of them are <= v. Reorders `values`. 0 for an empty list.
double nearest_rank_percentile(std::vector<double>& values, double percent);

//! \brief Element figures of `mesh` with edge lengths divided by `s` (model units, > 0).
ElementQuality element_quality(const QuadMesh& mesh, double s);

}  // namespace lq
