#pragma once
//! \file handle_loops.h
//! \brief Short homologically non-trivial loops of a mesh (one around each handle first) and
//! their periods in a parametrization: the integer translation a map picks up along a loop.
//!
//! A handle survives the extraction only if the map wraps its short loop at least a few grid
//! units: a loop whose period rounds to (0,0) or to one unit collapses the tube around it (no
//! quad ring, or one quad glued to itself). Loops are dual: cycles of faces, each step across a
//! shared edge. Non-triviality is decided in Z2 homology by the intersection parity with the
//! primal generators of a tree-cotree decomposition (Eppstein 2003).

#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include <Eigen/Core>

#include "lq/mesh/mesh_types.h"
#include "lq/param/cut_mesh.h"
#include "lq/param/seamless_constraints.h"

namespace lq {

//! \brief A closed cycle of faces: face[i] and face[i+1 mod n] share edge[i].
struct DualLoop {
  std::vector<int> faces;
  std::vector<int> edges;
  double length = 0;  //!< model units, centroid to centroid: an upper bound of the geodesic (zig-zag)
  std::uint64_t homology = 0;  //!< Z2 class: bit i = intersection parity with generator i
};

//! \brief Up to `2 genus` shortest dual loops whose Z2 classes are independent, shortest first,
//! from shortest-path trees grown from up to `max_sources` faces spread over the mesh.
//! Meshes of genus 0 give none; a genus above 32 is capped at the first 64 generators.
std::vector<DualLoop> short_handle_loops(const TriMesh& mesh, int max_sources = 400);

//! \brief The transition a map picks up along a loop: g ↦ R^rotation g + translation.
struct LoopPeriod {
  int rotation = 0;  //!< quarter turns
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
};

//! \brief The loop's translation as two linear forms of the parametrization's variables x (the
//! seam chains' translations, layout of seamless_constraints.h), valid for the map's integer
//! variables whatever their values; `rotation` is the loop's holonomy in quarter turns.
struct LoopForm {
  int rotation = 0;
  std::array<std::map<int, double>, 2> translation;  //!< u and v: variable index -> coefficient
};
LoopForm loop_form(const TriMesh& mesh, const DualLoop& loop, const CutMesh& cut, const SeamlessConstraints& sc);

//! \brief The loop's period in the map x.
LoopPeriod loop_period(const LoopForm& form, const Eigen::VectorXd& x);

//! \brief Length of the loop's path in a map, grid units: through each face's (u,v) centroid and
//! the midpoint of each shared edge, every half step measured in its own face's chart (so no
//! transition is needed). How many quads the loop crosses: a handle whose loop is a few grid
//! units long in 3-D (length / s) but far shorter in (u,v) is squeezed by the map. Flipped faces
//! count with their (u,v) extent, so a fold adds length rather than cancelling it.
//! \param[in] corner_uv #F by 6: (u0,v0,u1,v1,u2,v2) per face, fv_range order.
double loop_uv_length(const TriMesh& mesh, const DualLoop& loop, const Eigen::MatrixXd& corner_uv);

//! \brief One short handle loop as a map sees it (the sidecar's `handle_loop_list`).
struct HandleLoopFigures {
  double length_over_s = 0;  //!< 3-D length through the face centroids / mean S(f)
  double uv_length = 0;      //!< loop_uv_length in the written map, grid units
  int faces = 0;             //!< faces on the loop
  int first_face = -1;       //!< one of them (the trees' source)
  int rotation = 0;          //!< holonomy, quarter turns
  Eigen::Vector2d relaxed_translation = Eigen::Vector2d::Zero();  //!< in the relaxed map
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();          //!< in the written map
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();             //!< loop_centroid
};

//! \brief The 3-D centroid of the loop's face centroids (where to look for it).
Eigen::Vector3d loop_centroid(const TriMesh& mesh, const DualLoop& loop);

}  // namespace lq
