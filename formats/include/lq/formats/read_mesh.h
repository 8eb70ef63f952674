#pragma once
//! \file read_mesh.h
//! \brief Reading and validating input triangle meshes (OBJ, PLY ascii/binary, OFF, STL
//! ascii/binary) into a lq::TriMesh, with a report of everything that was changed.
//!
//! Reading has two steps, both public so that the policy can be tested without files:
//! read_polygon_soup() parses a file into points and index lists (no connectivity), and
//! mesh_from_polygon_soup() validates the soup and builds the halfedge mesh. read_mesh() does
//! both.
//!
//! Why our own parsers and not OpenMesh's readers (OpenMesh 9.0 read through a soup-only
//! BaseImporter): its OBJ, OFF, PLY and STL readers hand every point over as float (PLY goes
//! through set_point(Vec3f) even for `double` properties), so doubles lose digits silently; its
//! OBJ reader skips a `v` line it cannot parse (`v 0 nan 0`), which shifts every later vertex
//! index, drops repeated indices inside a face and ignores faces it cannot parse; its OFF reader
//! accepts a file with a wrong magic line and returns uninitialised indices; every reader prints
//! to std::cerr. The parsers here are small, exact (doubles via std::from_chars), bounds-checked
//! and name the line or byte offset of the first problem. OpenMesh's writers are used by the
//! tests as an independent implementation to round-trip against.
//!
//! ## Input policy (normative; formats/README.md copies it)
//! Element numbers in messages are 0-based ("face 2"), with the line number for text formats;
//! an out-of-range index is quoted as written in the file (OBJ counts from 1).
//! | situation | what happens |
//! |---|---|
//! | missing / unreadable file | IoError(Read) with strerror (exit 3) |
//! | unknown extension | the content is sniffed (ply magic, OFF header, STL, OBJ keywords); if none fits: InputError |
//! | syntax error, wrong magic, truncated data | InputError naming the line (text) or the element and byte counts (binary); "truncated: ..." for short files |
//! | unknown OBJ keywords, OBJ `l`/`p`/curve elements, bytes after the binary data | ignored, warning with count and first line |
//! | OBJ texture/normal references (`f 1/2/3`), colours, PLY properties and elements other than vertex x/y/z and face vertex_indices | ignored silently |
//! | PLY `tristrips`, binary OFF, 4-D OFF | InputError (not supported) |
//! | no vertices, or vertices but no faces | InputError ("empty", "no faces") |
//! | a face index out of range | InputError naming the first face and the number of such faces |
//! | face with fewer than 3 indices, or a repeated index (`f 1 2 2`) | removed, warning with count and first face |
//! | polygon with more than 3 vertices | ear-clipped in the plane of its Newell normal (fan if that fails), warning with counts; each triangle keeps its polygon's number in face_source |
//! | NaN / inf coordinate of a used vertex | InputError naming the first vertex and the count |
//! | vertices used by no face (also non-finite ones) | dropped, warning; the remaining ones keep their file order, vertex_source maps back |
//! | duplicate vertices (bit-identical positions, distinct indices) | kept unconnected by default (a scan's topology is what it is), warning with count; merged when ReadOptions::merge_duplicate_vertices (faces that become degenerate are then removed) |
//! | coincident vertices on one triangle (two corners of a zero-area triangle at bit-identical positions) | merged by default (ReadOptions::merge_coincident_on_zero_area_faces), warning with count; the triangles that become degenerate are removed |
//! | STL | has no shared vertices: corners are identified by bit-identical positions (always; no epsilon) |
//! | zero-area face with 3 distinct vertices (twice its area <= 4 eps * longest edge²) | kept, warning with count and first face: later stages must tolerate it |
//! | several connected components, boundaries | kept; counted in the report (components, boundary loops and edges) |
//! | non-manifold edge (more than 2 faces) or vertex (more than one fan of faces) | InputError naming the first edge (vertex pair) / vertex and the counts; with ReadOptions::repair_non_manifold the mesh is cut instead: vertices are split into one copy per fan, a face on an edge that still has more than 2 faces gets its own copies of its vertices (warning, counts). No face is ever dropped. |
//! | inconsistent orientation (two faces run an edge in the same direction) | by default (ReadOptions::reorient) each component is re-oriented by breadth-first search, keeping the orientation of the majority of its faces (warning with counts and the first edge); with reorient = false: InputError naming the first edge and the count. A non-orientable component is always refused. |
//! | coordinates > 1e150 in magnitude | InputError (squared lengths would overflow) |
//! | tiny extent relative to magnitude | read exactly as written (doubles); warning when fewer than 9 significant digits of the coordinates resolve the mesh extent; InputError when fewer than 6 do (bbox diagonal < 1e6 * eps * max magnitude) |
//! | single-precision data (STL, float PLY) | kept as written (exactly representable as double); ReadReport::single_precision says so |

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lq/mesh/mesh_types.h"
#include "lq/util/progress.h"

