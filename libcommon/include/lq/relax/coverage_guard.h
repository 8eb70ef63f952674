#pragma once
//! \file coverage_guard.h
//! \brief A bound on how far the relaxation may let the quad mesh recede from the input: the
//! one-sided distance input -> quads (the side of the Hausdorff distance that moving vertices on
//! the surface makes worse, where quads cut across thin parts and sharp edges) stays at most
//! (1 + growth) times the raw extraction's, at the points where lq-stats samples the input (its
//! vertices and face centroids).
//!
//! The samples are watched in cells, not one by one, so that the guard's work follows the quad
//! mesh and not the input's resolution. The distance to the quads is 1-Lipschitz: a cell of
//! samples within r of its representative sample c is within the bound L when d(c) + r <= L.
//! Cells come from splitting the samples' bounding box in octants until each part either
//!  - can never break the bound: d0(c) + r <= L - D, D the largest vertex displacement (every
//!    point of a quad's fan triangles moves by at most D), so it is not watched at all, or
//!  - has room: d0(c) + 2r <= L (d0 the raw distance), or is a single sample (r = 0).
//! The raw maximum H0 itself (L = (1 + growth) H0) is found by the same splitting, refined only
//! where d0(c) + r can exceed the largest d0 found so far.
//!
//! Each watched cell is covered by one quad (first its nearest raw quad): a quad whose corners
//! did not move covers its cells as before, so a vertex move only re-checks the cells of the
//! quads around it; a cell its quad no longer covers passes to another quad around its nearest
//! raw one that does, and a move that leaves a cell uncovered is refused. A cell's distance to its
//! quad is kept for the quad's corners as they were at a snapshot; while the corners stay within
//! delta of it, distance + delta + r <= L decides without measuring again.

#include <array>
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

  //! \brief Whether every watched cell that quad q covers is within the bound with the vertices
  //! at position(v), by q or by another quad around the cell's nearest raw quad.
  bool quad_covered(int q, const std::function<Eigen::Vector3d(int)>& position) const;
  //! \brief Vertex v has moved (to position(v), a state quad_covered() accepted for its quads):
  //! the cells its quads no longer cover pass to a quad that does.
  void update(int v, const std::function<Eigen::Vector3d(int)>& position);
  //! \brief The raw maximum H0 over the input samples (model units) and the bound (1 + growth) H0
  //! (plus 1e-9 max_move for round-off).
  double raw_distance() const { return raw_; }
  double limit() const { return limit_; }
  //! \brief Input samples in watched cells, and the number of those cells.
  int watched_samples() const { return watched_samples_; }
  int watched_cells() const { return int(center_.size()); }

 private:
  bool cell_within(int c, int q, const std::function<Eigen::Vector3d(int)>& position) const;
  int other_cover(int c, int q, const std::function<Eigen::Vector3d(int)>& position) const;
  void assign(int c, int q);
  double drift(int q, const std::function<Eigen::Vector3d(int)>& position) const;
  double snapshot_distance(int c, int q) const;

  const QuadMesh& quads_;
  std::vector<Eigen::Vector3d> center_;      // per watched cell: its representative sample
  std::vector<double> radius_;               // per watched cell: farthest member from the centre
  std::vector<std::vector<int>> around_;     // per watched cell: quads sharing a vertex with its nearest raw quad
  std::vector<int> cover_;                   // per watched cell: the quad that covers it now
  std::vector<int> slot_;                    // per watched cell: its index in covers_[cover_]
  std::vector<double> known_;                // per watched cell: its distance to its quad's snapshot
  std::vector<std::array<Eigen::Vector3d, 4>> snapshot_;  // per face: its corners when known_ was measured
  std::vector<std::vector<int>> covers_;     // per face: the watched cells it covers
  std::vector<std::vector<int>> quads_at_;   // per vertex: its quads
  int watched_samples_ = 0;
  double raw_ = 0, limit_ = 0;
};

}  // namespace lq::relax
