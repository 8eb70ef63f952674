#include "lq/field/feature_edges.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>

#include "lq/field/principal_curvature.h"
#include "lq/util/errors.h"

namespace lq {

std::vector<char> sharp_edges(const TriMesh& mesh, double feature_angle_deg) {
  if (!(feature_angle_deg >= 0 && feature_angle_deg <= 180))
    throw InputError("feature angle must be in [0, 180] degrees, got " + std::to_string(feature_angle_deg));
  const double limit = feature_angle_deg * M_PI / 180.0;
  const Eigen::VectorXd beta = dihedral_angles(mesh);
  std::vector<char> sharp(mesh.n_edges(), 0);
  for (auto e : mesh.edges())
    if (!mesh.is_boundary(e) && std::abs(beta[e.idx()]) > limit) sharp[e.idx()] = 1;
  return sharp;
}

std::vector<char> edges_from_vertex_pairs(const TriMesh& mesh,
                                          const std::vector<std::array<int, 2>>& pairs) {
  std::vector<char> flags(mesh.n_edges(), 0);
  const int nv = static_cast<int>(mesh.n_vertices());
  std::string missing;
  int n_missing = 0;
  for (const auto& p : pairs) {
    HalfedgeHandle h;
    if (p[0] >= 0 && p[0] < nv && p[1] >= 0 && p[1] < nv)
      h = mesh.find_halfedge(mesh.vertex_handle(p[0]), mesh.vertex_handle(p[1]));
    if (h.is_valid()) {
      flags[mesh.edge_handle(h).idx()] = 1;
      continue;
    }
    if (n_missing++ < 10)
      missing += (missing.empty() ? "" : ", ") + std::to_string(p[0]) + "-" + std::to_string(p[1]);
  }
  if (n_missing > 0)
    throw InputError("feature edges: " + std::to_string(n_missing) + " of " +
                     std::to_string(pairs.size()) + " vertex pairs are not edges of the mesh (" +
                     missing + (n_missing > 10 ? ", ..." : "") + ")");
  return flags;
}

Eigen::VectorXd distance_to_edges(const TriMesh& mesh, const std::vector<char>& flags, double reach) {
  Eigen::VectorXd dist = Eigen::VectorXd::Constant(mesh.n_vertices(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (auto e : mesh.edges()) {
    if (!flags[e.idx()]) continue;
    for (int s = 0; s < 2; ++s) {
      const int v = mesh.to_vertex_handle(mesh.halfedge_handle(e, s)).idx();
      if (dist[v] > 0) { dist[v] = 0; queue.push({0.0, v}); }
    }
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    for (auto h : mesh.voh_range(mesh.vertex_handle(v))) {
      const int u = mesh.to_vertex_handle(h).idx();
      const double du = d + mesh.calc_edge_length(h);
      if (du <= reach && du < dist[u]) { dist[u] = du; queue.push({du, u}); }
    }
  }
  return dist;
}

}  // namespace lq

namespace lq {
namespace {

int feature_degree(const TriMesh& mesh, const std::vector<char>& flags, VertexHandle v) {
  int d = 0;
  for (auto h : mesh.voh_range(v)) d += flags[mesh.edge_handle(h).idx()];
  return d;
}

// The feature edges walked from v along h through vertices of feature degree 2, their length and
// whether the walk ends at a free end (feature degree 1).
struct Branch {
  std::vector<int> edges;
  std::vector<int> ends;  // the far vertex of each edge, in walking order
  double length = 0;
  bool dangling = false;
};

Branch walk_branch(const TriMesh& mesh, const std::vector<char>& flags, HalfedgeHandle h) {
  Branch b;
  const VertexHandle start = mesh.from_vertex_handle(h);
  while (true) {
    b.edges.push_back(mesh.edge_handle(h).idx());
    b.length += mesh.calc_edge_length(h);
    const VertexHandle w = mesh.to_vertex_handle(h);
    b.ends.push_back(w.idx());
    const int d = feature_degree(mesh, flags, w);
    if (w == start || d != 2) {
      b.dangling = d == 1;
      return b;
    }
    HalfedgeHandle next;
    for (auto o : mesh.voh_range(w))
      if (flags[mesh.edge_handle(o).idx()] && mesh.edge_handle(o) != mesh.edge_handle(h)) next = o;
    h = next;
  }
}

// The interior angle of face(h) at from_vertex(h).
double corner_angle(const TriMesh& mesh, HalfedgeHandle h) {
  const auto p = mesh.point(mesh.from_vertex_handle(h));
  const auto a = mesh.point(mesh.to_vertex_handle(h)) - p;
  const auto b = mesh.point(mesh.from_vertex_handle(mesh.prev_halfedge_handle(h))) - p;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// How many edges of the dangling branch `drop`, counted from the wedge, go: those up to the first
// vertex at least keep_distance from every vertex of the other branch `other` (beyond it the two
// are apart by a grid cell, and the rest can be an iso-line of its own), or all of them when the
// rest would be shorter than keep_distance or keep_distance is 0.
size_t edges_to_drop(const TriMesh& mesh, const Branch& drop, const Branch& other, VertexHandle apex,
                     double keep_distance) {
  if (!(keep_distance > 0)) return drop.edges.size();
  std::vector<Eigen::Vector3d> partner{to_eigen(mesh.point(apex))};
  for (int w : other.ends) partner.push_back(to_eigen(mesh.point(VertexHandle(w))));
  double rest = drop.length;
  for (size_t k = 0; k < drop.edges.size(); ++k) {
    rest -= mesh.calc_edge_length(EdgeHandle(drop.edges[k]));
    const Eigen::Vector3d p = to_eigen(mesh.point(VertexHandle(drop.ends[k])));
    double nearest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& q : partner) nearest = std::min(nearest, (p - q).norm());
    if (nearest >= keep_distance) return rest >= keep_distance ? k + 1 : drop.edges.size();
  }
  return drop.edges.size();
}

// One pass: drop (or trim) the shorter dangling branch of every acute wedge found; returns the
// spurs dropped or trimmed.
int drop_pass(const TriMesh& mesh, std::vector<char>& flags, double min_sector, double keep_distance,
              FeatureSpurs& out) {
  int dropped = 0;
  out.wedges_left = 0;
  for (auto v : mesh.vertices()) {
    if (mesh.is_boundary(v) || feature_degree(mesh, flags, v) < 2) continue;
    // Outgoing halfedges in fan order; the sector after a feature halfedge runs to the next one.
    std::vector<HalfedgeHandle> fan;
    for (auto h : mesh.voh_ccw_range(v)) fan.push_back(h);
    std::vector<std::pair<HalfedgeHandle, double>> sectors;  // (feature halfedge, angle after it)
    for (HalfedgeHandle h : fan) {
      if (flags[mesh.edge_handle(h).idx()]) sectors.push_back({h, 0.0});
      if (!sectors.empty()) sectors.back().second += corner_angle(mesh, h);
    }
    for (HalfedgeHandle h : fan) {  // the fan before the first feature halfedge closes the last sector
      if (flags[mesh.edge_handle(h).idx()]) break;
      sectors.back().second += corner_angle(mesh, h);
    }
    for (size_t k = 0; k < sectors.size(); ++k) {
      if (!(sectors[k].second < min_sector)) continue;
      const HalfedgeHandle ha = sectors[k].first, hb = sectors[(k + 1) % sectors.size()].first;
      if (!flags[mesh.edge_handle(ha).idx()] || !flags[mesh.edge_handle(hb).idx()]) continue;
      const Branch a = walk_branch(mesh, flags, ha), b = walk_branch(mesh, flags, hb);
      const Branch* drop = nullptr;
      if (a.dangling && (!b.dangling || a.length <= b.length)) drop = &a;
      else if (b.dangling) drop = &b;
      if (!drop) { ++out.wedges_left; continue; }
      const size_t n = edges_to_drop(mesh, *drop, drop == &a ? b : a, v, keep_distance);
      for (size_t k = 0; k < n; ++k) flags[drop->edges[k]] = 0;
      out.edges_dropped += static_cast<int>(n);
      out.trimmed += n < drop->edges.size() ? 1 : 0;
      ++out.spurs;
      ++dropped;
      break;  // the fan's sectors changed
    }
  }
  return dropped;
}

}  // namespace

FeatureSpurs drop_feature_spurs(const TriMesh& mesh, std::vector<char>& flags, double min_sector_deg,
                                double keep_distance) {
  if (!(min_sector_deg > 0 && min_sector_deg <= 90))
    throw InputError("feature wedge angle must be in (0, 90] degrees, got " + std::to_string(min_sector_deg));
  if (!(keep_distance >= 0) || !std::isfinite(keep_distance))
    throw InputError("feature spur keep distance must be finite and >= 0");
  FeatureSpurs out;
  const double min_sector = min_sector_deg * M_PI / 180.0;
  for (size_t pass = 0; pass < mesh.n_edges() && drop_pass(mesh, flags, min_sector, keep_distance, out) > 0; ++pass) {}
  return out;
}

}  // namespace lq
