#include "lq/param/handle_loops.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <utility>

#include "lq/util/union_find.h"

namespace lq {
namespace {

using Mask = std::uint64_t;

//! Per edge, the Z2 generators (bits) whose primal cycle contains it: tree-cotree, the primal
//! tree first, the dual tree over the edges the primal tree leaves, the rest one generator each.
std::vector<Mask> generator_masks(const TriMesh& mesh) {
  const int ne = int(mesh.n_edges()), nv = int(mesh.n_vertices()), nf = int(mesh.n_faces());
  std::vector<char> in_tree(ne, 0), in_cotree(ne, 0);
  // The primal tree takes the boundary edges first (all but one per boundary loop): then the
  // edges left beside the two trees are the 2g handle generators, none around a hole.
  UnionFind components(nv);
  for (int pass = 0; pass < 2; ++pass)
    for (auto e : mesh.edges()) {
      if (mesh.is_boundary(e) != (pass == 0)) continue;
      const auto h = mesh.halfedge_handle(e, 0);
      if (components.unite(mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx())) in_tree[e.idx()] = 1;
    }
  // The primal tree rooted per component: each vertex's parent, the edge to it, and its depth
  // (to walk two tree paths to their meeting point).
  std::vector<int> parent_edge(nv, -1), parent_vertex(nv, -1), depth(nv, -1);
  for (int start = 0; start < nv; ++start) {
    if (depth[start] >= 0) continue;
    depth[start] = 0;
    std::queue<int> q;
    q.push(start);
    while (!q.empty()) {
      const VertexHandle v(q.front());
      q.pop();
      for (auto h : mesh.voh_range(v)) {
        const int w = mesh.to_vertex_handle(h).idx();
        if (depth[w] >= 0 || !in_tree[mesh.edge_handle(h).idx()]) continue;
        depth[w] = depth[v.idx()] + 1;
        parent_vertex[w] = v.idx();
        parent_edge[w] = mesh.edge_handle(h).idx();
        q.push(w);
      }
    }
  }
  std::vector<char> face_seen(nf, 0);
  for (int root = 0; root < nf; ++root) {
    if (face_seen[root]) continue;
    face_seen[root] = 1;
    std::queue<int> q;
    q.push(root);
    while (!q.empty()) {
      const FaceHandle f(q.front());
      q.pop();
      for (auto h : mesh.fh_range(f)) {
        const auto e = mesh.edge_handle(h);
        if (in_tree[e.idx()] || mesh.is_boundary(e)) continue;
        const int g = mesh.face_handle(mesh.opposite_halfedge_handle(h)).idx();
        if (face_seen[g]) continue;
        face_seen[g] = 1;
        in_cotree[e.idx()] = 1;
        q.push(g);
      }
    }
  }
  std::vector<Mask> mask(ne, 0);
  int bit = 0;
  for (int e = 0; e < ne && bit < 64; ++e) {
    if (in_tree[e] || in_cotree[e] || mesh.is_boundary(EdgeHandle(e))) continue;
    const Mask m = Mask(1) << bit++;
    mask[e] ^= m;
    const auto h = mesh.halfedge_handle(EdgeHandle(e), 0);
    int a = mesh.from_vertex_handle(h).idx(), b = mesh.to_vertex_handle(h).idx();
    while (a != b) {
      if (depth[a] < depth[b]) std::swap(a, b);
      mask[parent_edge[a]] ^= m;
      a = parent_vertex[a];
    }
  }
  return mask;
}

Eigen::Vector3d centroid(const TriMesh& mesh, FaceHandle f) {
  Eigen::Vector3d c(0, 0, 0);
  for (auto v : mesh.fv_range(f)) c += to_eigen(mesh.point(v)) / 3.0;
  return c;
}

//! A candidate loop: the trees' paths from the source to faces a and b, closed by edge e.
struct Candidate {
  double length;
  int source, a, b, e;
  Mask homology;
};

//! Adds `m` to the Z2 basis (reduced rows keyed by their highest bit); false if dependent.
bool independent(std::vector<Mask>& basis, Mask m) {
  for (Mask r : basis)
    if ((m ^ r) < m) m ^= r;
  if (m == 0) return false;
  basis.push_back(m);
  std::sort(basis.begin(), basis.end(), std::greater<Mask>());
  return true;
}

struct Tree {
  std::vector<double> dist;
  std::vector<int> parent_edge;  // edge to the parent face, -1 at the source
  std::vector<Mask> mask;        // Z2 class of the path from the source
};

Tree grow_tree(const TriMesh& mesh, int source, const std::vector<Eigen::Vector3d>& c,
               const std::vector<Mask>& emask) {
  const int nf = int(mesh.n_faces());
  Tree t{std::vector<double>(nf, std::numeric_limits<double>::infinity()), std::vector<int>(nf, -1),
         std::vector<Mask>(nf, 0)};
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  t.dist[source] = 0;
  heap.push({0, source});
  while (!heap.empty()) {
    const auto [d, f] = heap.top();
    heap.pop();
    if (d > t.dist[f]) continue;
    for (auto h : mesh.fh_range(FaceHandle(f))) {
      const auto e = mesh.edge_handle(h);
      if (mesh.is_boundary(e)) continue;
      const int g = mesh.face_handle(mesh.opposite_halfedge_handle(h)).idx();
      const double nd = d + (c[f] - c[g]).norm();
      if (nd < t.dist[g]) {
        t.dist[g] = nd;
        t.parent_edge[g] = e.idx();
        t.mask[g] = t.mask[f] ^ emask[e.idx()];
        heap.push({nd, g});
      }
    }
  }
  return t;
}

int across(const TriMesh& mesh, int f, int e) {
  const auto h = mesh.halfedge_handle(EdgeHandle(e), 0);
  const int a = mesh.face_handle(h).idx();
  return a == f ? mesh.face_handle(mesh.opposite_halfedge_handle(h)).idx() : a;
}

DualLoop build_loop(const TriMesh& mesh, const Tree& t, const Candidate& k) {
  DualLoop loop;
  loop.length = k.length;
  loop.homology = k.homology;
  // source ... a, then across e to b, then b ... back to the source.
  std::vector<int> down_faces, down_edges;
  for (int f = k.a; f != k.source;) {
    down_faces.push_back(f);
    down_edges.push_back(t.parent_edge[f]);
    f = across(mesh, f, t.parent_edge[f]);
  }
  loop.faces.push_back(k.source);
  for (int i = int(down_faces.size()) - 1; i >= 0; --i) {
    loop.edges.push_back(down_edges[i]);
    loop.faces.push_back(down_faces[i]);
  }
  loop.edges.push_back(k.e);
  for (int f = k.b; f != k.source;) {
    loop.faces.push_back(f);
    loop.edges.push_back(t.parent_edge[f]);
    f = across(mesh, f, t.parent_edge[f]);
  }
  return loop;
}

}  // namespace

std::vector<DualLoop> short_handle_loops(const TriMesh& mesh, int max_sources) {
  const std::vector<Mask> emask = generator_masks(mesh);
  Mask all = 0;
  for (Mask m : emask) all |= m;
  if (all == 0 || mesh.n_faces() == 0) return {};
  const int nf = int(mesh.n_faces());
  const int generators = int(__builtin_popcountll(all));
  std::vector<Eigen::Vector3d> c(nf);
  for (auto f : mesh.faces()) c[f.idx()] = centroid(mesh, f);
  const int step = std::max(1, nf / std::max(1, max_sources));
  std::vector<Candidate> candidates;
  for (int s = 0; s < nf; s += step) {
    const Tree t = grow_tree(mesh, s, c, emask);
    // The shortest loop through s of each class met, up to a few classes.
    std::vector<Candidate> best;
    for (auto e : mesh.edges()) {
      if (mesh.is_boundary(e)) continue;
      const int a = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
      const int b = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
      if (t.parent_edge[a] == e.idx() || t.parent_edge[b] == e.idx()) continue;
      const Mask m = t.mask[a] ^ t.mask[b] ^ emask[e.idx()];
      if (m == 0 || !std::isfinite(t.dist[a]) || !std::isfinite(t.dist[b])) continue;
      const double len = t.dist[a] + t.dist[b] + (c[a] - c[b]).norm();
      auto it = std::find_if(best.begin(), best.end(), [&](const Candidate& k) { return k.homology == m; });
      if (it == best.end())
        best.push_back({len, s, a, b, e.idx(), m});
      else if (len < it->length)
        *it = {len, s, a, b, e.idx(), m};
    }
    std::sort(best.begin(), best.end(), [](const Candidate& x, const Candidate& y) { return x.length < y.length; });
    if (best.size() > 8) best.resize(8);
    candidates.insert(candidates.end(), best.begin(), best.end());
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    return x.length != y.length ? x.length < y.length : x.source < y.source;
  });
  std::vector<Mask> basis;
  std::vector<DualLoop> loops;
  for (const Candidate& k : candidates) {
    if (int(loops.size()) == generators) break;
    if (!independent(basis, k.homology)) continue;
    loops.push_back(build_loop(mesh, grow_tree(mesh, k.source, c, emask), k));
  }
  return loops;
}

