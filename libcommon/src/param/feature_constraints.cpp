#include "lq/param/feature_constraints.h"

#include <algorithm>
#include <set>

#include "lq/param/cut_graph.h"
#include "lq/param/cut_mesh.h"
#include "lq/param/projected_cross.h"
#include "lq/param/seamless_constraints.h"
#include "lq/solver/constraint_elimination.h"
#include "lq/util/errors.h"

namespace lq {
namespace {

// The mesh edge between vertices a and b of a given feature pair.
int feature_edge_index(const TriMesh& mesh, int a, int b) {
  const int n = int(mesh.n_vertices());
  HalfedgeHandle h;
  if (a >= 0 && b >= 0 && a < n && b < n) h = mesh.find_halfedge(VertexHandle(a), VertexHandle(b));
  if (!h.is_valid())
    throw InputError("feature edge (" + std::to_string(a) + "," + std::to_string(b) + ") is not an edge of the mesh");
  return mesh.edge_handle(h).idx();
}

}  // namespace

std::vector<DroppedFeatureEdge> feature_chains_at_folds(const TriMesh& mesh,
                                                        const std::vector<std::pair<int, int>>& feature_edges,
                                                        const std::vector<char>& folded) {
  std::vector<char> is_feature(mesh.n_edges(), 0);
  std::vector<std::pair<int, int>> pair_of(mesh.n_edges(), {-1, -1});
  for (const auto& [a, b] : feature_edges) {
    const int e = feature_edge_index(mesh, a, b);
    is_feature[e] = 1;
    pair_of[e] = {a, b};
  }
  std::vector<int> folds_at(mesh.n_vertices(), 0);
  for (auto f : mesh.faces())
    if (folded[f.idx()])
      for (auto v : mesh.fv_range(f)) ++folds_at[v.idx()];
  auto degree = [&](VertexHandle v) {
    int d = 0;
    for (auto h : mesh.voh_range(v)) d += is_feature[mesh.edge_handle(h).idx()];
    return d;
  };
  // Chains: maximal runs of feature edges through vertices where exactly two of them meet.
  struct Chain {
    std::vector<int> edges;
    int folds = 0;  // folded faces at its vertices (a face at two of them counts twice)
  };
  std::vector<Chain> chains;
  std::vector<char> seen(mesh.n_edges(), 0);
  for (auto e : mesh.edges()) {
    if (!is_feature[e.idx()] || seen[e.idx()]) continue;
    std::vector<int> chain{e.idx()}, stack{e.idx()};
    seen[e.idx()] = 1;
    while (!stack.empty()) {
      const EdgeHandle c(stack.back());
      stack.pop_back();
      for (int s = 0; s < 2; ++s) {
        const VertexHandle v = mesh.to_vertex_handle(mesh.halfedge_handle(c, s));
        if (degree(v) != 2) continue;
        for (auto h : mesh.voh_range(v)) {
          const int o = mesh.edge_handle(h).idx();
          if (is_feature[o] && !seen[o]) { seen[o] = 1; chain.push_back(o); stack.push_back(o); }
        }
      }
    }
    std::set<int> vertices;
    for (int c : chain)
      for (int s = 0; s < 2; ++s) vertices.insert(mesh.to_vertex_handle(mesh.halfedge_handle(EdgeHandle(c), s)).idx());
    int folds = 0;
    for (int v : vertices) folds += folds_at[v];
    if (folds > 0) chains.push_back({std::move(chain), folds});
  }
  std::stable_sort(chains.begin(), chains.end(), [](const Chain& a, const Chain& b) {
    return a.folds != b.folds ? a.folds > b.folds : a.edges.size() > b.edges.size();
  });
  std::vector<DroppedFeatureEdge> out;
  for (size_t k = 0; k < chains.size(); ++k)
    for (int c : chains[k].edges)
      out.push_back({pair_of[c].first, pair_of[c].second,
                     "its feature chain (" + std::to_string(chains[k].edges.size()) +
                         " edges) runs through faces the rounded map folds",
                     int(k), chains[k].folds});
  return out;
}

std::vector<DroppedFeatureEdge> conflicting_feature_edges(const TriMesh& mesh, const CrossField& field,
                                                          const std::vector<std::pair<int, int>>& feature_edges,
                                                          double min_cosine, bool align_boundary) {
  std::vector<DroppedFeatureEdge> dropped;
  if (feature_edges.empty()) return dropped;
  std::vector<char> singular(mesh.n_vertices(), 0);
  for (const Singularity& s : field.singularities) singular[s.vertex] = s.quarters != 0 ? 1 : 0;
  std::vector<int> edges;  // mesh edge of each given pair
  for (const auto& [a, b] : feature_edges) {
    edges.push_back(feature_edge_index(mesh, a, b));
  }
  const CutGraph graph = cut_graph(mesh, singular, field.period_jump);
  const CutMesh cut = cut_mesh(mesh, graph.cut);
  const ProjectedCross cross = project_cross(mesh, field, graph.face_rotation, min_cosine);
  std::set<int> off;  // mesh edges dropped so far
  for (int round = 0; round < 10; ++round) {
    std::vector<int> kept;
    for (int e : edges)
      if (!off.count(e)) kept.push_back(e);
    const SeamlessConstraints sc = seamless_constraints(mesh, graph, cut, cross, singular, kept, align_boundary);
    std::vector<char> is_integer(sc.n_variables, 0);
    for (int i : sc.integer_variables) is_integer[i] = 1;
    std::vector<int> rejected;
    eliminate_constraints(sc.C, sc.d, is_integer, &rejected);
    bool new_drop = false;
    for (int r : rejected) {
      const int e = sc.row_feature_edge[r];
      if (e < 0 || off.count(e)) continue;  // a seam or boundary row: not a feature's to drop
      off.insert(e);
      new_drop = true;
      const auto h = mesh.halfedge_handle(EdgeHandle(e), 0);
      dropped.push_back({mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx(),
                         "its iso-line row " + std::to_string(r) +
                             " contradicts the seams' integer translations and the earlier iso-lines"});
    }
    if (!new_drop) break;
  }
  return dropped;
}

}  // namespace lq
