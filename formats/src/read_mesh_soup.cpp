// mesh_from_polygon_soup(): the input policy of read_mesh.h, step by step on the soup (no
// OpenMesh connectivity until everything is known to be an oriented 2-manifold, because
// OpenMesh's add_face refuses or drops faces that violate it). The steps are in soup_*.cpp.
#include <OpenMesh/Core/System/omstream.hh>

#include "lq/formats/read_mesh.h"
#include "lq/mesh/mesh_from_soup.h"
#include "soup_sides.h"

namespace lq::formats {

namespace soup {

void SoupContext::warn(const std::string& s) {
  report.warnings.push_back(s);
  if (sink) sink(s);
}

std::string SoupContext::vertex(std::size_t v) const {
  std::string s = "vertex " + std::to_string(v);
  if (soup.point_lines.size() == soup.points.size()) s += " (line " + std::to_string(soup.point_lines[v]) + ")";
  return s;
}

std::string SoupContext::face(std::size_t f) const {
  std::string s = "face " + std::to_string(f);
  if (soup.face_lines.size() == soup.n_faces()) s += " (line " + std::to_string(soup.face_lines[f]) + ")";
  return s;
}

namespace {

ReadReport file_report(const PolygonSoup& soup) {
  ReadReport rep;
  rep.format = soup.format;
  rep.single_precision = soup.single_precision;
  rep.file_vertices = soup.points.size();
  rep.file_faces = soup.n_faces();
  return rep;
}

// The halfedge mesh of a validated soup. Returned as a prvalue and so built in place: OpenMesh
// meshes have no move operations, so an assignment would copy.
InputMesh build_input_mesh(SoupMesh&& soup_mesh, ReadReport&& rep) {
  const auto& V = soup_mesh.points;
  const auto& T = soup_mesh.triangles.corners;
  Eigen::MatrixX3d VV(V.size(), 3);
  for (std::size_t v = 0; v < V.size(); ++v) VV.row(v) = V[v].transpose();
  Eigen::MatrixX3i FF(T.size(), 3);
  for (std::size_t t = 0; t < T.size(); ++t) FF.row(t) << T[t][0], T[t][1], T[t][2];
  // OpenMesh prints to omerr when add_face fails; mesh_from_soup throws a message of its own then.
  struct Quiet {
    bool was = omerr().is_enabled();
    Quiet() { omerr().disable(); }
    ~Quiet() {
      if (was) omerr().enable();
    }
  } quiet;
  return InputMesh{mesh_from_soup(VV, FF), std::move(soup_mesh.vertex_source),
                   std::move(soup_mesh.triangles.face_source), std::move(rep)};
}

// Boundary loops and edges and the Euler characteristic of the built mesh.
void add_topology_figures(const TriMesh& m, ReadReport& r) {
  std::vector<char> seen(m.n_halfedges(), 0);
  for (auto h : m.halfedges()) {
    if (!m.is_boundary(h) || seen[h.idx()]) continue;
    ++r.boundary_loops;
    for (auto g = h; !seen[g.idx()]; g = m.next_halfedge_handle(g)) {
      seen[g.idx()] = 1;
      ++r.boundary_edges;
    }
  }
  r.euler_characteristic =
      static_cast<int>(m.n_vertices()) - static_cast<int>(m.n_edges()) + static_cast<int>(m.n_faces());
}

}  // namespace
}  // namespace soup

InputMesh mesh_from_polygon_soup(const PolygonSoup& soup, const ReadOptions& options, const WarningSink& sink) {
  using namespace soup;
  ReadReport rep = file_report(soup);
  SoupContext cx{soup, rep, sink};
  for (const auto& n : soup.notes) cx.warn(n);

  check_has_faces(soup);
  check_index_range(cx);
  const std::vector<char> keep = faces_with_distinct_corners(cx);
  check_used_points_finite(cx, keep);
  Triangles tris = triangulate(cx, keep);
  const std::vector<int> canonical = canonical_vertices(cx, tris, options);
  merge_vertices(cx, canonical, tris);
  SoupMesh mesh = compact_vertices(cx, canonical, std::move(tris));
  check_coordinate_resolution(cx, mesh.points);
  count_zero_area_faces(cx, mesh);
  const std::vector<Side> sides = make_manifold(cx, mesh, options);
  orient_components(cx, mesh, sides, options);

  InputMesh out = build_input_mesh(std::move(mesh), std::move(rep));
  add_topology_figures(out.mesh, out.report);
  return out;
}

}  // namespace lq::formats