LoopForm loop_form(const TriMesh& mesh, const DualLoop& loop, const CutMesh& cut, const SeamlessConstraints& sc) {
  // Per seam edge: its chain.
  std::vector<int> chain_of(mesh.n_edges(), -1);
  for (size_t t = 0; t < sc.chains.size(); ++t)
    for (int e : sc.chains[t].edges) chain_of[e] = int(t);
  LoopForm form;
  using Vec = std::array<std::map<int, double>, 2>;
  auto rotate = [](const Vec& v, int q) {
    Vec r = v;
    for (int k = 0; k < ((q % 4) + 4) % 4; ++k) {
      Vec s;
      s[1] = r[0];
      for (const auto& [i, c] : r[1]) s[0][i] -= c;
      r = s;
    }
    return r;
  };
  auto add = [](Vec& v, const Vec& w, double sign) {
    for (int a = 0; a < 2; ++a)
      for (const auto& [i, c] : w[a]) v[a][i] += sign * c;
  };
  const int n = int(loop.faces.size());
  for (int i = 0; i < n; ++i) {
    const int f = loop.faces[i], h = loop.faces[(i + 1) % n], e = loop.edges[i];
    const int t = chain_of[e];
    if (t < 0) continue;
    const auto he = mesh.halfedge_handle(EdgeHandle(e), 0);
    int direction = 0;  // +1: f is on side A, −1: on side B
    for (auto v : {mesh.from_vertex_handle(he), mesh.to_vertex_handle(he)}) {
      const int cf = cut.corner_copy[3 * f + corner_index(mesh, FaceHandle(f), v)];
      const int ch = cut.corner_copy[3 * h + corner_index(mesh, FaceHandle(h), v)];
      for (const auto& [A, B] : sc.chains[t].copies) {
        if (A == cf && B == ch) direction = 1;
        if (A == ch && B == cf) direction = -1;
      }
      if (direction != 0) break;
    }
    if (direction == 0) continue;
    const int q = sc.chains[t].rotation;
    const int var = 2 * cut.copies() + 2 * t;
    Vec tr;
    tr[0][var] = 1;
    tr[1][var + 1] = 1;
    if (direction > 0) {  // g_h = R^q g_f + t
      form.translation = rotate(form.translation, q);
      add(form.translation, tr, 1);
      form.rotation += q;
    } else {  // g_h = R^−q (g_f − t)
      add(form.translation, tr, -1);
      form.translation = rotate(form.translation, -q);
      form.rotation -= q;
    }
  }
  form.rotation = ((form.rotation % 4) + 4) % 4;
  for (auto& axis : form.translation)
    for (auto it = axis.begin(); it != axis.end();) it = it->second == 0 ? axis.erase(it) : std::next(it);
  return form;
}