namespace lq::formats {

//! \brief A mesh as stored in a file: points and polygons, no connectivity.
struct PolygonSoup {
  std::vector<Eigen::Vector3d> points;  //!< #V positions, model units, as written
  //! Polygon f has the indices face_indices[face_offsets[f] .. face_offsets[f+1]), 0-based
  //! (not yet range-checked). face_offsets has #F+1 entries.
  std::vector<std::int64_t> face_indices;
  std::vector<std::size_t> face_offsets{0};
  //! Source line of each point / face (1-based) for text formats; empty for binary ones.
  std::vector<std::uint32_t> point_lines, face_lines;
  int index_base = 0;             //!< 1 for OBJ: how the file numbers vertices, for messages
  std::string format;             //!< e.g. "OBJ", "PLY binary_little_endian", "STL binary"
  bool single_precision = false;  //!< coordinates were stored as float32
  std::vector<std::string> notes; //!< parser warnings (e.g. ignored OBJ keywords)

  std::size_t n_faces() const { return face_offsets.size() - 1; }
  //! \brief Append a polygon (indices 0-based) with its source line (0 if none).
  void add_face(const std::int64_t* idx, std::size_t n, std::uint32_t line = 0);
};

//! \brief What read_mesh() may change. Defaults are the documented policy above.
struct ReadOptions {
  //! Re-orient inconsistently oriented components (warning) instead of refusing. Default on:
  //! real scans have a few flipped faces (lionstatue_scan.obj: 4 edges).
  bool reorient = true;
  //! Merge vertices with bit-identical positions before building connectivity. Default off.
  bool merge_duplicate_vertices = false;
  //! Merge the vertices with bit-identical positions that are corners of one triangle (which
  //! then has zero area): the file numbered one point twice. Default on: such vertices would
  //! have no area around them, and the triangles between them are removed.
  bool merge_coincident_on_zero_area_faces = true;
  //! Cut non-manifold edges and split non-manifold vertices instead of refusing. Default off.
  bool repair_non_manifold = false;
};

//! \brief What was read and what was changed. Counts refer to the file unless said otherwise.
struct ReadReport {
  std::string format;              //!< the soup's format
  bool single_precision = false;   //!< coordinates were float32 in the file
  std::size_t file_vertices = 0;   //!< vertices (STL: distinct corner positions) in the file
  std::size_t file_faces = 0;      //!< faces (polygons) in the file
  std::size_t polygons_triangulated = 0;      //!< faces with more than 3 vertices
  std::size_t triangles_from_polygons = 0;    //!< triangles they became
  std::size_t fan_triangulated = 0;           //!< polygons where ear clipping failed
  std::size_t faces_removed_degenerate = 0;   //!< fewer than 3 or repeated indices
  std::size_t unreferenced_vertices_dropped = 0;
  std::size_t duplicate_vertices = 0;         //!< used vertices whose position an earlier one has
  std::size_t duplicate_vertices_merged = 0;  //!< of those, merged (merge_duplicate_vertices)
  std::size_t coincident_vertices_merged = 0; //!< of those, merged as corners of one zero-area triangle
  std::size_t zero_area_faces = 0;            //!< kept
  std::size_t non_manifold_edges = 0;         //!< found (only non-zero with repair on)
  std::size_t non_manifold_vertices = 0;      //!< found (only non-zero with repair on)
  std::size_t vertices_added_by_repair = 0;   //!< copies made by repair_non_manifold
  std::size_t inconsistent_edges = 0;         //!< found before re-orienting
  std::size_t faces_reoriented = 0;
  std::size_t components = 0;                 //!< connected components of the final mesh
  std::size_t boundary_loops = 0;
  std::size_t boundary_edges = 0;
  int euler_characteristic = 0;               //!< V - E + F of the final mesh
  std::vector<std::string> warnings;          //!< every warning, as also sent to the sink
};

//! \brief A validated input mesh and where its elements came from.
struct InputMesh {
  TriMesh mesh;  //!< triangle mesh, 2-manifold, consistently oriented, all vertices used
  //! vertex_source[v] = the file's vertex number (0-based; STL: the corner position's order of
  //! first appearance) of mesh vertex v. Increasing unless repair_non_manifold made copies.
  std::vector<int> vertex_source;
  //! face_source[f] = the file's face (polygon) number of mesh face f; non-decreasing.
  std::vector<int> face_source;
  ReadReport report;
};

//! \brief Parse a mesh file into a polygon soup, without validating its topology.
//! \param[in] path file name; the format comes from the extension (.obj .ply .off .stl, any
//!   case), else from the content.
//! \throw IoError(Read, path) if the file cannot be opened or read (message has strerror).
//! \throw InputError on unknown format, syntax errors, wrong magic, truncated data.
PolygonSoup read_polygon_soup(const std::string& path);

//! \brief Validate a soup by the policy of this header and build the halfedge mesh.
//! \param[in] soup as read_polygon_soup() returns it.
//! \param[in] options what may be changed.
//! \param[in] warn receives each warning (may be empty); they are also in report.warnings.
//! \throw InputError as the policy says, naming the first offending element and the count.
InputMesh mesh_from_polygon_soup(const PolygonSoup& soup, const ReadOptions& options = {},
                                 const WarningSink& warn = {});

//! \brief Read, validate and build an input mesh: read_polygon_soup() then
//! mesh_from_polygon_soup(). The input of lq-normals (paper §3 works on this mesh unchanged).
//! \throw IoError, InputError as those two do. Messages do not repeat the path: the tool
//!   prefixes "<tool>: error: <file>: ".
InputMesh read_mesh(const std::string& path, const ReadOptions& options = {},
                    const WarningSink& warn = {});

}  // namespace lq::formats
