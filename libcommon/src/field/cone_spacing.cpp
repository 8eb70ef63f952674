#include "lq/field/cone_spacing.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "vertex_fan.h"

namespace lq {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Edges a cancellation path may use: interior, and not between two fixed faces.
bool passable(const TriMesh& mesh, const std::vector<char>& fixed, EdgeHandle e) {
  if (mesh.is_boundary(e)) return false;
  const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
  const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
  return !(fixed[i] && fixed[j]);
}

// Dijkstra along passable edges from the sources up to reach; dist[v] and the halfedge that
// reached v (invalid at sources and unreached vertices).
struct Reach {
  std::vector<double> dist;
  std::vector<HalfedgeHandle> via;
};

Reach dijkstra(const TriMesh& mesh, const std::vector<char>& fixed, const std::vector<int>& sources,
               double reach, bool any_edge) {
  Reach r{std::vector<double>(mesh.n_vertices(), kInf), std::vector<HalfedgeHandle>(mesh.n_vertices())};
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int s : sources) { r.dist[s] = 0; queue.push({0.0, s}); }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > r.dist[v]) continue;
    for (auto h : mesh.voh_range(mesh.vertex_handle(v))) {
      if (!any_edge && !passable(mesh, fixed, mesh.edge_handle(h))) continue;
      const int u = mesh.to_vertex_handle(h).idx();
      const double du = d + mesh.calc_edge_length(h);
      if (du <= reach && du < r.dist[u]) { r.dist[u] = du; r.via[u] = h; queue.push({du, u}); }
    }
  }
  return r;
}

struct Pair { double distance; int a, b; };

std::vector<Pair> close_pairs(const TriMesh& mesh, const std::vector<char>& fixed,
                              const std::vector<int>& quarters, double spacing) {
  std::vector<Pair> pairs;
  for (auto v : mesh.vertices()) {
    const int a = v.idx();
    if (quarters[a] <= 0) continue;
    const Reach r = dijkstra(mesh, fixed, {a}, spacing, false);
    for (auto u : mesh.vertices())
      if (quarters[u.idx()] < 0 && r.dist[u.idx()] < spacing) pairs.push_back({r.dist[u.idx()], a, u.idx()});
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    return std::tie(x.distance, x.a, x.b) < std::tie(y.distance, y.a, y.b);
  });
  return pairs;
}

double edge_energy(const TriMesh& mesh, const Eigen::VectorXd& kappa, const Eigen::VectorXd& weights,
                   const Eigen::VectorXd& theta, const std::vector<int>& p, EdgeHandle e) {
  const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
  const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
  const double g = theta[i] + kappa[e.idx()] + M_PI / 2 * p[e.idx()] - theta[j];
  return weights[e.idx()] * g * g;
}

// Minimize the energy over the free faces of the region with the jumps fixed; returns the new
// energy of the edges touching a free face (their old energy in *before).
double resolve_region(const TriMesh& mesh, const Eigen::VectorXd& kappa, const Eigen::VectorXd& weights,
                      const std::vector<int>& faces, const std::vector<char>& fixed,
                      const std::vector<int>& old_p, const std::vector<int>& new_p, Eigen::VectorXd& theta,
                      double* before) {
  std::vector<int> var(mesh.n_faces(), -1);
  int n = 0;
  for (int f : faces)
    if (!fixed[f]) var[f] = n++;
  std::vector<EdgeHandle> edges;
  for (int f : faces)
    for (auto h : mesh.fh_range(mesh.face_handle(f))) {
      const EdgeHandle e = mesh.edge_handle(h);
      if (mesh.is_boundary(e)) continue;
      const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
      const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
      if (var[i] >= 0 || var[j] >= 0) edges.push_back(e);
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  *before = 0;
  for (EdgeHandle e : edges) *before += edge_energy(mesh, kappa, weights, theta, old_p, e);
  if (n > 0) {
    // A region without any fixed face around it would keep a free global rotation.
    bool anchored = false;
    for (EdgeHandle e : edges) {
      const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
      const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
      anchored |= var[i] < 0 || var[j] < 0;
    }
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
    for (EdgeHandle e : edges) {
      const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
      const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
      const double w = weights[e.idx()];
      double c = kappa[e.idx()] + M_PI / 2 * new_p[e.idx()];
      if (var[i] < 0) c += theta[i];
      if (var[j] < 0) c -= theta[j];
      // residual theta_i - theta_j + c over the unknowns among i, j
      if (var[i] >= 0) { trip.emplace_back(var[i], var[i], w); g[var[i]] -= w * c; }
      if (var[j] >= 0) { trip.emplace_back(var[j], var[j], w); g[var[j]] += w * c; }
      if (var[i] >= 0 && var[j] >= 0) {
        trip.emplace_back(var[i], var[j], -w);
        trip.emplace_back(var[j], var[i], -w);
      }
    }
    if (!anchored) trip.emplace_back(0, 0, 1.0);  // ties the first free face to its current angle
    if (!anchored) g[0] += theta[faces.front()];
    Eigen::SparseMatrix<double> H(n, n);
    H.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(H);
    if (solver.info() != Eigen::Success) return kInf;
    const Eigen::VectorXd x = solver.solve(g);
    if (solver.info() != Eigen::Success || !x.allFinite()) return kInf;
    for (int f : faces)
      if (var[f] >= 0) theta[f] = x[var[f]];
  }
  double after = 0;
  for (EdgeHandle e : edges) after += edge_energy(mesh, kappa, weights, theta, new_p, e);
  return after;
}

// The faces with a vertex within radius of the path.
std::vector<int> region_faces(const TriMesh& mesh, const std::vector<int>& path, double radius) {
  const Reach r = dijkstra(mesh, {}, path, radius, true);
  std::vector<int> faces;
  for (auto f : mesh.faces()) {
    bool in = false;
    for (auto v : mesh.fv_range(f)) in |= r.dist[v.idx()] < kInf;
    if (in) faces.push_back(f.idx());
  }
  return faces;
}

}  // namespace

