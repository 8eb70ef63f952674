#pragma once
//! \file cone_spacing.h
//! \brief Cones at the target scale: an opposite-sign pair of cones closer than the spacing
//! threshold (default s) cannot both sit on distinct integer points without folding the map
//! (Bommes et al. 2013), so it is cancelled when the field allows it; and the nearest-cone
//! distances that show what is left.

#include <vector>

#include <Eigen/Core>

#include "lq/field/cross_field.h"
#include "lq/mesh/mesh_types.h"

namespace lq {

//! \brief Parameters of cancel_close_cone_pairs.
struct ConeSpacingOptions {
  double spacing = 0;  //!< model units; pairs closer than this along mesh edges are cancelled; 0 = off
  //! A cancellation is kept when the smoothness energy of its neighbourhood rises by at most this
  //! (radians^2, uniform weights): one edge carrying a whole quarter-turn mismatch, (pi/2)^2.
  double max_energy_rise = 2.4674011002723395;
  //! The angles are re-solved on the faces within this many spacings of the pair's path.
  double region_factor = 2.0;
  //! Spread what is left: a cone with another cone closer than the spacing moves to a vertex
  //! between 1 and move_reach spacings away (along the mesh) that is at least one spacing from every
  //! other cone, the candidates farthest from its crowding neighbour first (at most move_tries of
  //! them), kept under the same energy rule.
  bool spread = true;
  double move_reach = 1.5;
  int move_tries = 3;
  //! Then move a cone out of each close pair the curvature does not force (ClosePair::forced;
  //! needs the curvature argument): to the nearest vertex, along the mesh within unforced_reach
  //! spacings, that is at least one spacing from every other cone (at most unforced_tries of
  //! them, nearest first), kept under the same energy rule.
  bool move_unforced = false;
  double unforced_reach = 3.0;
  int unforced_tries = 8;
};

//! \brief Figures of cancel_close_cone_pairs.
struct ConeSpacingResult {
  int pairs_found = 0;     //!< opposite-sign pairs closer than the spacing (each cone in one pair)
  int pairs_cancelled = 0; //!< kept: both cones lost one quarter
  int pairs_kept = 0;      //!< the energy rise was too large (the geometry forces the pair)
  int cones_moved = 0;     //!< crowded cones moved at least one spacing from every other cone
  int unforced_moved = 0;  //!< of those, moved out of unforced pairs (ConeSpacingOptions::move_unforced)
};

//! \brief Cancel opposite-sign cone pairs closer than options.spacing, greedily, closest first.
//!
//! For a pair a (index sign c) and b (sign -c), the shortest path a = x_0, ..., x_k = b along
//! interior mesh edges (never through an edge between two constrained faces, whose jump the
//! angles fix) gets its period jumps changed by one quarter each, oriented so that I(a) and I(b)
//! move one quarter towards 0 and every inner vertex of the path keeps its index (each inner vertex
//! sees the change twice, in opposite directions: lq/field/singularity_index.h). The angles of the
//! free faces within region_factor x spacing of the path are then re-solved with every jump fixed
//! (outside faces and constrained faces stay), and the change is kept if the energy rise is at
//! most max_energy_rise. The index sum does not change (only pairs of opposite sign cancel).
//! Then, with options.spread, crowded cones are moved the same way (a quarter of index carried
//! along a path from the cone to its new vertex; see ConeSpacingOptions::spread).
//! \param[in] quarters #V current indices (lq/field/singularity_index.h), updated for kept pairs.
//! \param[in,out] theta #F, period_jump #E: the field, updated in place.
//! \param[in] fixed #F, 1 where theta must stay (constraints, anchors).
//! \param[in] curvature optional #V K(v) (lq/field/gaussian_curvature.h), for move_unforced.
ConeSpacingResult cancel_close_cone_pairs(const TriMesh& mesh, const Eigen::VectorXd& kappa,
                                          const Eigen::VectorXd& weights, const std::vector<char>& fixed,
                                          std::vector<int>& quarters, Eigen::VectorXd& theta,
                                          std::vector<int>& period_jump, const ConeSpacingOptions& options,
                                          const Eigen::VectorXd* curvature = nullptr);

//! \brief Distance from each cone to its nearest other cone (straight line, a lower bound of the
//! distance on the surface), divided by unit.
struct NearestConeDistances {
  double min = 0, median = 0;  //!< 0 when there are fewer than two cones
  int below = 0;               //!< cones whose nearest neighbour is closer than threshold / unit
};
NearestConeDistances nearest_cone_distances(const TriMesh& mesh, const std::vector<Singularity>& cones,
                                            double unit, double threshold);

//! \brief A cone whose nearest cone is closer than the threshold, with the measure of whether the
//! geometry at the filter's scale forces the two that close.
//!
//! The neighbourhood N is every vertex within the threshold (along mesh edges) of either cone.
//! The cones in N carry cluster_quarters of index; the filtered surface carries curvature_quarters
//! of Gaussian curvature there (sum of K(v) over N, lq/field/gaussian_curvature.h, in quarter
//! turns). The pair is forced when that curvature, rounded to quarters, covers the cluster's
//! index with the same sign: the cones sit where the curvature they stand for is, and spreading
//! them one threshold apart would carry index out of the curved region. An opposite-sign pair
//! with nothing else in N (cluster 0) is never forced: it cancels without changing the index sum.
struct ClosePair {
  int a = -1, b = -1;              //!< vertices, a < b
  double distance = 0;             //!< straight line, units of unit
  int quarters = 0;                //!< I(a) + I(b), quarters
  int cluster_quarters = 0;        //!< index of every cone in N, quarters
  int cluster_cones = 0;           //!< cones in N (a and b included)
  double curvature_quarters = 0;   //!< sum of K over N / (pi/2)
  bool forced = false;
};

//! \brief The cones of a vertex index field (#V quarter turns), in vertex order.
std::vector<Singularity> cones_of(const std::vector<int>& quarters);

//! \brief True when the curvature of a neighbourhood covers its cones' index (ClosePair).
bool curvature_forces(int cluster_quarters, double curvature_quarters);

//! \brief Every cone paired with its nearest cone (straight line) when that is closer than
//! threshold, each unordered pair once, closest first, with the forcing measure of ClosePair.
//! \param[in] curvature #V, K(v) radians.
std::vector<ClosePair> close_cone_pairs(const TriMesh& mesh, const Eigen::VectorXd& curvature,
                                        const std::vector<Singularity>& cones, double unit, double threshold);

}  // namespace lq
