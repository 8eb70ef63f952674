#pragma once
//! \file split_even_faces.h
//! \brief Splitting the even faces that a branch point of the map leaves into quads (step 7 of
//! extract_quads.h, after the valence-2 dissolving).
//!
//! A map can be free of flipped triangles and still not be locally injective: at a branch point
//! the (u,v) 1-ring of a vertex winds around it twice (its corner angles sum to 720 degrees). The
//! grid cell around such a point is met twice, and the extraction closes it as one face of 8
//! corners (a face of index -1). Next to a -1/4 cone this is common in least-squares maps: the
//! cone's own corners sum to 90 degrees (a +3/4 point, a spike that keep_manifold takes out) and
//! the branch point beside it carries the rest. The 8-gon is an honest picture of the map, but it
//! is a disk whose corners are all grid points, so chords between them split it into quads
//! without moving a vertex: the index of the face goes to the valences of the chords' ends.
//! A face of 2k corners becomes k - 1 quads; the chords are chosen to keep every quad convex
//! where possible, then to be short.

#include "lq/mesh/quad_mesh.h"

namespace lq {

//! \brief Split every face with an even number of corners from 6 to max_corners into quads by
//! chords between its corners. A chord never duplicates an edge of the mesh (nor a chord of
//! another split), so the mesh stays manifold; a face that repeats a vertex, or that no chord set
//! can split that way, is left alone. Among the splits, the one with the fewest non-convex quad
//! corners (measured against the face's mean normal) wins, then the one with the least sum of
//! squared chord lengths.
//! \param[in,out] mesh polygon mesh; vertices are unchanged, split faces are replaced by quads
//!   (the first in the face's place, the others appended), all with the face's orientation.
//! \param[in] max_corners largest face split (faces of 4w corners surround a point around which
//!   the map winds w times; larger faces are broken regions of the map, not a branch point).
//! \return the number of faces split.
int split_even_faces(QuadMesh& mesh, int max_corners = 12);

}  // namespace lq