namespace {

// Move one quarter of index from `from` to `to` along the tree r grown from `from`: sign +1 lowers
// I(from) and raises I(to), -1 the reverse. Adding sign(g) to p_e for g = x -> v lowers I(x) by a
// quarter and raises I(v) by one (lq/field/singularity_index.h: quarters = 4 turns - sum ccw_sign(g)
// p_e), so the inner vertices of the path keep their index. Kept if the energy rise is small.
bool try_transfer(const TriMesh& mesh, const Eigen::VectorXd& kappa, const Eigen::VectorXd& weights,
                  const std::vector<char>& fixed, const Reach& r, int from, int to, int sign,
                  Eigen::VectorXd& theta, std::vector<int>& period_jump, const ConeSpacingOptions& options) {
  std::vector<int> new_p = period_jump, path{to};
  for (int v = to; v != from;) {
    const HalfedgeHandle h = r.via[v];  // x -> v
    new_p[mesh.edge_handle(h).idx()] += sign * static_cast<int>(detail::ccw_sign(h));
    v = mesh.from_vertex_handle(h).idx();
    path.push_back(v);
  }
  const std::vector<int> faces = region_faces(mesh, path, options.region_factor * options.spacing);
  Eigen::VectorXd trial = theta;
  double before = 0;
  const double after = resolve_region(mesh, kappa, weights, faces, fixed, period_jump, new_p, trial, &before);
  if (!(after - before <= options.max_energy_rise)) return false;
  theta = std::move(trial);
  period_jump = std::move(new_p);
  return true;
}

double distance(const TriMesh& mesh, int a, int b) {
  return (mesh.point(mesh.vertex_handle(a)) - mesh.point(mesh.vertex_handle(b))).norm();
}

// Cones that still have a cone closer than the spacing, each with its nearest one, closest first.
std::vector<Pair> crowded_cones(const TriMesh& mesh, const std::vector<int>& cones, double spacing) {
  std::vector<Pair> out;
  for (int a : cones) {
    Pair best{kInf, a, -1};
    for (int b : cones)
      if (b != a && distance(mesh, a, b) < best.distance) best = {distance(mesh, a, b), a, b};
    if (best.distance < spacing) out.push_back(best);
  }
  std::sort(out.begin(), out.end(), [](const Pair& x, const Pair& y) {
    return std::tie(x.distance, x.a) < std::tie(y.distance, y.a);
  });
  return out;
}

int spread_crowded_cones(const TriMesh& mesh, const Eigen::VectorXd& kappa, const Eigen::VectorXd& weights,
                         const std::vector<char>& fixed, std::vector<int>& quarters, Eigen::VectorXd& theta,
                         std::vector<int>& period_jump, const ConeSpacingOptions& options) {
  std::vector<int> cones;
  for (auto v : mesh.vertices())
    if (quarters[v.idx()] != 0) cones.push_back(v.idx());
  int moved = 0;
  for (const Pair& crowd : crowded_cones(mesh, cones, options.spacing)) {
    const int a = crowd.a;
    if (mesh.is_boundary(mesh.vertex_handle(a)) || std::abs(quarters[a]) != 1) continue;
    const Reach r = dijkstra(mesh, fixed, {a}, options.move_reach * options.spacing, false);
    // Targets: interior vertices at least one spacing from a along the mesh and from every other
    // cone in space, farthest from the crowding neighbour first.
    std::vector<std::pair<double, int>> targets;
    for (auto v : mesh.vertices()) {
      const int c = v.idx();
      if (!(r.dist[c] >= options.spacing && r.dist[c] < kInf) || mesh.is_boundary(v) || quarters[c] != 0) continue;
      bool free = true;
      for (int b : cones) free &= b == a || distance(mesh, b, c) >= options.spacing;
      if (free) targets.push_back({-distance(mesh, crowd.b, c), c});
    }
    std::sort(targets.begin(), targets.end());
    const int sign = quarters[a] > 0 ? 1 : -1;
    for (size_t k = 0; k < targets.size() && k < static_cast<size_t>(options.move_tries); ++k) {
      const int c = targets[k].second;
      if (!try_transfer(mesh, kappa, weights, fixed, r, a, c, sign, theta, period_jump, options)) continue;
      quarters[c] = quarters[a];
      quarters[a] = 0;
      *std::find(cones.begin(), cones.end(), a) = c;
      ++moved;
      break;
    }
  }
  return moved;
}

// Move the cone a to the nearest vertex (along passable edges, within the unforced reach) that
// is at least one spacing from every other cone; false if no candidate passes the energy rule.
bool move_cone_away(const TriMesh& mesh, const Eigen::VectorXd& kappa, const Eigen::VectorXd& weights,
                    const std::vector<char>& fixed, int a, std::vector<int>& quarters, Eigen::VectorXd& theta,
                    std::vector<int>& period_jump, const ConeSpacingOptions& options) {
  if (mesh.is_boundary(mesh.vertex_handle(a)) || std::abs(quarters[a]) != 1) return false;
  const std::vector<Singularity> cones = cones_of(quarters);
  const Reach r = dijkstra(mesh, fixed, {a}, options.unforced_reach * options.spacing, false);
  std::vector<std::pair<double, int>> targets;
  for (auto v : mesh.vertices()) {
    const int c = v.idx();
    if (!(r.dist[c] < kInf) || c == a || mesh.is_boundary(v) || quarters[c] != 0) continue;
    bool free = true;
    for (const Singularity& b : cones) free &= b.vertex == a || distance(mesh, b.vertex, c) >= options.spacing;
    if (free) targets.push_back({r.dist[c], c});
  }
  std::sort(targets.begin(), targets.end());
  const int sign = quarters[a] > 0 ? 1 : -1;
  for (size_t k = 0; k < targets.size() && k < static_cast<size_t>(options.unforced_tries); ++k) {
    const int c = targets[k].second;
    if (!try_transfer(mesh, kappa, weights, fixed, r, a, c, sign, theta, period_jump, options)) continue;
    quarters[c] = quarters[a];
    quarters[a] = 0;
    return true;
  }
  return false;
}

// Move one cone out of each close pair the curvature does not force, recomputing the pairs
// after every move (a move can settle the neighbouring pairs too).
int move_unforced_cones(const TriMesh& mesh, const Eigen::VectorXd& kappa, const Eigen::VectorXd& weights,
                        const std::vector<char>& fixed, const Eigen::VectorXd& curvature,
                        std::vector<int>& quarters, Eigen::VectorXd& theta, std::vector<int>& period_jump,
                        const ConeSpacingOptions& options) {
  std::vector<char> failed(mesh.n_vertices(), 0);
  int moved = 0;
  for (bool progress = true; progress;) {
    progress = false;
    for (const ClosePair& pair : close_cone_pairs(mesh, curvature, cones_of(quarters), 1.0, options.spacing)) {
      if (pair.forced) continue;
      for (int a : {pair.a, pair.b}) {
        if (failed[a]) continue;
        if (move_cone_away(mesh, kappa, weights, fixed, a, quarters, theta, period_jump, options)) {
          progress = true;
          break;
        }
        failed[a] = 1;
      }
      if (progress) break;
    }
    moved += progress ? 1 : 0;
  }
  return moved;
}

}  // namespace

