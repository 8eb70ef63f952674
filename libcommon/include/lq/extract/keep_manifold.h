#pragma once
//! \file keep_manifold.h
//! \brief The last guard of the extraction (step 6 of extract_quads.h, before the valence-2
//! dissolving): the polygon mesh that lq-extract writes is an oriented 2-manifold, possibly with
//! holes, whatever the map did.
//!
//! A face cycle of the extraction is a disk only where the grid around it is clean. Next to a
//! cone whose fan the map folded (e.g. two cones that the rounding put on one integer point, or a
//! cone whose corners cancel to a single direction), or at a fold copy left unjoined, a grid point
//! keeps one traced edge: the face cycle around it runs out along that edge and back (a spike,
//! x y x), so the face repeats a vertex. A pinched cycle that passes one vertex twice is not a
//! disk and changes the genus; two cycles over the same vertices in opposite senses are a flat
//! pillow that gives their edges four faces. This step removes spikes (the dangling edge carries
//! no surface; the hexagon a spike leaves, the quad loop around a cone whose other directions
//! cancelled, becomes two quads along the dangling edge's line), cancels pillows (a face and its
//! reverse cancel, as fold copies do), and drops whatever is still not a disk or not manifold, so
//! the result has a hole there instead, with its position kept.

#include <vector>

#include <Eigen/Core>

#include "lq/mesh/quad_mesh.h"

namespace lq {

//! \brief What keep_manifold changed.
struct ManifoldRepair {
  int spikes_removed = 0;          //!< dangling edges (x y x in one face) taken out of faces
  int spiked_hexagons_split = 0;   //!< hexagons left by a spike split into two quads
  int cancelled_face_pairs = 0;    //!< pairs of faces over the same vertices in opposite senses
  int pinched_faces_dropped = 0;   //!< faces that still pass a vertex twice (not a disk)
  int non_manifold_faces_dropped = 0;  //!< faces on an edge with more than two faces or two in
                                       //!< one sense, or off the main fan of a vertex
  //! Mean position of each dropped face (pillows and faces left with fewer than 3 vertices not
  //! included: they cover no area); at most 1000 kept.
  std::vector<Eigen::Vector3d> dropped_face_positions;
  int faces_dropped() const { return pinched_faces_dropped + non_manifold_faces_dropped; }
};

//! \brief Make a polygon mesh an oriented manifold: remove spikes (a hexagon left by one is split
//! into two quads along the diagonal from the spike's base), cancel face/reverse pairs,
//! drop faces that repeat a vertex, then (repeated until none is left) drop every face on a
//! non-manifold or misoriented edge and the faces of every fan but the largest at a vertex whose
//! faces form more than one fan. Vertices no face uses are removed (the others keep their order).
//! \param[in,out] mesh polygon mesh
//! \return what was changed; a manifold mesh without spikes comes back unchanged.
ManifoldRepair keep_manifold(QuadMesh& mesh);

}  // namespace lq
