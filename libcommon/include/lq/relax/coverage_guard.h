#pragma once
//! \file coverage_guard.h
//! \brief A bound on how far the relaxation may let the quad mesh recede from the input: the
//! one-sided distance input -> quads (the side of the Hausdorff distance that moving vertices on
//! the surface makes worse, where quads cut across thin parts and sharp edges) stays at most
//! (1 + growth) times the raw extraction's, at the points where lq-stats samples the input (its
//! vertices and face centroids).
//!
//! Only a few samples need watching: every point of a quad's fan triangles moves by at most the
//! largest vertex displacement D, so a sample at distance d0 from the raw quads is at most d0 + D
//! from the relaxed ones. Samples with d0 <= (1 + growth) H0 - D (H0 the raw maximum) can never
//! break the bound; each other one is attached to the quads around the raw quad nearest to it,
//! and its distance to those quads (an upper bound of its distance to the mesh) is what a move
//! must keep within the bound.

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "lq/mesh/quad_mesh.h"
#include "lq/mesh/mesh_types.h"

namespace lq::relax {

class CoverageGuard {
 public:
  //! \param[in] quads the raw quad mesh (its quads only count; other faces are ignored).
  //! \param[in] input the input triangle mesh.
  //! \param[in] growth allowed relative growth of the distance (>= 0).
  //! \param[in] max_move bound on every vertex's displacement, model units.
  CoverageGuard(const QuadMesh& quads, const TriMesh& input, double growth, double max_move);

  //! \brief Whether the watched samples whose nearest raw quad is q are within the bound with the
  //! vertices at position(v) (all at once when q's corners moved less than their least slack).
  bool near_samples_covered(int q, const std::function<Eigen::Vector3d(int)>& position) const;
  //! \brief Whether the exposed samples around quad q (those whose slack test failed in the last
  //! state passed to update(): only they can be uncovered by a move outside their nearest quad)
  //! are within the bound.
  bool exposed_samples_covered(int q, const std::function<Eigen::Vector3d(int)>& position) const;
  //! \brief Whether watched sample i is within the bound with the vertices at `position(v)`: its
  //! nearest quad's corners all within the slack limit - d0 of their raw positions (the foot point
  //! moved by at most that), else its distance to the quads around it.
  bool covered(int i, const std::function<Eigen::Vector3d(int)>& position) const;
  //! \brief Vertex v has moved (to position(v)): refresh the exposure of its near samples.
  void update(int v, const std::function<Eigen::Vector3d(int)>& position);
  //! \brief The raw maximum H0 (model units) and the bound (1 + growth) H0 (plus 1e-9 max_move for
  //! round-off).
  double raw_distance() const { return raw_; }
  double limit() const { return limit_; }
  int watched_samples() const { return int(sample_.size()); }

 private:
  bool within_slack(int i, const std::function<Eigen::Vector3d(int)>& position) const;
  bool corners_within(int q, double slack, const std::function<Eigen::Vector3d(int)>& position) const;

  const QuadMesh& quads_;
  std::vector<Eigen::Vector3d> sample_;     // watched samples
  std::vector<double> slack_;               // per watched sample: limit - its raw distance
  std::vector<int> near_;                   // per watched sample: its nearest raw quad
  std::vector<char> exposed_;               // per watched sample: its slack test fails
  std::vector<std::vector<int>> near_by_quad_;    // per face: samples whose nearest quad it is
  std::vector<double> min_slack_;                 // per face: the least slack of those
  std::vector<int> exposed_count_;                // per face: exposed samples around it
  std::vector<std::vector<int>> quads_at_;        // per vertex: its quads
  std::vector<std::vector<int>> quads_of_;  // per watched sample: the quads it may be covered by
  std::vector<std::vector<int>> by_quad_;   // per face: the watched samples attached to it
  double raw_ = 0, limit_ = 0;
};

}  // namespace lq::relax