ConeSpacingResult cancel_close_cone_pairs(const TriMesh& mesh, const Eigen::VectorXd& kappa,
                                          const Eigen::VectorXd& weights, const std::vector<char>& fixed,
                                          std::vector<int>& quarters, Eigen::VectorXd& theta,
                                          std::vector<int>& period_jump, const ConeSpacingOptions& options,
                                          const Eigen::VectorXd* curvature) {
  ConeSpacingResult out;
  if (!(options.spacing > 0)) return out;
  std::vector<char> used(mesh.n_vertices(), 0);
  for (const Pair& pair : close_pairs(mesh, fixed, quarters, options.spacing)) {
    if (used[pair.a] || used[pair.b]) continue;
    used[pair.a] = used[pair.b] = 1;
    ++out.pairs_found;
    const Reach r = dijkstra(mesh, fixed, {pair.a}, options.spacing, false);
    if (try_transfer(mesh, kappa, weights, fixed, r, pair.a, pair.b, 1, theta, period_jump, options)) {
      quarters[pair.a] -= 1;
      quarters[pair.b] += 1;
      ++out.pairs_cancelled;
    } else {
      ++out.pairs_kept;
    }
  }
  if (options.spread) out.cones_moved = spread_crowded_cones(mesh, kappa, weights, fixed, quarters, theta, period_jump, options);
  if (options.move_unforced && curvature) {
    out.unforced_moved = move_unforced_cones(mesh, kappa, weights, fixed, *curvature, quarters, theta, period_jump, options);
    out.cones_moved += out.unforced_moved;
  }
  return out;
}

