#include "lq/metrics/mesh_topology.h"

#include <algorithm>
#include <numeric>
#include <string>
#include <unordered_map>

#include "lq/util/errors.h"
#include "lq/util/union_find.h"

namespace lq {
namespace {


}  // namespace

MeshTopology mesh_topology(const std::vector<std::vector<int>>& faces, int n_vertices, int regular_valence) {
  MeshTopology t;
  t.regular_valence = regular_valence;
  t.faces = int(faces.size());
  // Undirected edge -> (uses, uses a->b with a<b, uses b->a).
  struct Use {
    int total = 0, forward = 0, backward = 0;
  };
  std::unordered_map<long long, Use> edges;
  edges.reserve(faces.size() * 4);
  std::vector<char> referenced(std::max(0, n_vertices), 0);
  UnionFind comp(std::size_t(std::max(0, n_vertices)));
  for (size_t fi = 0; fi < faces.size(); ++fi) {
    const auto& f = faces[fi];
    if (f.size() < 3) throw InputError("face " + std::to_string(fi) + " has fewer than 3 vertices");
    for (size_t i = 0; i < f.size(); ++i) {
      const int a = f[i], b = f[(i + 1) % f.size()];
      if (a < 0 || a >= n_vertices || b < 0 || b >= n_vertices)
        throw InputError("face " + std::to_string(fi) + " has a vertex index out of range");
      referenced[a] = 1;
      comp.unite(a, b);
      const long long key = (long long)std::min(a, b) * n_vertices + std::max(a, b);
      Use& u = edges[key];
      ++u.total;
      ++(a < b ? u.forward : u.backward);
    }
  }
  t.edges = int(edges.size());
  std::vector<int> valence(std::max(0, n_vertices), 0);
  std::vector<char> on_boundary(std::max(0, n_vertices), 0);
  UnionFind bnd(std::max(0, n_vertices));
  for (const auto& [key, u] : edges) {
    const int a = int(key / n_vertices), b = int(key % n_vertices);
    ++valence[a];
    ++valence[b];
    if (u.total == 1) {
      ++t.boundary_edges;
      on_boundary[a] = on_boundary[b] = 1;
      bnd.unite(a, b);
    }
    if (u.total > 2) ++t.non_manifold_edges;
    if (u.forward > 1 || u.backward > 1) ++t.misoriented_edges;
  }
  std::vector<char> comp_root(std::max(0, n_vertices), 0), loop_root(std::max(0, n_vertices), 0);
  for (int v = 0; v < n_vertices; ++v) {
    if (!referenced[v]) {
      ++t.isolated_vertices;
      continue;
    }
    ++t.vertices;
    ++t.valence[valence[v]];
    const int r = comp.find(v);
    if (!comp_root[r]) comp_root[r] = 1, ++t.components;
    if (on_boundary[v]) {
      ++t.boundary_vertices;
      const int b = bnd.find(v);
      if (!loop_root[b]) loop_root[b] = 1, ++t.boundary_loops;
    } else if (valence[v] != regular_valence) {
      ++t.irregular_vertices;
    }
  }
  for (const auto& f : faces) ++t.face_sizes[int(f.size())];
  t.euler = t.vertices - t.edges + t.faces;
  t.genus = (2 * t.components - t.boundary_loops - t.euler) / 2;
  t.manifold = t.non_manifold_edges == 0 && t.misoriented_edges == 0;
  t.closed = t.boundary_edges == 0;
  return t;
}

MeshTopology mesh_topology(const QuadMesh& mesh) { return mesh_topology(mesh.faces, int(mesh.vertices.rows()), 4); }

MeshTopology mesh_topology(const TriMesh& mesh) {
  std::vector<std::vector<int>> faces;
  faces.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    if (mesh.status(f).deleted()) continue;
    std::vector<int> ids;
    for (auto v : mesh.fv_range(f)) ids.push_back(v.idx());
    faces.push_back(std::move(ids));
  }
  return mesh_topology(faces, int(mesh.n_vertices()), 6);
}

}  // namespace lq
