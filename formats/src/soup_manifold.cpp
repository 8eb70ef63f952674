// Manifoldness of the soup's triangles: non-manifold edges (more than two faces) and vertices
// (more than one fan) are refused, or with ReadOptions::repair_non_manifold cut open by vertex
// copies (no face is removed).
#include <unordered_map>
#include <utility>

#include "lq/util/errors.h"
#include "soup_sides.h"

namespace lq::formats::soup {

namespace {

// The non-manifold elements of a mesh, with the first of each for the message.
struct ManifoldDefects {
  std::size_t edges = 0;     // edges with more than two faces
  std::size_t vertices = 0;  // vertices with more than one fan, not on such an edge
  std::size_t first_edge = 0, first_edge_faces = 0;  // sides [first_edge, + first_edge_faces)
  int first_vertex = -1, fan_a = -1, fan_b = -1;      // and file faces of two of its fans
  bool any() const { return edges || vertices; }
};

ManifoldDefects find_defects(const SoupMesh& mesh, const std::vector<Side>& s) {
  const auto& T = mesh.triangles.corners;
  const auto& fsrc = mesh.triangles.face_source;
  const std::size_t nv = mesh.points.size();
  ManifoldDefects d;
  std::vector<char> on_bad_edge(nv, 0);
  for_each_edge(s, [&](std::size_t i, std::size_t j) {
    if (j - i <= 2) return;
    if (d.edges++ == 0) d.first_edge = i, d.first_edge_faces = j - i;
    on_bad_edge[T[s[i].tri][s[i].k]] = on_bad_edge[T[s[i].tri][(s[i].k + 1) % 3]] = 1;
  });
  UnionFind uf = corner_classes(T, s);
  std::vector<int> root(nv, -1);
  std::vector<char> bad(nv, 0);
  for (std::size_t c = 0; c < 3 * T.size(); ++c) {
    const int v = T[c / 3][c % 3], r = uf.find(static_cast<int>(c));
    if (root[v] < 0) root[v] = r;
    if (root[v] == r || bad[v] || on_bad_edge[v]) continue;
    bad[v] = 1;
    if (d.vertices++ == 0) d.first_vertex = v, d.fan_a = fsrc[root[v] / 3], d.fan_b = fsrc[c / 3];
  }
  return d;
}

[[noreturn]] void refuse(const SoupContext& cx, const SoupMesh& mesh, const std::vector<Side>& s,
                         const ManifoldDefects& d) {
  const auto& fsrc = mesh.triangles.face_source;
  if (d.edges) {
    std::string faces;
    for (std::size_t k = d.first_edge; k < d.first_edge + d.first_edge_faces; ++k)
      faces += (k == d.first_edge ? "" : ", ") + std::to_string(fsrc[s[k].tri]);
    throw InputError("non-manifold edge " + edge_name(mesh, s[d.first_edge], true) + " is shared by " +
                     std::to_string(d.first_edge_faces) + " faces (" + faces + "); " +
                     plural(d.edges, "edge has", "edges have") + " more than 2 faces" +
                     (d.vertices ? ", and " + plural(d.vertices, "other vertex is", "other vertices are") +
                                       " non-manifold"
                                 : std::string()) +
                     " (repair_non_manifold cuts them open)");
  }
  throw InputError("non-manifold " + cx.vertex(mesh.vertex_source[d.first_vertex]) +
                   ": its faces form more than one fan (e.g. faces " + std::to_string(d.fan_a) + " and " +
                   std::to_string(d.fan_b) + " touch only at the vertex); " +
                   plural(d.vertices, "vertex is", "vertices are") +
                   " non-manifold (repair_non_manifold splits them)");
}

// A copy of vertex v for a corner that leaves it; returns the copy's number.
int copy_vertex(SoupMesh& mesh, int v) {
  mesh.points.push_back(mesh.points[v]);
  mesh.vertex_source.push_back(mesh.vertex_source[v]);
  return static_cast<int>(mesh.points.size()) - 1;
}

// Split every vertex into one copy per corner class; returns the number of copies added.
std::size_t split_vertices(SoupMesh& mesh) {
  auto& T = mesh.triangles.corners;
  const auto s = sorted_sides(T, mesh.points.size());
  UnionFind uf = corner_classes(T, s);
  std::vector<int> owner(mesh.points.size(), -1);  // the class that keeps the original vertex
  std::unordered_map<int, int> copy_of_class;      // other classes -> new vertex
  std::size_t added = 0;
  for (std::size_t c = 0; c < 3 * T.size(); ++c) {
    int& v = T[c / 3][c % 3];
    const int root = uf.find(static_cast<int>(c));
    if (owner[v] < 0) owner[v] = root;
    if (owner[v] == root) continue;
    auto [it, fresh] = copy_of_class.try_emplace(root, static_cast<int>(mesh.points.size()));
    if (fresh) {
      copy_vertex(mesh, v);
      owner.push_back(root);
      ++added;
    }
    v = it->second;
  }
  return added;
}

// Edges whose faces are still joined at both ends after the split: the faces after the first
// two get their own copies of their vertices. Returns the number of copies added.
std::size_t detach_extra_faces(SoupMesh& mesh) {
  auto& T = mesh.triangles.corners;
  const auto s = sorted_sides(T, mesh.points.size());
  std::vector<char> detach(T.size(), 0);
  for_each_edge(s, [&](std::size_t i, std::size_t j) {
    for (std::size_t k = i + 2; k < j; ++k) detach[s[k].tri] = 1;
  });
  std::size_t added = 0;
  for (std::size_t t = 0; t < T.size(); ++t)
    if (detach[t])
      for (int& v : T[t]) {
        v = copy_vertex(mesh, v);
        ++added;
      }
  return added;
}

}  // namespace

std::string edge_name(const SoupMesh& mesh, const Side& side, bool sorted) {
  const Tri& t = mesh.triangles.corners[side.tri];
  int a = mesh.vertex_source[t[side.k]], b = mesh.vertex_source[t[(side.k + 1) % 3]];
  if (sorted && a > b) std::swap(a, b);
  return "(" + std::to_string(a) + ", " + std::to_string(b) + ")";
}

std::vector<Side> make_manifold(SoupContext& cx, SoupMesh& mesh, const ReadOptions& options) {
  std::vector<Side> s = sorted_sides(mesh.triangles.corners, mesh.points.size());
  const ManifoldDefects found = find_defects(mesh, s);
  if (!found.any()) return s;
  if (!options.repair_non_manifold) refuse(cx, mesh, s, found);
  ReadReport& rep = cx.report;
  rep.non_manifold_edges = found.edges;
  rep.non_manifold_vertices = found.vertices;
  std::size_t added = split_vertices(mesh);
  added += detach_extra_faces(mesh);
  added += split_vertices(mesh);  // detaching may have broken fans apart
  rep.vertices_added_by_repair = added;
  s = sorted_sides(mesh.triangles.corners, mesh.points.size());
  const ManifoldDefects left = find_defects(mesh, s);
  if (left.any()) refuse(cx, mesh, s, left);  // the repair must leave none; name the element if not
  cx.warn("non-manifold input cut open: " + plural(rep.non_manifold_edges, "edge", "edges") +
          " with more than 2 faces, " + plural(rep.non_manifold_vertices, "vertex", "vertices") +
          " with several fans; " + plural(added, "vertex copy", "vertex copies") + " added, no face removed");
  return s;
}

}  // namespace lq::formats::soup