NearestConeDistances nearest_cone_distances(const TriMesh& mesh, const std::vector<Singularity>& cones,
                                            double unit, double threshold) {
  NearestConeDistances out;
  if (cones.size() < 2 || !(unit > 0)) return out;
  std::vector<double> nearest(cones.size(), kInf);
  for (size_t i = 0; i < cones.size(); ++i)
    for (size_t j = i + 1; j < cones.size(); ++j) {
      const double d = (mesh.point(mesh.vertex_handle(cones[i].vertex)) -
                        mesh.point(mesh.vertex_handle(cones[j].vertex))).norm() / unit;
      nearest[i] = std::min(nearest[i], d);
      nearest[j] = std::min(nearest[j], d);
    }
  for (double d : nearest) out.below += d < threshold / unit ? 1 : 0;
  std::sort(nearest.begin(), nearest.end());
  out.min = nearest.front();
  const size_t m = nearest.size();
  out.median = m % 2 ? nearest[m / 2] : 0.5 * (nearest[m / 2 - 1] + nearest[m / 2]);
  return out;
}

std::vector<Singularity> cones_of(const std::vector<int>& quarters) {
  std::vector<Singularity> cones;
  for (size_t v = 0; v < quarters.size(); ++v)
    if (quarters[v] != 0) cones.push_back({static_cast<int>(v), quarters[v]});
  return cones;
}

bool curvature_forces(int cluster_quarters, double curvature_quarters) {
  if (cluster_quarters == 0) return false;
  const int sign = cluster_quarters > 0 ? 1 : -1;
  return std::lround(sign * curvature_quarters) >= std::abs(cluster_quarters);
}

std::vector<ClosePair> close_cone_pairs(const TriMesh& mesh, const Eigen::VectorXd& curvature,
                                        const std::vector<Singularity>& cones, double unit, double threshold) {
  std::vector<ClosePair> out;
  if (cones.size() < 2 || !(unit > 0) || !(threshold > 0)) return out;
  std::vector<int> quarters(mesh.n_vertices(), 0);
  for (const Singularity& c : cones) quarters[c.vertex] = c.quarters;
  std::vector<std::pair<int, int>> pairs;
  for (const Singularity& c : cones) {
    int best = -1;
    double best_d = kInf;
    for (const Singularity& o : cones)
      if (o.vertex != c.vertex && distance(mesh, c.vertex, o.vertex) < best_d) {
        best_d = distance(mesh, c.vertex, o.vertex);
        best = o.vertex;
      }
    if (best >= 0 && best_d < threshold) pairs.push_back(std::minmax(c.vertex, best));
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (const auto& [a, b] : pairs) {
    ClosePair p;
    p.a = a;
    p.b = b;
    p.distance = distance(mesh, a, b) / unit;
    p.quarters = quarters[a] + quarters[b];
    const Reach r = dijkstra(mesh, {}, {a, b}, threshold, true);
    double k = 0;
    for (auto v : mesh.vertices()) {
      if (!(r.dist[v.idx()] < kInf)) continue;
      k += curvature[v.idx()];
      if (quarters[v.idx()] != 0) {
        p.cluster_quarters += quarters[v.idx()];
        ++p.cluster_cones;
      }
    }
    p.curvature_quarters = k / (M_PI / 2);
    p.forced = curvature_forces(p.cluster_quarters, p.curvature_quarters);
    out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const ClosePair& x, const ClosePair& y) {
    return std::tie(x.distance, x.a, x.b) < std::tie(y.distance, y.a, y.b);
  });
  return out;
}

}  // namespace lq

