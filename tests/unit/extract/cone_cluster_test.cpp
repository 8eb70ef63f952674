// Tests of lq::extract_quads where the rounding put mesh vertices next to a cone (or on a flat
// grid) onto one integer point or onto neighbouring ones, leaving zero-area and flipped triangles
// there: the map's image is unchanged, so the known answer is the quad grid of the unperturbed map.
#include "lq/extract/extract_quads.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "lq/mesh/mesh_from_soup.h"
#include "test_meshes.h"

namespace lq {
namespace {

// Topology of a polygon mesh, counted here independently of lq_metrics.
struct Topo {
  int V = 0, E = 0, F = 0, boundary_edges = 0, bad_edges = 0;
  std::map<int, int> face_sizes;
  int euler() const { return V - E + F; }
};
Topo topo(const QuadMesh& q) {
  Topo t;
  t.V = int(q.vertices.rows());
  t.F = int(q.faces.size());
  std::map<std::pair<int, int>, int> undirected, directed;
  for (const auto& f : q.faces) {
    ++t.face_sizes[int(f.size())];
    for (size_t i = 0; i < f.size(); ++i) {
      const int a = f[i], b = f[(i + 1) % f.size()];
      ++undirected[std::minmax(a, b)];
      ++directed[{a, b}];
    }
  }
  t.E = int(undirected.size());
  for (const auto& [e, n] : undirected) t.boundary_edges += n == 1, t.bad_edges += n > 2;
  for (const auto& [e, n] : directed) t.bad_edges += n > 1;
  return t;
}

Parametrization moved(const TriMesh& mesh, Parametrization P, const std::map<int, Eigen::Vector2d>& uv) {
  for (auto f : mesh.faces()) {
    int k = 0;
    for (auto v : mesh.fv_range(f)) {
      auto it = uv.find(v.idx());
      if (it != uv.end()) P.corner_uv(f.idx(), 2 * k) = it->second.x(), P.corner_uv(f.idx(), 2 * k + 1) = it->second.y();
      ++k;
    }
  }
  return P;
}
int flipped(const Parametrization& P) {
  int n = 0;
  for (Eigen::Index f = 0; f < P.corner_uv.rows(); ++f) {
    const auto r = P.corner_uv.row(f);
    n += (r(2) - r(0)) * (r(5) - r(1)) - (r(4) - r(0)) * (r(3) - r(1)) < 0;
  }
  return n;
}


// An 8 by 8 grid of the unit square mapped onto [0,4]^2: mesh vertices every half grid unit, the
// even ones on integer points; the extraction is the 4 by 4 quad grid.
Parametrization half_unit_grid(const TriMesh& mesh, int n) {
  Parametrization P;
  P.corner_uv.resize(Eigen::Index(mesh.n_faces()), 6);
  for (auto f : mesh.faces()) {
    int k = 0;
    for (auto v : mesh.fv_range(f)) {
      const auto p = mesh.point(v);
      P.corner_uv(f.idx(), 2 * k) = 0.5 * n * p[0], P.corner_uv(f.idx(), 2 * k + 1) = 0.5 * n * p[1];
      ++k;
    }
  }
  return P;
}

// The known answer of a fan of k sectors of K by K quads (test::make_cone_fan): all quads, an open disk.
void expect_fan_quads(const QuadMesh& q, const ExtractStats& st, int k, int K, const std::string& name) {
  Topo t = topo(q);
  EXPECT_EQ(t.face_sizes[4], k * K * K) << name;
  EXPECT_EQ(t.F, k * K * K) << name;
  EXPECT_EQ(t.boundary_edges, 2 * k * K) << name;
  EXPECT_EQ(t.bad_edges, 0) << name;
  EXPECT_EQ(t.euler(), 1) << name;
  EXPECT_EQ(st.singular_vertices, 1) << name;
}

// The vertex of sector i of a fan at (a, b) mesh steps from the centre, moved to (u,v) in that
// sector's chart.
std::map<int, Eigen::Vector2d> fan_moves(const test::ConeFan& fan, const std::vector<std::array<int, 5>>& m) {
  std::map<int, Eigen::Vector2d> out;
  for (const auto& [i, a, b, u, v] : m) out[fan.interior.at({i, a * 100 + b})] = Eigen::Vector2d(u, v);
  return out;
}

// Next to a valence-3 cone, two mesh vertices rounded onto one integer point of the cone's ray
// (no triangle flips; four become zero-area): a trace arriving there passes corners of zero
// angle, so neither its face nor the two next to it around the vertex own the reverse direction.
// It finds its slot further round the fan; without that search the reverse edge is unmatched and
// two quads open up.
TEST(ConeCluster, TraceThroughZeroAreaCornersFindsItsSlotInTheFan) {
  const int k = 3, K = 2;
  const test::ConeFan fan = test::make_cone_fan(k, K, 4);
  const Parametrization P = moved(fan.mesh, fan.param, fan_moves(fan, {{0, 1, 1, 0, 1}, {0, 1, 2, 0, 1}}));
  ASSERT_EQ(flipped(P), 0);
  ExtractStats st;
  const QuadMesh q = extract_quads(fan.mesh, P, {}, {}, &st);
  EXPECT_GT(st.degenerate_faces, 0);
  EXPECT_EQ(st.unmatched_half_edges, 0);
  expect_fan_quads(q, st, k, K, "fan");

  // The same on a flat grid: two half-unit vertices rounded onto the integer point (2,1).
  const int n = 8;
  const TriMesh grid = test::make_grid(n, n);
  const auto at = [&](int i, int j) { return j * (n + 1) + i; };
  const Parametrization G = moved(grid, half_unit_grid(grid, n), {{at(3, 2), {2, 1}}, {at(3, 3), {2, 1}}});
  ASSERT_EQ(flipped(G), 0);
  ExtractStats sg;
  Topo t = topo(extract_quads(grid, G, {}, {}, &sg));
  EXPECT_EQ(sg.unmatched_half_edges, 0);
  EXPECT_EQ(t.face_sizes[4], 16);
  EXPECT_EQ(t.F, 16);
  EXPECT_EQ(t.V, 25);
  EXPECT_EQ(t.boundary_edges, 16);
  EXPECT_EQ(t.bad_edges, 0);
}

// Next to a valence-3 cone, one vertex rounded onto the cone's ray and its neighbour onto the
// diagonal point (1,1) (one triangle flips): two grid points then reach one ray of a third one at
// the same (u,v), copies of one point that no trace of zero length joins. Joined as a shared
// arrival, the fan comes out whole; without the join two quads open up.
TEST(ConeCluster, GridPointsWhoseTracesEndInOneSlotAreJoinedAsCopies) {
  const int k = 3, K = 2;
  const test::ConeFan fan = test::make_cone_fan(k, K, 4);
  const Parametrization P = moved(fan.mesh, fan.param, fan_moves(fan, {{0, 1, 1, 0, 1}, {0, 1, 2, 1, 1}}));
  ASSERT_EQ(flipped(P), 1);
  ExtractStats st;
  const QuadMesh q = extract_quads(fan.mesh, P, {}, {}, &st);
  EXPECT_EQ(st.shared_arrival_joins, 1);
  EXPECT_EQ(st.rejected_far_joins, 0);
  expect_fan_quads(q, st, k, K, "fan");
  // The same join on the other sectors (the cone's charts differ by quarter turns).
  for (int i = 1; i < k; ++i) {
    const Parametrization Pi = moved(fan.mesh, fan.param, fan_moves(fan, {{i, 1, 1, 0, 1}, {i, 1, 2, 1, 1}}));
    ExtractStats si;
    const QuadMesh qi = extract_quads(fan.mesh, Pi, {}, {}, &si);
    EXPECT_EQ(si.shared_arrival_joins, 1) << "sector " << i;
    expect_fan_quads(qi, si, k, K, "sector " + std::to_string(i));
  }
}

// The shared-arrival join is guarded by the copy distance: the two copies lie within s (they are
// one point the map squashed), and with a bound below their distance the join is refused and
// counted, so the guard is what decides.
TEST(ConeCluster, SharedArrivalJoinsOnlyCopiesWithinTheCopyDistance) {
  const int k = 3, K = 2;
  const test::ConeFan fan = test::make_cone_fan(k, K, 4);
  const Parametrization P = moved(fan.mesh, fan.param, fan_moves(fan, {{0, 1, 1, 0, 1}, {0, 1, 2, 1, 1}}));
  ExtractStats st;
  extract_quads(fan.mesh, P, {}, {}, &st);
  ASSERT_EQ(st.shared_arrival_joins, 1);
  EXPECT_GT(st.max_copy_distance_found, 0.0);
  EXPECT_LE(st.max_copy_distance_found, st.grid_unit);
  ExtractOptions tight;
  tight.max_copy_distance = 0.5 * st.max_copy_distance_found / st.grid_unit;
  ExtractStats sr;
  const QuadMesh q = extract_quads(fan.mesh, P, tight, {}, &sr);
  EXPECT_EQ(sr.shared_arrival_joins, 0);
  EXPECT_GE(sr.rejected_far_joins, 1);
  EXPECT_LT(topo(q).face_sizes[4], k * K * K);
}

// A vertex next to a valence-3 cone rounded two grid units out (two triangles flip), and near a
// valence-6 cone two vertices rounded onto neighbouring integer points (one flips): the fold
// copies that get unified leave a grid point with two neighbouring edges to the one unified
// point, which bound no surface (the quad between them collapsed). They are one edge; kept as
// two, the face cycle there does not close and the fan loses a quad.
TEST(ConeCluster, TwoEdgesOfAPointToOneCopySetAreOneEdge) {
  struct Case {
    int k;
    std::vector<std::array<int, 5>> moves;
    int flips;
  };
  for (const Case& c : {Case{3, {{2, 2, 1, 1, 2}}, 2}, Case{6, {{1, 2, 3, 0, 1}, {1, 1, 2, 1, 1}}, 1}}) {
    const int K = 2;
    const test::ConeFan fan = test::make_cone_fan(c.k, K, 4);
    const Parametrization P = moved(fan.mesh, fan.param, fan_moves(fan, c.moves));
    const std::string name = "k=" + std::to_string(c.k);
    ASSERT_EQ(flipped(P), c.flips) << name;
    ExtractStats st;
    const QuadMesh q = extract_quads(fan.mesh, P, {}, {}, &st);
    EXPECT_EQ(st.parallel_edges_joined, 1) << name;
    EXPECT_GT(st.merged_grid_points, 0) << name;
    expect_fan_quads(q, st, c.k, K, name);
  }
}

// Two mesh vertices rounded onto the integer point (2,1) of a flat grid, the first of them (the
// copy whose position the angles are taken around) placed 1.5 grid units off to the side in 3-D:
// the angles of the unified point's four edges around it come out in the wrong cyclic order and
// pinch three quads into one cycle. The order that closes all four quads is taken instead.
TEST(ConeCluster, UnifiedPointOffToOneSideGetsTheOrderThatClosesItsQuads) {
  const int n = 8;
  const auto at = [&](int i, int j) { return j * (n + 1) + i; };
  for (const double offset : {0.0, -0.375}) {
    TriMesh mesh = test::make_grid(n, n);
    const Parametrization P = moved(mesh, half_unit_grid(mesh, n), {{at(3, 2), {2, 1}}, {at(3, 3), {2, 1}}});
    auto p = mesh.point(VertexHandle(at(3, 2)));
    p[0] += offset;
    mesh.set_point(VertexHandle(at(3, 2)), p);
    ExtractStats st;
    Topo t = topo(extract_quads(mesh, P, {}, {}, &st));
    const std::string name = "offset " + std::to_string(offset);
    EXPECT_EQ(st.merged_grid_points, 2) << name;
    EXPECT_EQ(st.unified_orders_changed, offset == 0.0 ? 0 : 1) << name;
    EXPECT_EQ(t.face_sizes[4], 16) << name;
    EXPECT_EQ(t.F, 16) << name;
    EXPECT_EQ(t.V, 25) << name;
    EXPECT_EQ(t.boundary_edges, 16) << name;
    EXPECT_EQ(t.bad_edges, 0) << name;
  }
}

}  // namespace
}  // namespace lq