LoopPeriod loop_period(const LoopForm& form, const Eigen::VectorXd& x) {
  LoopPeriod p;
  p.rotation = form.rotation;
  for (int a = 0; a < 2; ++a)
    for (const auto& [i, c] : form.translation[a]) p.translation[a] += c * x[i];
  return p;
}

namespace {

Eigen::Vector2d corner(const Eigen::MatrixXd& uv, int f, int k) { return {uv(f, 2 * k), uv(f, 2 * k + 1)}; }

//! (u,v) of the midpoint of edge e as face f sees it.
Eigen::Vector2d edge_midpoint_uv(const TriMesh& mesh, int f, int e, const Eigen::MatrixXd& uv) {
  const auto h = mesh.halfedge_handle(EdgeHandle(e), 0);
  Eigen::Vector2d m(0, 0);
  for (auto v : {mesh.from_vertex_handle(h), mesh.to_vertex_handle(h)})
    m += 0.5 * corner(uv, f, corner_index(mesh, FaceHandle(f), v));
  return m;
}

}  // namespace

double loop_uv_length(const TriMesh& mesh, const DualLoop& loop, const Eigen::MatrixXd& corner_uv) {
  const int n = int(loop.faces.size());
  double length = 0;
  for (int i = 0; i < n; ++i) {
    const int f = loop.faces[i], h = loop.faces[(i + 1) % n], e = loop.edges[i];
    const Eigen::Vector2d cf = (corner(corner_uv, f, 0) + corner(corner_uv, f, 1) + corner(corner_uv, f, 2)) / 3.0;
    const Eigen::Vector2d ch = (corner(corner_uv, h, 0) + corner(corner_uv, h, 1) + corner(corner_uv, h, 2)) / 3.0;
    length += (edge_midpoint_uv(mesh, f, e, corner_uv) - cf).norm() + (ch - edge_midpoint_uv(mesh, h, e, corner_uv)).norm();
  }
  return length;
}

Eigen::Vector3d loop_centroid(const TriMesh& mesh, const DualLoop& loop) {
  Eigen::Vector3d c(0, 0, 0);
  for (int f : loop.faces) c += centroid(mesh, FaceHandle(f));
  return loop.faces.empty() ? c : Eigen::Vector3d(c / double(loop.faces.size()));
}

}  // namespace lq
