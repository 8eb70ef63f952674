#include "lq/param/seamless_constraints.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <set>

#include <Eigen/Dense>

#include "lq/util/union_find.h"

namespace lq {
namespace {

int mod4(int x) { return ((x % 4) + 4) % 4; }

//! Component a of R^q (u,v) is sign * (u,v)[axis].
void rotation_entry(int q, int a, int& axis, double& sign) {
  static const int axes[4][2] = {{0, 1}, {1, 0}, {0, 1}, {1, 0}};
  static const double signs[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  axis = axes[q][a];
  sign = signs[q][a];
}

class Builder {
 public:
  Builder(const TriMesh& mesh, const CutGraph& graph, const CutMesh& cut, const ProjectedCross& cross,
          const std::vector<char>& singular)
      : mesh_(mesh), graph_(graph), cut_(cut), cross_(cross), singular_(singular),
        iso_(std::size_t(2 * cut.copies())), in_iso_(2 * cut.copies(), 0) {}

  int copy(FaceHandle f, VertexHandle v) const {
    return cut_.corner_copy[3 * f.idx() + corner_index(mesh_, f, v)];
  }

  bool is_seam(EdgeHandle e) const { return graph_.cut[e.idx()] && !mesh_.is_boundary(e); }

  //! Rotation q of the transition from face(h) (side A) to face(opposite(h)) (side B). The
  //! combed jump p of e says T w'_0(left) ≈ w'_{-p}(right): what grows along u on the left grows
  //! along R^{-p}(1,0) on the right, so g_right = R^{-p} g_left + t.
  int rotation_across(HalfedgeHandle h) const {
    const EdgeHandle e = mesh_.edge_handle(h);
    const int p = graph_.combed_jump[e.idx()];
    return mesh_.halfedge_handle(e, 0) == h ? mod4(-p) : p;
  }

  void build_chains(std::vector<SeamChain>& chains) {
    std::vector<int> degree(mesh_.n_vertices(), 0);
    for (auto e : mesh_.edges())
      if (is_seam(e)) {
        ++degree[mesh_.from_vertex_handle(mesh_.halfedge_handle(e, 0)).idx()];
        ++degree[mesh_.to_vertex_handle(mesh_.halfedge_handle(e, 0)).idx()];
      }
    auto is_node = [&](VertexHandle v) {
      return singular_[v.idx()] || mesh_.is_boundary(v) || degree[v.idx()] != 2;
    };
    std::vector<char> visited(mesh_.n_edges(), 0);
    auto walk = [&](HalfedgeHandle h) {
      std::vector<HalfedgeHandle> path;
      while (true) {
        visited[mesh_.edge_handle(h).idx()] = 1;
        path.push_back(h);
        const VertexHandle w = mesh_.to_vertex_handle(h);
        if (is_node(w)) break;
        HalfedgeHandle next;
        for (auto o : mesh_.voh_range(w))
          if (is_seam(mesh_.edge_handle(o)) && mesh_.edge_handle(o) != mesh_.edge_handle(h)) next = o;
        if (!next.is_valid() || visited[mesh_.edge_handle(next).idx()]) break;  // closed loop
        h = next;
      }
      add_chains(path, chains);
    };
    for (auto v : mesh_.vertices()) {
      if (!is_node(v)) continue;
      for (auto h : mesh_.voh_range(v))
        if (is_seam(mesh_.edge_handle(h)) && !visited[mesh_.edge_handle(h).idx()]) walk(h);
    }
    // Loops through regular vertices only (no node on them): start anywhere.
    for (auto e : mesh_.edges())
      if (is_seam(e) && !visited[e.idx()]) walk(mesh_.halfedge_handle(e, 0));
  }

  //! Split a path where the rotation changes (it cannot at a regular vertex of a consistent
  //! field, but a chain must never mix two transitions) and record the copy pairs.
  void add_chains(const std::vector<HalfedgeHandle>& path, std::vector<SeamChain>& chains) {
    std::set<std::pair<int, int>> seen;
    for (size_t i = 0; i < path.size(); ++i) {
      const HalfedgeHandle h = path[i];
      const int q = rotation_across(h);
      if (i == 0 || q != chains.back().rotation) {
        chains.emplace_back();
        chains.back().rotation = q;
        seen.clear();
      }
      SeamChain& c = chains.back();
      c.edges.push_back(mesh_.edge_handle(h).idx());
      const FaceHandle fa = mesh_.face_handle(h), fb = mesh_.face_handle(mesh_.opposite_halfedge_handle(h));
      for (VertexHandle v : {mesh_.from_vertex_handle(h), mesh_.to_vertex_handle(h)}) {
        const std::pair<int, int> pair(copy(fa, v), copy(fb, v));
        if (seen.insert(pair).second) c.copies.push_back(pair);
      }
    }
  }

  //! Which coordinate stays constant along edge (a -> b) of face f: the axis the ideal map
  //! g = [w̄_0 w̄_1]^+ moves least along the edge. -1 for degenerate frames.
  int constant_axis(FaceHandle f, VertexHandle a, VertexHandle b) const {
    Eigen::Matrix<double, 3, 2> W;
    W.col(0) = cross_.w0.row(f.idx()).transpose();
    W.col(1) = cross_.w1.row(f.idx()).transpose();
    const Eigen::Vector3d e = to_eigen(mesh_.point(b) - mesh_.point(a));
    const Eigen::Matrix2d G = W.transpose() * W;
    if (!(std::abs(G.determinant()) > 1e-14 * G.squaredNorm())) return -1;
    const Eigen::Vector2d ab = G.ldlt().solve(W.transpose() * e);
    return std::abs(ab[0]) >= std::abs(ab[1]) ? 1 : 0;
  }

  //! Put edge e (seen from face f) on an iso-line: equal coordinate at both ends.
  void add_iso_edge(EdgeHandle e, FaceHandle f, int feature = -1) {
    const HalfedgeHandle h = mesh_.halfedge_handle(e, 0);
    const VertexHandle a = mesh_.from_vertex_handle(h), b = mesh_.to_vertex_handle(h);
    const int axis = constant_axis(f, a, b);
    if (axis < 0) return;
    const int ka = 2 * copy(f, a) + axis, kb = 2 * copy(f, b) + axis;
    in_iso_[ka] = in_iso_[kb] = 1;
    if (!iso_.unite(ka, kb)) return;
    equalities_.emplace_back(ka, kb);
    equality_feature_.push_back(feature);
  }

  const TriMesh& mesh_;
  const CutGraph& graph_;
  const CutMesh& cut_;
  const ProjectedCross& cross_;
  const std::vector<char>& singular_;
  UnionFind iso_;                 // classes of copy coordinates tied by iso-line equalities
  std::vector<char> in_iso_;      // coordinate lies on an iso-line
  std::vector<std::pair<int, int>> equalities_;
  std::vector<int> equality_feature_;  // the feature edge of each equality, -1 for the boundary
};

// The rows of C under construction.
struct Rows {
  std::vector<Eigen::Triplet<double>> trip;
  int row = 0;
};

// Transitions: x_B[a] − (R^q x_A)[a] − t[a] = 0, with the integer translation t of each chain.
void add_transitions(SeamlessConstraints& sc, int nc, Rows& rows) {
  for (size_t t = 0; t < sc.chains.size(); ++t) {
    const SeamChain& ch = sc.chains[t];
    const int tv = 2 * nc + 2 * int(t);
    for (const auto& [A, B] : ch.copies)
      for (int a = 0; a < 2; ++a) {
        int axis;
        double sign;
        rotation_entry(ch.rotation, a, axis, sign);
        rows.trip.emplace_back(rows.row, 2 * B + a, 1.0);
        rows.trip.emplace_back(rows.row, 2 * A + axis, -sign);
        rows.trip.emplace_back(rows.row, tv + a, -1.0);
        ++rows.row;
      }
    sc.integer_variables.push_back(tv);
    sc.integer_variables.push_back(tv + 1);
  }
}

// Iso-lines along boundary and feature edges (each seen from its inner face).
void add_iso_lines(Builder& bld, const TriMesh& mesh, const std::vector<int>& feature_edges,
                   bool align_boundary) {
  if (align_boundary)
    for (auto e : mesh.edges()) {
      if (!mesh.is_boundary(e)) continue;
      HalfedgeHandle h = mesh.halfedge_handle(e, 0);
      if (mesh.is_boundary(h)) h = mesh.opposite_halfedge_handle(h);
      bld.add_iso_edge(e, mesh.face_handle(h));
    }
  for (int ei : feature_edges) {
    const EdgeHandle e(ei);
    HalfedgeHandle h = mesh.halfedge_handle(e, 0);
    if (mesh.is_boundary(h)) h = mesh.opposite_halfedge_handle(h);
    bld.add_iso_edge(e, mesh.face_handle(h), ei);
  }
}

void add_iso_rows(const Builder& bld, SeamlessConstraints& sc, Rows& rows) {
  sc.row_feature_edge.assign(rows.row, -1);
  for (size_t k = 0; k < bld.equalities_.size(); ++k) {
    rows.trip.emplace_back(rows.row, bld.equalities_[k].first, 1.0);
    rows.trip.emplace_back(rows.row, bld.equalities_[k].second, -1.0);
    sc.row_feature_edge.push_back(bld.equality_feature_[k]);
    ++rows.row;
  }
}

// Which copy-coordinate classes must be integer: iso-lines and singular copies. One variable
// per class is handed to the solver; the equalities carry integrality to the rest.
std::vector<char> integer_classes(Builder& bld, const TriMesh& mesh, const CutMesh& cut,
                                  const std::vector<char>& singular, SeamlessConstraints& sc) {
  const int nc = cut.copies();
  std::vector<char> needs_integer(2 * nc, 0);
  for (int k = 0; k < 2 * nc; ++k)
    if (bld.in_iso_[k]) {
      needs_integer[bld.iso_.find(k)] = 1;
      sc.integer_coordinates.push_back(k);
    }
  std::vector<int> first_copy(mesh.n_vertices(), -1);
  for (int c = nc - 1; c >= 0; --c) first_copy[cut.copy_vertex[c]] = c;
  for (int c = 0; c < nc; ++c)
    if (singular[cut.copy_vertex[c]])
      for (int a = 0; a < 2; ++a) {
        sc.integer_coordinates.push_back(2 * c + a);
        if (first_copy[cut.copy_vertex[c]] == c) needs_integer[bld.iso_.find(2 * c + a)] = 1;
      }
  return needs_integer;
}

// Gauge, per connected component: integer translations are symmetries of the problem, so
// pinning a coordinate that must be integer anyway at 0 loses nothing. Returns the pinned
// coordinates of each component (−1 for none).
std::vector<std::array<int, 2>> gauge_pins(const Builder& bld, const TriMesh& mesh, const CutGraph& graph,
                                           const CutMesh& cut, const std::vector<char>& singular) {
  const int nc = cut.copies();
  std::vector<int> copy_component(nc, -1);
  for (auto f : mesh.faces())
    for (int k = 0; k < 3; ++k) copy_component[cut.corner_copy[3 * f.idx() + k]] = graph.face_component[f.idx()];
  std::vector<std::array<int, 2>> pin(graph.components, {-1, -1});
  for (int c = 0; c < nc; ++c) {  // singular copies first
    auto& p = pin[copy_component[c]];
    if (p[0] < 0 && singular[cut.copy_vertex[c]]) p = {2 * c, 2 * c + 1};
  }
  for (int k = 0; k < 2 * nc; ++k) {  // then iso-line coordinates
    auto& p = pin[copy_component[k / 2]];
    if (p[k % 2] < 0 && bld.in_iso_[k]) p[k % 2] = k;
  }
  for (int k = 0; k < 2 * nc; ++k) {  // then anything: removes the translation null space
    auto& p = pin[copy_component[k / 2]];
    if (p[k % 2] < 0) p[k % 2] = k;
  }
  return pin;
}

}  // namespace

Eigen::Vector2d rotate_quarters(const Eigen::Vector2d& uv, int q) {
  switch (mod4(q)) {
    case 1: return {-uv[1], uv[0]};
    case 2: return {-uv[0], -uv[1]};
    case 3: return {uv[1], -uv[0]};
    default: return uv;
  }
}

SeamlessConstraints seamless_constraints(const TriMesh& mesh, const CutGraph& graph,
                                         const CutMesh& cut, const ProjectedCross& cross,
                                         const std::vector<char>& singular,
                                         const std::vector<int>& feature_edges,
                                         bool align_boundary) {
  Builder bld(mesh, graph, cut, cross, singular);
  SeamlessConstraints sc;
  bld.build_chains(sc.chains);
  const int nc = cut.copies();
  sc.n_variables = 2 * Eigen::Index(nc) + 2 * Eigen::Index(sc.chains.size());

  add_iso_lines(bld, mesh, feature_edges, align_boundary);
  std::vector<char> needs_integer = integer_classes(bld, mesh, cut, singular, sc);
  // The pin rows come first: a pinned coordinate is the constant 0 before any other row sees
  // it. Eliminated later, a pinned coordinate (not an integer variable: the pin makes it one)
  // would be a fractional combination of translations, e.g. x = (t0 + t1)/2 at a cone where the
  // cut ends, and iso-line rows through it would leave its pin row with integer variables whose
  // coefficients no one of them divides: consistent features rejected.
  Rows rows;
  for (const auto& p : gauge_pins(bld, mesh, graph, cut, singular))
    for (int k : p) {
      if (k < 0) continue;
      sc.pinned.push_back(k);
      needs_integer[bld.iso_.find(k)] = 0;
      rows.trip.emplace_back(rows.row++, k, 1.0);
    }
  add_transitions(sc, nc, rows);
  // Iso-line equalities last, features after the boundary: a conflict is charged to the row
  // that causes it (feature_constraints.h).
  add_iso_rows(bld, sc, rows);
  for (int k = 0; k < 2 * nc; ++k)
    if (needs_integer[k]) sc.integer_variables.push_back(k);
  std::sort(sc.integer_variables.begin(), sc.integer_variables.end());

  sc.row_feature_edge.resize(rows.row, -1);
  sc.C.resize(rows.row, sc.n_variables);
  sc.C.setFromTriplets(rows.trip.begin(), rows.trip.end());
  sc.d.setZero(rows.row);
  return sc;
}

}  // namespace lq
