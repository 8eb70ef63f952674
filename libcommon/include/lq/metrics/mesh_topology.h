#pragma once
//! \file mesh_topology.h
//! \brief Combinatorial quality figures of a polygon mesh: counts, manifoldness, components,
//! boundary loops, Euler characteristic, genus and the valence histogram (DESIGN.md, "What good
//! means"; the checks of paper §6 on the extracted mesh).

#include <map>
#include <vector>

#include "lq/mesh/quad_mesh.h"
#include "lq/mesh/mesh_types.h"

namespace lq {

//! \brief Topology of a polygon mesh given as vertex index lists. Plain figures, no geometry.
struct MeshTopology {
  int vertices = 0;             //!< vertices referenced by at least one face
  int isolated_vertices = 0;    //!< vertices referenced by no face
  int faces = 0;                //!< faces of any size
  int edges = 0;                //!< distinct undirected edges
  int boundary_edges = 0;       //!< edges with one incident face
  int non_manifold_edges = 0;   //!< edges with more than two incident faces
  int misoriented_edges = 0;    //!< edges used twice in the same direction (inconsistent orientation)
  int components = 0;           //!< connected components (through shared vertices)
  int boundary_loops = 0;       //!< connected components of the boundary edges
  int euler = 0;                //!< chi = V - E + F (referenced vertices only)
  int genus = 0;                //!< (2 components - boundary loops - chi) / 2; meaningful only if manifold
  bool manifold = true;         //!< no non-manifold or misoriented edge
  bool closed = true;           //!< no boundary edge
  std::map<int, int> face_sizes;  //!< number of faces per vertex count (4: quads)
  std::map<int, int> valence;     //!< number of vertices per valence (distinct neighbours), all vertices
  int boundary_vertices = 0;      //!< vertices on a boundary edge
  int irregular_vertices = 0;     //!< interior vertices whose valence differs from regular_valence
  int regular_valence = 4;        //!< the valence counted as regular (4 for quad meshes, 6 for triangles)
};

//! \brief Topology of a polygon mesh.
//! \param[in] faces vertex index lists, each of size >= 3, indices in [0, n_vertices).
//! \param[in] n_vertices number of vertices of the mesh (unreferenced ones are counted as isolated).
//! \param[in] regular_valence valence of a regular interior vertex (4 for quads, 6 for triangles).
//! \throw InputError if an index is out of range or a face has fewer than 3 vertices.
MeshTopology mesh_topology(const std::vector<std::vector<int>>& faces, int n_vertices, int regular_valence = 4);

//! \brief Topology of a quad (polygon) mesh; regular valence 4.
MeshTopology mesh_topology(const QuadMesh& mesh);

//! \brief Topology of a triangle mesh; regular valence 6. Deleted elements are ignored.
MeshTopology mesh_topology(const TriMesh& mesh);

}  // namespace lq
