#pragma once
// Private to formats/src/soup_*.cpp and read_mesh_soup.cpp: the steps of
// mesh_from_polygon_soup(), in the order it runs them, and the state they hand on. Each step
// applies one row of the input policy of read_mesh.h: it throws InputError, or changes the
// triangles and says so through SoupContext::warn.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lq/formats/read_mesh.h"

namespace lq::formats::soup {

using Tri = std::array<int, 3>;

//! "1 face", "2 faces".
std::string plural(std::size_t n, const char* one, const char* many);
//! A coordinate for a message (9 significant digits).
std::string fmt(double x);

//! What every step may read and report to: the soup, the report being filled, the warning sink.
struct SoupContext {
  const PolygonSoup& soup;
  ReadReport& report;
  const WarningSink& sink;

  void warn(const std::string& s);
  //! "vertex 3 (line 5)": a file vertex for messages, with its line when the format has lines.
  std::string vertex(std::size_t v) const;
  //! "face 2 (line 9)": a file face (polygon) for messages.
  std::string face(std::size_t f) const;
};

//! Triangles over some vertex numbering, each with the file polygon it came from.
struct Triangles {
  std::vector<Tri> corners;
  std::vector<int> face_source;  //!< file face of each triangle, non-decreasing
  bool empty() const { return corners.empty(); }
};

//! Triangles over their own vertices: the mesh to be built, before connectivity.
struct SoupMesh {
  Triangles triangles;                  //!< corners index points
  std::vector<Eigen::Vector3d> points;  //!< used vertices only
  std::vector<int> vertex_source;       //!< file vertex of each point
};

// ---- checks on the file's numbers (soup_checks.cpp)
void check_has_faces(const PolygonSoup& soup);
void check_index_range(const SoupContext& cx);
//! keep[f] = 0 for the faces with fewer than 3 or repeated indices (removed, warning).
std::vector<char> faces_with_distinct_corners(SoupContext& cx);
//! Throws if a vertex of a kept face has a non-finite coordinate.
void check_used_points_finite(const SoupContext& cx, const std::vector<char>& keep);
//! Magnitude against extent: throws when squared lengths overflow or the mesh is unresolved.
void check_coordinate_resolution(SoupContext& cx, const std::vector<Eigen::Vector3d>& points);
//! Counts (and warns about) the zero-area triangles with three distinct vertices; they stay.
void count_zero_area_faces(SoupContext& cx, const SoupMesh& mesh);

// ---- triangles (soup_triangulate.cpp)
//! The kept faces as triangles over the file's vertices (polygons ear-clipped, else fanned).
Triangles triangulate(SoupContext& cx, const std::vector<char>& keep);

// ---- vertices (soup_vertices.cpp)
//! canonical[v]: the file vertex v is merged into (itself if none), by ReadOptions.
std::vector<int> canonical_vertices(SoupContext& cx, const Triangles& tris, const ReadOptions& options);
//! Renumbers tris by canonical, removing the triangles that become degenerate (warning).
void merge_vertices(SoupContext& cx, const std::vector<int>& canonical, Triangles& tris);
//! The used vertices in file order, the others dropped (warning).
SoupMesh compact_vertices(SoupContext& cx, const std::vector<int>& canonical, Triangles tris);

// ---- connectivity (soup_manifold.cpp, soup_orientation.cpp)
struct Side;
//! Refuses, or with ReadOptions::repair_non_manifold cuts open, non-manifold edges and vertices.
//! Returns the sides of the final triangles grouped by edge (sorted_sides()).
std::vector<Side> make_manifold(SoupContext& cx, SoupMesh& mesh, const ReadOptions& options);
//! Orients every component consistently (or refuses, by ReadOptions::reorient).
void orient_components(SoupContext& cx, SoupMesh& mesh, const std::vector<Side>& sides,
                       const ReadOptions& options);
//! "(a, b)": an edge by its file vertex numbers, in the direction `side` runs it (sorted if
//! undirected).
std::string edge_name(const SoupMesh& mesh, const Side& side, bool sorted);

}  // namespace lq::formats::soup
