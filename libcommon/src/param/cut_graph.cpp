#include "lq/param/cut_graph.h"

#include <deque>
#include <string>

#include "lq/util/errors.h"

namespace lq {
namespace {

int mod4(int x) { return ((x % 4) + 4) % 4; }

}  // namespace

std::vector<int> vertex_holonomy(const TriMesh& mesh, const std::vector<int>& period_jump) {
  if (period_jump.size() != mesh.n_edges())
    throw InputError("vertex_holonomy: " + std::to_string(period_jump.size()) +
                     " period jumps for a mesh of " + std::to_string(mesh.n_edges()) + " edges");
  std::vector<int> hol(mesh.n_vertices(), 0);
  for (auto v : mesh.vertices()) {
    if (mesh.is_boundary(v) || mesh.is_isolated(v)) continue;
    // Outgoing halfedges h_k, h_{k+1} = opposite(prev(h_k)) turn counter-clockwise around v;
    // stepping from face(h_k) to face(h_{k+1}) crosses edge(prev(h_k)).
    const HalfedgeHandle h0 = mesh.halfedge_handle(v);
    HalfedgeHandle h = h0;
    int sum = 0;
    do {
      const HalfedgeHandle crossed = mesh.prev_halfedge_handle(h);
      const EdgeHandle e = mesh.edge_handle(crossed);
      // crossed lies in face(h): if it is halfedge 0 of e, face(h) is the left face of e.
      sum += (mesh.halfedge_handle(e, 0) == crossed) ? period_jump[e.idx()] : -period_jump[e.idx()];
      h = mesh.opposite_halfedge_handle(crossed);
    } while (h != h0);
    hol[v.idx()] = mod4(sum);
  }
  return hol;
}

namespace {

void check_holonomy(const TriMesh& mesh, const std::vector<char>& singular, const std::vector<int>& period_jump) {
  if (singular.size() != mesh.n_vertices())
    throw InputError("cut_graph: " + std::to_string(singular.size()) +
                     " singularity flags for a mesh of " + std::to_string(mesh.n_vertices()) + " vertices");
  const std::vector<int> hol = vertex_holonomy(mesh, period_jump);
  for (auto v : mesh.vertices())
    if (hol[v.idx()] != 0 && !singular[v.idx()])
      throw InputError("cross field: vertex " + std::to_string(v.idx()) +
                       " has a nonzero period-jump holonomy (" + std::to_string(hol[v.idx()]) +
                       " quarter turns) but is not listed as a singularity: the singularities do "
                       "not belong to these period jumps");
}

// Dual spanning forest by breadth-first search; crossing edge e combs the new face so that
// p'_e = p_e - r_left + r_right = 0 (see cut_graph.h). Tree edges leave the cut.
void comb_spanning_forest(const TriMesh& mesh, const std::vector<int>& period_jump, CutGraph& cg) {
  std::vector<char> reached(mesh.n_faces(), 0);
  std::deque<FaceHandle> queue;
  for (auto seed : mesh.faces()) {
    if (reached[seed.idx()]) continue;
    reached[seed.idx()] = 1;
    const int component = cg.components++;
    queue.push_back(seed);
    while (!queue.empty()) {
      const FaceHandle f = queue.front();
      queue.pop_front();
      cg.face_component[f.idx()] = component;
      for (auto h : mesh.fh_range(f)) {
        const HalfedgeHandle o = mesh.opposite_halfedge_handle(h);
        if (mesh.is_boundary(o)) continue;
        const FaceHandle g = mesh.face_handle(o);
        if (reached[g.idx()]) continue;
        reached[g.idx()] = 1;
        const EdgeHandle e = mesh.edge_handle(h);
        const int p = period_jump[e.idx()];
        const bool f_is_left = mesh.halfedge_handle(e, 0) == h;
        cg.face_rotation[g.idx()] = mod4(f_is_left ? cg.face_rotation[f.idx()] - p
                                                   : cg.face_rotation[f.idx()] + p);
        cg.cut[e.idx()] = 0;
        queue.push_back(g);
      }
    }
  }
}

// Prune dangling branches: a non-singular interior vertex touched by a single cut edge does
// not need the cut. Boundary edges are never pruned.
void prune_dangling_branches(const TriMesh& mesh, const std::vector<char>& singular, CutGraph& cg) {
  std::vector<int> degree(mesh.n_vertices(), 0);
  for (auto e : mesh.edges())
    if (cg.cut[e.idx()]) {
      ++degree[mesh.from_vertex_handle(mesh.halfedge_handle(e, 0)).idx()];
      ++degree[mesh.to_vertex_handle(mesh.halfedge_handle(e, 0)).idx()];
    }
  std::deque<VertexHandle> leaves;
  for (auto v : mesh.vertices())
    if (degree[v.idx()] == 1 && !singular[v.idx()] && !mesh.is_boundary(v)) leaves.push_back(v);
  while (!leaves.empty()) {
    const VertexHandle v = leaves.front();
    leaves.pop_front();
    if (degree[v.idx()] != 1) continue;
    for (auto h : mesh.voh_range(v)) {
      const EdgeHandle e = mesh.edge_handle(h);
      if (!cg.cut[e.idx()]) continue;
      cg.cut[e.idx()] = 0;
      --degree[v.idx()];
      const VertexHandle w = mesh.to_vertex_handle(h);
      if (--degree[w.idx()] == 1 && !singular[w.idx()] && !mesh.is_boundary(w)) leaves.push_back(w);
      break;
    }
  }
}

void set_combed_jumps(const TriMesh& mesh, const std::vector<int>& period_jump, CutGraph& cg) {
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const FaceHandle l = mesh.face_handle(mesh.halfedge_handle(e, 0));
    const FaceHandle r = mesh.face_handle(mesh.halfedge_handle(e, 1));
    const int q = mod4(period_jump[e.idx()] - cg.face_rotation[l.idx()] + cg.face_rotation[r.idx()]);
    // Off the cut the combed jump vanishes by construction (tree edges) or because the pruned
    // branch ended at a vertex of zero holonomy; anything else is a bug, not bad input.
    if (!cg.cut[e.idx()] && q != 0)
      throw SolverError("cut_graph: combed period jump " + std::to_string(q) + " on uncut edge " +
                        std::to_string(e.idx()));
    cg.combed_jump[e.idx()] = cg.cut[e.idx()] ? q : 0;
  }
}

}  // namespace

CutGraph cut_graph(const TriMesh& mesh, const std::vector<char>& singular,
                   const std::vector<int>& period_jump) {
  check_holonomy(mesh, singular, period_jump);
  CutGraph cg;
  cg.cut.assign(mesh.n_edges(), 1);
  cg.face_rotation.assign(mesh.n_faces(), 0);
  cg.combed_jump.assign(mesh.n_edges(), 0);
  cg.face_component.assign(mesh.n_faces(), -1);
  comb_spanning_forest(mesh, period_jump, cg);
  prune_dangling_branches(mesh, singular, cg);
  set_combed_jumps(mesh, period_jump, cg);
  return cg;
}

}  // namespace lq
