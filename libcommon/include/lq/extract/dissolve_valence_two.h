#pragma once
//! \file dissolve_valence_two.h
//! \brief Removing interior valence-2 vertices from an extracted polygon mesh (step 6 of
//! extract_quads.h), and counting the valences that mark a broken extraction.
//!
//! An interior vertex with two edges lies between two faces that share both of its edges (a
//! quad "folded" around it; e.g. where two cones of opposite index met on one grid point). It
//! carries no geometry a quad mesh needs: dropping it and merging the two faces along the path
//! through it gives one face of n1 + n2 - 4 vertices, so two quads become one quad.

#include "lq/mesh/quad_mesh.h"

namespace lq {

//! \brief Interior vertex counts of the valences that a clean quad mesh avoids.
struct ValenceCounts {
  int two = 0;          //!< interior vertices with 2 distinct neighbours
  int six_or_more = 0;  //!< interior vertices with 6 or more distinct neighbours
};

//! \brief Count interior vertices by valence. A vertex is interior when every edge at it has two
//! faces; valence is the number of distinct neighbours.
ValenceCounts interior_valence_counts(const QuadMesh& mesh);

//! \brief Dissolve every interior valence-2 vertex by merging its two faces (repeated while new
//! ones appear). A vertex is left alone when the merged face would repeat a vertex or have fewer
//! than 3, or the two faces are oriented inconsistently.
//! \param[in,out] mesh polygon mesh; dissolved vertices are removed and the others renumbered
//!   (their order is kept).
//! \return the number of vertices dissolved.
int dissolve_valence_two(QuadMesh& mesh);

}  // namespace lq
