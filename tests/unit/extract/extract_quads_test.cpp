// Tests of lq::extract_quads on hand-made integer-grid maps with known quad meshes.
#include "lq/extract/extract_quads.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "lq/extract/extraction_warnings.h"
#include "lq/mesh/mesh_from_soup.h"
#include "lq/util/errors.h"
#include "cube_sides.h"
#include "test_meshes.h"

namespace lq {
namespace {

using UvFunction = std::function<Eigen::Vector2d(const Eigen::Vector3d& p, int face)>;

// Corner (u,v) from a function of the corner's position (and face, to pick the side of a seam).
Parametrization make_param(const TriMesh& mesh, const UvFunction& uv) {
  Parametrization P;
  P.corner_uv.resize(Eigen::Index(mesh.n_faces()), 6);
  P.seam.assign(mesh.n_edges(), 0);
  P.flipped.assign(mesh.n_faces(), 0);
  for (auto f : mesh.faces()) {
    int k = 0;
    for (auto v : mesh.fv_range(f)) {
      const Eigen::Vector2d w = uv(to_eigen(mesh.point(v)), f.idx());
      P.corner_uv(f.idx(), 2 * k) = w.x();
      P.corner_uv(f.idx(), 2 * k + 1) = w.y();
      ++k;
    }
  }
  // Seams where the two sides disagree (only informative: extraction derives transitions).
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) {
      P.seam[e.idx()] = 1;
      continue;
    }
    auto h = mesh.halfedge_handle(e, 0);
    const int f = mesh.face_handle(h).idx(), g = mesh.opposite_face_handle(h).idx();
    auto corner = [&](int face, VertexHandle v) {
      int k = 0;
      for (auto w : mesh.fv_range(FaceHandle(face))) {
        if (w == v) return k;
        ++k;
      }
      return -1;
    };
    const auto a = mesh.from_vertex_handle(h);
    const int kf = corner(f, a), kg = corner(g, a);
    if (P.corner_uv(f, 2 * kf) != P.corner_uv(g, 2 * kg) || P.corner_uv(f, 2 * kf + 1) != P.corner_uv(g, 2 * kg + 1))
      P.seam[e.idx()] = 1;
  }
  return P;
}

// Topology of a polygon mesh, computed here independently of lq_metrics.
struct Topo {
  int V = 0, E = 0, F = 0, boundary_edges = 0, non_manifold_edges = 0;
  std::map<int, int> face_sizes;
  std::map<int, int> interior_valence;  // valence -> count, interior vertices only
  std::map<int, int> boundary_valence;
  int euler() const { return V - E + F; }
};
Topo topo(const QuadMesh& q) {
  Topo t;
  t.V = int(q.vertices.rows());
  t.F = int(q.faces.size());
  std::map<std::pair<int, int>, int> edges;
  std::map<std::pair<int, int>, int> directed;
  for (const auto& f : q.faces) {
    ++t.face_sizes[int(f.size())];
    for (size_t i = 0; i < f.size(); ++i) {
      const int a = f[i], b = f[(i + 1) % f.size()];
      ++edges[std::minmax(a, b)];
      ++directed[{a, b}];
    }
  }
  t.E = int(edges.size());
  std::vector<int> valence(t.V, 0);
  std::vector<char> on_boundary(t.V, 0);
  for (const auto& [e, n] : edges) {
    ++valence[e.first];
    ++valence[e.second];
    if (n == 1) ++t.boundary_edges, on_boundary[e.first] = on_boundary[e.second] = 1;
    if (n > 2) ++t.non_manifold_edges;
  }
  for (const auto& [e, n] : directed)
    if (n > 1) ++t.non_manifold_edges;  // inconsistent orientation
  for (int v = 0; v < t.V; ++v) ++(on_boundary[v] ? t.boundary_valence : t.interior_valence)[valence[v]];
  return t;
}

std::string describe(const ExtractStats& s) {
  std::ostringstream o;
  o << "gp v/e/f " << s.grid_points_on_vertices << "/" << s.grid_points_on_edges << "/" << s.grid_points_in_faces
    << " flipped " << s.flipped_faces << " traced " << s.traced_half_edges << " dead " << s.dead_end_traces
    << " lost " << s.lost_grid_points << " zero " << s.zero_length_edges << " merged " << s.merged_grid_points
    << " folded " << s.folded_copies << " far " << s.rejected_far_joins << " unmatched " << s.unmatched_half_edges << " missing " << s.missing_face_cycles << " bloops "
    << s.boundary_loops << " degen " << s.degenerate_cycles << " sizes:";
  for (auto [k, n] : s.faces_by_size) o << " " << k << "x" << n;
  return o.str();
}

// Face sets compared after matching vertices by position (order and rotation insensitive).
::testing::AssertionResult same_quads(const QuadMesh& a, const QuadMesh& b, double tol) {
  if (a.faces.size() != b.faces.size())
    return ::testing::AssertionFailure() << "face counts " << a.faces.size() << " vs " << b.faces.size();
  if (a.vertices.rows() != b.vertices.rows())
    return ::testing::AssertionFailure() << "vertex counts " << a.vertices.rows() << " vs " << b.vertices.rows();
  std::vector<int> map(a.vertices.rows(), -1);
  for (Eigen::Index i = 0; i < a.vertices.rows(); ++i) {
    double best = 1e300;
    for (Eigen::Index j = 0; j < b.vertices.rows(); ++j) {
      const double d = (a.vertices.row(i) - b.vertices.row(j)).norm();
      if (d < best) best = d, map[i] = int(j);
    }
    if (best > tol)
      return ::testing::AssertionFailure() << "vertex " << i << " at " << a.vertices.row(i) << " has no partner within "
                                           << tol << " (closest " << best << ")";
  }
  auto canon = [](std::vector<int> f) {
    auto it = std::min_element(f.begin(), f.end());
    std::rotate(f.begin(), it, f.end());
    return f;
  };
  std::set<std::vector<int>> fb;
  for (const auto& f : b.faces) fb.insert(canon(f));
  for (const auto& f : a.faces) {
    std::vector<int> g;
    for (int v : f) g.push_back(map[v]);
    if (!fb.count(canon(g))) return ::testing::AssertionFailure() << "a face of the first mesh is not in the second";
  }
  return ::testing::AssertionSuccess();
}

// Every output face is counter-clockwise as seen from +z (flat meshes).
bool all_ccw_in_plane(const QuadMesh& q) {
  for (const auto& f : q.faces) {
    double area = 0;
    for (size_t i = 0; i < f.size(); ++i) {
      const auto a = q.vertices.row(f[i]), b = q.vertices.row(f[(i + 1) % f.size()]);
      area += a.x() * b.y() - a.y() * b.x();
    }
    if (area <= 0) return false;
  }
  return true;
}

struct GridCase {
  const char* name;
  int nx, ny;     // mesh resolution
  int n, m;       // quads along x and y
  bool rotate90;  // apply a 90-degree rotation and an integer shift to the map
};

class GridExtract : public ::testing::TestWithParam<GridCase> {};

TEST_P(GridExtract, GivesExactlyNByMQuads) {
  const GridCase c = GetParam();
  const TriMesh mesh = test::make_grid(c.nx, c.ny);
  const Parametrization P = make_param(mesh, [&](const Eigen::Vector3d& p, int) {
    Eigen::Vector2d w(p.x() * c.n, p.y() * c.m);
    if (c.rotate90) w = Eigen::Vector2d(-w.y() + 7, w.x() - 3);
    return w;
  });
  ExtractStats st;
  const QuadMesh q = extract_quads(mesh, P, {}, {}, &st);
  Topo t = topo(q);
  EXPECT_EQ(t.face_sizes[4], c.n * c.m) << c.name << ": " << describe(st);
  EXPECT_EQ(t.F, c.n * c.m) << c.name;
  EXPECT_EQ(t.V, (c.n + 1) * (c.m + 1)) << c.name;
  EXPECT_EQ(t.boundary_edges, 2 * (c.n + c.m)) << c.name;
  EXPECT_EQ(t.non_manifold_edges, 0) << c.name;
  EXPECT_EQ(t.euler(), 1) << c.name;
  EXPECT_EQ(st.boundary_loops, 1) << c.name;
  EXPECT_EQ(st.missing_face_cycles, 0) << c.name << ": " << describe(st);
  EXPECT_EQ(st.unmatched_half_edges, 0) << c.name;
  EXPECT_EQ(st.dead_end_traces, 0) << c.name;
  EXPECT_TRUE(all_ccw_in_plane(q)) << c.name;
  // Vertices sit on the exact grid of the square.
  for (Eigen::Index i = 0; i < q.vertices.rows(); ++i) {
    const double x = q.vertices(i, 0) * c.n, y = q.vertices(i, 1) * c.m;
    EXPECT_NEAR(x, std::round(x), 1e-9) << c.name << " vertex " << i;
    EXPECT_NEAR(y, std::round(y), 1e-9) << c.name << " vertex " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Squares, GridExtract,
                         ::testing::Values(GridCase{"vertices_on_grid", 8, 8, 4, 4, false},     // gp on vertices
                                           GridCase{"points_on_edges", 8, 8, 4, 3, false},     // x on vertices, y on edges
                                           GridCase{"generic", 8, 8, 3, 5, false},             // gp inside faces
                                           GridCase{"coarse_mesh", 2, 3, 7, 6, false},         // many gp per face
                                           GridCase{"rotated_shifted", 8, 8, 3, 5, true},      // seam-free 90 deg map
                                           GridCase{"one_to_one", 5, 4, 5, 4, false}),         // gp = every vertex
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ExtractQuads, TiltedGridReportsMissingElementsAtTheUnalignedBoundary) {
  // A map rotated by 30 degrees: the boundary is not on iso-lines, so quads near it are missing.
  const TriMesh mesh = test::make_grid(16, 16);
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6), scale = 6.0;
  const Parametrization P = make_param(mesh, [&](const Eigen::Vector3d& p, int) {
    return Eigen::Vector2d(scale * (c * p.x() - s * p.y()) + 0.31, scale * (s * p.x() + c * p.y()) + 0.17);
  });
  ExtractStats st;
  const QuadMesh q = extract_quads(mesh, P, {}, {}, &st);
  Topo t = topo(q);
  EXPECT_EQ(t.face_sizes[4], t.F) << describe(st);
  EXPECT_EQ(t.non_manifold_edges, 0);
  EXPECT_GT(st.missing_face_cycles, 0);
  EXPECT_GT(st.dead_end_traces, 0);
  // Every unit cell entirely inside the rotated square is a quad: at least area - perimeter cells.
  EXPECT_LE(t.F, 36);
  EXPECT_GE(t.F, 36 - 4 * 6 - 4);
  EXPECT_TRUE(all_ccw_in_plane(q));
}

// Move the (u,v) of one interior vertex so that triangles of its one-ring flip.
Parametrization with_moved_vertex(const TriMesh& mesh, Parametrization P, int vertex, Eigen::Vector2d uv) {
  for (auto f : mesh.faces()) {
    int k = 0;
    for (auto v : mesh.fv_range(f)) {
      if (v.idx() == vertex) P.corner_uv(f.idx(), 2 * k) = uv.x(), P.corner_uv(f.idx(), 2 * k + 1) = uv.y();
      ++k;
    }
  }
  return P;
}

int count_flipped(const TriMesh& mesh, const Parametrization& P) {
  int n = 0;
  for (auto f : mesh.faces()) {
    const auto r = P.corner_uv.row(f.idx());
    const double a = (r(2) - r(0)) * (r(5) - r(1)) - (r(4) - r(0)) * (r(3) - r(1));
    n += a < 0;
  }
  return n;
}

struct FoldCase {
  const char* name;
  int i, j;      // grid vertex whose (u,v) moves
  double u, v;   // its new (u,v)
};
class FoldExtract : public ::testing::TestWithParam<FoldCase> {};

TEST_P(FoldExtract, FoldOverCancelsOut) {
  const FoldCase fc = GetParam();
  const int n = 8;
  const TriMesh mesh = test::make_grid(n, n);
  const Parametrization P0 = make_param(mesh, [&](const Eigen::Vector3d& p, int) { return Eigen::Vector2d(3 * p.x(), 3 * p.y()); });
  const int vertex = fc.j * (n + 1) + fc.i;
  const Parametrization P1 = with_moved_vertex(mesh, P0, vertex, {fc.u, fc.v});
  ASSERT_GT(count_flipped(mesh, P1), 0) << fc.name << ": the test needs flipped triangles";
  ExtractStats s0, s1;
  const QuadMesh q0 = extract_quads(mesh, P0, {}, {}, &s0);
  const QuadMesh q1 = extract_quads(mesh, P1, {}, {}, &s1);
  EXPECT_EQ(int(q0.faces.size()), 9);
  EXPECT_GT(s1.flipped_faces, 0);
  EXPECT_TRUE(same_quads(q1, q0, 0.5 / 3)) << fc.name << ": " << describe(s1);
  std::printf("[ info ] %s: %s\n", fc.name, describe(s1).c_str());
  if (s1.zero_length_edges > 0) {  // without unification the fold's copies stay apart
    ExtractOptions raw;
    raw.merge_fold_copies = false;
    ExtractStats s2;
    const QuadMesh q2 = extract_quads(mesh, P1, raw, {}, &s2);
    EXPECT_EQ(s2.merged_grid_points, 0) << fc.name;
    // The zero-length edges remain: as extra vertices, non-quad faces or dropped 2-cycles.
    EXPECT_TRUE(!same_quads(q2, q0, 0.5 / 3) || s2.degenerate_cycles > 0) << fc.name << ": " << describe(s2);
  }
  Topo t = topo(q1);
  EXPECT_EQ(t.non_manifold_edges, 0) << fc.name;
  EXPECT_EQ(t.boundary_edges, 12) << fc.name;
  EXPECT_LE(s1.max_copy_distance_found, 1.0 / 3) << fc.name;
  EXPECT_FALSE(s1.fold_merging_fell_back) << fc.name;
}

INSTANTIATE_TEST_SUITE_P(
    Folds, FoldExtract,
    ::testing::Values(FoldCase{"iso_lines_through_fold", 3, 3, 0.6, 1.0},   // no grid point in the fold
                      FoldCase{"grid_point_in_fold", 1, 3, 1.3, 1.0},       // (1,1) covered three times
                      FoldCase{"fold_across_corner", 2, 2, 1.2, 1.25},     // near the grid point (1,1)
                      FoldCase{"fold_over_vertex_point", 3, 4, 1.3, 1.9},  // moved onto a grid line's side
                      FoldCase{"deep_fold", 4, 4, 0.7, 0.6},                // flips half the one-ring
                      FoldCase{"wider_fold", 1, 4, 2.9, 1.6}),              // needs edge folding
    [](const auto& info) { return std::string(info.param.name); });


// A fold that drags a vertex 1.9 grid units (s = 1/3) over the regular sheet: the traced edges
// leaving the fold's copy set with one label end at grid points 1.35 s apart in 3-D, on the
// regular sheet and inside the fold. Joining them (as the unguarded Stallings folding did) would
// glue points of the surface more than s apart; the guard refuses, the result stays manifold and
// the uncancelled part is one hexagon.
Parametrization wide_fold(const TriMesh& mesh) {
  const Parametrization P0 =
      make_param(mesh, [&](const Eigen::Vector3d& p, int) { return Eigen::Vector2d(3 * p.x(), 3 * p.y()); });
  return with_moved_vertex(mesh, P0, 3 * 9 + 1, {2.3, 1.0});
}

TEST(ExtractQuads, FoldMergingNeverJoinsPointsFartherApartThanS) {
  const TriMesh mesh = test::make_grid(8, 8);
  const Parametrization P = wide_fold(mesh);
  ExtractStats st;
  const QuadMesh q = extract_quads(mesh, P, {}, {}, &st);
  EXPECT_NEAR(st.grid_unit, 1.0 / 3, 1e-12) << "the grid unit estimated from the map";
  EXPECT_GE(st.rejected_far_joins, 1) << describe(st);
  EXPECT_EQ(st.folded_copies, 0) << describe(st);
  EXPECT_LE(st.max_copy_distance_found, 1.0 / 3);
  Topo t = topo(q);
  EXPECT_EQ(t.non_manifold_edges, 0);
  // The copy left unjoined keeps a single traced edge, a spike into the quad around it, which
  // keep_manifold takes out: all quads.
  EXPECT_EQ(st.spikes_removed, 1) << describe(st);
  EXPECT_EQ(t.face_sizes[4], 9) << describe(st);
  EXPECT_EQ(t.face_sizes.size(), 1u) << describe(st);
  // The same map with the bound lifted: the far ends are joined (what the guard prevents).
  ExtractOptions loose;
  loose.max_copy_distance = 10;
  loose.max_fold_share = 1.0;  // 2 joins of 20 grid points is a runaway by the default share
  ExtractStats sl;
  extract_quads(mesh, P, loose, {}, &sl);
  EXPECT_GE(sl.folded_copies, 1) << describe(sl);
  EXPECT_GT(sl.max_copy_distance_found, 1.0 / 3) << describe(sl);
}

TEST(ExtractQuads, RunawayFoldMergingIsUndoneAndReported) {
  const TriMesh mesh = test::make_grid(8, 8);
  const Parametrization P = wide_fold(mesh);
  ExtractOptions loose;
  loose.max_copy_distance = 10;
  loose.max_fold_share = 1.0;
  ExtractStats s_guarded;
  const QuadMesh guarded = extract_quads(mesh, P, {}, {}, &s_guarded);
  // Too many joins for the share allowed, and too few rounds to finish: both undo all fold joins.
  ExtractOptions share = loose, rounds = loose;
  share.max_fold_share = 0.0;
  rounds.max_fold_rounds = 1;
  for (const ExtractOptions& o : {share, rounds}) {
    ExtractStats st;
    const QuadMesh q = extract_quads(mesh, P, o, {}, &st);
    EXPECT_TRUE(st.fold_merging_fell_back) << describe(st);
    EXPECT_EQ(st.fold_merging_too_many, o.max_fold_share == 0.0);
    EXPECT_EQ(st.fold_merging_capped, o.max_fold_rounds == 1);
    EXPECT_EQ(st.folded_copies, 0);
    EXPECT_TRUE(same_quads(q, guarded, 1e-9)) << "the fall-back is the result without fold joins";
    const std::vector<std::string> w = extraction_warnings(st, {int(q.faces.size()), 1, 12, true, 0, 0, false});
    EXPECT_TRUE(std::any_of(w.begin(), w.end(), [](const std::string& m) { return m.find("fold merging ran away") != std::string::npos; }));
  }
}

// Face cycles longer than max_face_size are dropped, counted, and their positions kept: here every
// cell of a 3 by 2 grid is "too long" for a limit of 3, so each centre is reported.
TEST(ExtractQuads, TooLongFaceCyclesAreSkippedWithTheirPositions) {
  const TriMesh mesh = test::make_grid(6, 4);
  const Parametrization P = make_param(mesh, [](const Eigen::Vector3d& p, int) { return Eigen::Vector2d(3 * p.x(), 2 * p.y()); });
  ExtractOptions o;
  o.max_face_size = 3;
  ExtractStats st;
  const QuadMesh q = extract_quads(mesh, P, o, {}, &st);
  EXPECT_TRUE(q.faces.empty());
  EXPECT_EQ(st.oversized_cycles, 6);
  ASSERT_EQ(st.unclosed_face_positions.size(), 6u);
  std::set<std::pair<long, long>> centres;
  for (const auto& c : st.unclosed_face_positions) centres.insert({std::lround(c.x() * 6), std::lround(c.y() * 4)});
  EXPECT_EQ(centres, (std::set<std::pair<long, long>>{{1, 1}, {3, 1}, {5, 1}, {1, 3}, {3, 3}, {5, 3}}));
  const std::vector<std::string> w = extraction_warnings(st, {0, 0, 0, true, 0, 0, false});
  ASSERT_FALSE(w.empty());
  EXPECT_NE(w[0].find("6 face cycles could not be closed (6 of them too long"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("(0.166667, 0.25, 0)"), std::string::npos) << w[0];
}

// A mesh edge collapsed onto an integer point (lq-param rounds two adjacent +1/4 cones onto one
// grid point, bumpy_small_2k at 0.05): both ends are vertex grid points at the same (u,v) and no
// trace joins them, since a zero-length edge lies in no direction. They must become one vertex;
// before the fix each end kept a single dangling edge inside an 8-gon.
TEST(ExtractQuads, EdgeCollapsedOntoAGridPointGivesOneVertex) {
  const int n = 8;
  const TriMesh mesh = test::make_grid(n, n);
  // Grid vertices every half unit in (u,v): even (i,j) are integer points, a 4 by 4 quad grid.
  const Parametrization P0 = make_param(mesh, [&](const Eigen::Vector3d& p, int) { return Eigen::Vector2d(0.5 * n * p.x(), 0.5 * n * p.y()); });
  for (const auto& [i, j] : std::vector<std::pair<int, int>>{{3, 2}, {2, 3}, {5, 4}, {4, 5}}) {
    // Move the half-integer vertex (i,j) onto its integer neighbour's (u,v): the edge between
    // them collapses, its two triangles become degenerate, nothing flips.
    const int a = (i % 2 == 1 ? j * (n + 1) + i - 1 : (j - 1) * (n + 1) + i);
    const Eigen::Vector2d uva(0.5 * (a % (n + 1)), 0.5 * (a / (n + 1)));
    const Parametrization P1 = with_moved_vertex(mesh, P0, j * (n + 1) + i, uva);
    const std::string name = "(" + std::to_string(i) + "," + std::to_string(j) + ")";
    ASSERT_EQ(count_flipped(mesh, P1), 0) << name;
    ExtractStats s0, s1;
    const QuadMesh q0 = extract_quads(mesh, P0, {}, {}, &s0);
    const QuadMesh q1 = extract_quads(mesh, P1, {}, {}, &s1);
    ASSERT_EQ(int(q0.faces.size()), 16);
    EXPECT_EQ(s1.degenerate_faces, 2) << name;
    EXPECT_EQ(s1.faces_by_size[4], 16) << name << ": " << describe(s1);
    EXPECT_EQ(s1.merged_grid_points, 1) << name;
    EXPECT_TRUE(same_quads(q1, q0, 0.5 / n)) << name << ": " << describe(s1);
    const Topo t = topo(q1);
    EXPECT_EQ(t.non_manifold_edges, 0) << name;
    EXPECT_EQ(t.boundary_edges, 16) << name;
  }
}

TEST(ExtractQuads, CylinderWithTranslationSeamGivesAClosedRing) {
  const int nu = 16, nv = 4, n = 5, m = 3;
  const TriMesh mesh = test::make_cylinder(1.0, 2.0, nu, nv);
  // u = n * angle / 2pi, cut along the generator at angle 0; faces touching it from below 2pi
  // take u = n there: the transition across the cut is a translation by (n, 0).
  Parametrization P = make_param(mesh, [&](const Eigen::Vector3d& p, int face) {
    double a = std::atan2(p.y(), p.x());
    if (a < -1e-9) a += 2 * M_PI;
    if (a < 1e-9) a = 0;
    Eigen::Vector2d w(n * a / (2 * M_PI), m * p.z() / 2.0);
    // Faces with a corner at angle > pi are on the "far" side of the cut.
    const auto fh = FaceHandle(face);
    bool far = false;
    for (auto v : mesh.fv_range(fh)) {
      const auto q = mesh.point(v);
      if (std::atan2(q[1], q[0]) < -1e-9) far = true;
    }
    if (far && a == 0) w.x() = n;
    return w;
  });
  int seams = 0;
  for (char c : P.seam) seams += c;
  ASSERT_GT(seams, 2 * nu);  // boundary edges plus the cut
  ExtractStats st;
  const QuadMesh q = extract_quads(mesh, P, {}, {}, &st);
  Topo t = topo(q);
  EXPECT_EQ(t.face_sizes[4], n * m) << describe(st);
  EXPECT_EQ(t.F, n * m);
  EXPECT_EQ(t.V, n * (m + 1));
  EXPECT_EQ(t.boundary_edges, 2 * n);
  EXPECT_EQ(t.non_manifold_edges, 0);
  EXPECT_EQ(t.euler(), 0);
  EXPECT_EQ(st.boundary_loops, 2);
  EXPECT_GT(st.seam_edges, 0);
  // All vertices on the cylinder.
  for (Eigen::Index i = 0; i < q.vertices.rows(); ++i)
    EXPECT_LT(std::abs(std::hypot(q.vertices(i, 0), q.vertices(i, 1)) - 1.0), 0.05) << "vertex " << i;
}

// Torus map (u,v) = (n theta + k phi, m phi) / 2pi, seams along theta = 0 and phi = 0.
Parametrization torus_param(const TriMesh& mesh, int nu, int nv, int n, int m, int k) {
  // Recover the grid indices (i,j) of each vertex from make_torus' vertex order: id = i * nv + j.
  Parametrization P;
  P.corner_uv.resize(Eigen::Index(mesh.n_faces()), 6);
  P.seam.assign(mesh.n_edges(), 0);
  P.flipped.assign(mesh.n_faces(), 0);
  for (auto f : mesh.faces()) {
    int is[3], js[3], c = 0;
    for (auto v : mesh.fv_range(f)) is[c] = v.idx() / nv, js[c] = v.idx() % nv, ++c;
    // Unwrap: a face spanning the cut has indices 0 and nu-1 (resp. nv-1).
    const bool wrap_i = *std::max_element(is, is + 3) == nu - 1 && *std::min_element(is, is + 3) == 0;
    const bool wrap_j = *std::max_element(js, js + 3) == nv - 1 && *std::min_element(js, js + 3) == 0;
    for (int c2 = 0; c2 < 3; ++c2) {
      const double i = is[c2] + (wrap_i && is[c2] == 0 ? nu : 0);
      const double j = js[c2] + (wrap_j && js[c2] == 0 ? nv : 0);
      P.corner_uv(f.idx(), 2 * c2) = n * i / nu + k * j / nv;
      P.corner_uv(f.idx(), 2 * c2 + 1) = m * j / nv;
    }
  }
  return P;
}

struct TorusCase {
  const char* name;
  int nu, nv, n, m, k;
};
class TorusExtract : public ::testing::TestWithParam<TorusCase> {};

TEST_P(TorusExtract, GivesGenusOneAllValenceFour) {
  const TorusCase c = GetParam();
  const TriMesh mesh = test::make_torus(2.0, 0.7, c.nu, c.nv);
  const Parametrization P = torus_param(mesh, c.nu, c.nv, c.n, c.m, c.k);
  ExtractStats st;
  const QuadMesh q = extract_quads(mesh, P, {}, {}, &st);
  Topo t = topo(q);
  EXPECT_EQ(t.face_sizes[4], c.n * c.m) << c.name << ": " << describe(st);
  EXPECT_EQ(t.F, c.n * c.m) << c.name;
  EXPECT_EQ(t.boundary_edges, 0) << c.name;
  EXPECT_EQ(t.non_manifold_edges, 0) << c.name;
  EXPECT_EQ(t.euler(), 0) << c.name;  // genus 1
  EXPECT_EQ(t.interior_valence[4], t.V) << c.name;
  EXPECT_EQ(st.missing_face_cycles + st.unmatched_half_edges + st.dead_end_traces, 0) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Tori, TorusExtract,
                         ::testing::Values(TorusCase{"aligned", 24, 12, 6, 3, 0},
                                           TorusCase{"coarse_generic", 24, 12, 5, 4, 0},
                                           TorusCase{"sheared", 30, 15, 6, 3, 1},
                                           TorusCase{"one_to_one", 12, 8, 12, 8, 0}),
                         [](const auto& info) { return std::string(info.param.name); });

// The cube: each side its own chart k*(p-o).(a, b); transitions across cube edges are rotations
// by multiples of 90 degrees plus integer translations; the 8 corners are valence-3 singularities.
TEST(ExtractQuads, CubeWithRotationSeamsHasEightValenceThreeCorners) {
  for (int k : {1, 2, 3}) {
    const TriMesh mesh = test::make_cube(4, 1.0);
    const auto& sides = test::cube_sides();
    auto side_of = [&](int face) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (auto v : mesh.fv_range(FaceHandle(face))) c += to_eigen(mesh.point(v)) / 3.0;
      for (int s = 0; s < 6; ++s) {
        const Eigen::Vector3d nrm = sides[s][1].cross(sides[s][2]);
        if (std::abs((c - sides[s][0]).dot(nrm)) < 1e-9) return s;
      }
      return -1;
    };
    const Parametrization P = make_param(mesh, [&](const Eigen::Vector3d& p, int face) {
      const auto& s = sides[side_of(face)];
      return Eigen::Vector2d(k * (p - s[0]).dot(s[1]), k * (p - s[0]).dot(s[2]));
    });
    ExtractStats st;
    const QuadMesh q = extract_quads(mesh, P, {}, {}, &st);
    Topo t = topo(q);
    EXPECT_EQ(t.face_sizes[4], 6 * k * k) << "k=" << k << ": " << describe(st);
    EXPECT_EQ(t.F, 6 * k * k) << "k=" << k;
    EXPECT_EQ(t.boundary_edges, 0) << "k=" << k;
    EXPECT_EQ(t.non_manifold_edges, 0) << "k=" << k;
    EXPECT_EQ(t.euler(), 2) << "k=" << k;
    EXPECT_EQ(t.interior_valence[3], 8) << "k=" << k;
    EXPECT_EQ(st.singular_vertices, 8) << "k=" << k;
    EXPECT_EQ(t.interior_valence[4], t.V - 8) << "k=" << k;
  }
}


// The fan of test::make_cone_fan: k sectors, each its own chart, the centre a cone of valence k.
struct FanCase {
  int k, K, r;  // sectors, quads per sector side, mesh squares per sector side
};
class FanExtract : public ::testing::TestWithParam<FanCase> {};

TEST_P(FanExtract, CentreGetsValenceK) {
  const auto [k, K, r] = GetParam();
  const test::ConeFan fan = test::make_cone_fan(k, K, r);
  const TriMesh& mesh = fan.mesh;
  const Parametrization& P = fan.param;
  ASSERT_EQ(mesh.n_faces(), size_t(2 * k * r * r));
  ExtractStats st;
  const QuadMesh q = extract_quads(mesh, P, {}, {}, &st);
  Topo t = topo(q);
  const std::string name = "k=" + std::to_string(k) + " K=" + std::to_string(K) + " r=" + std::to_string(r);
  EXPECT_EQ(st.singular_vertices, k % 4 == 0 ? 0 : 1) << name;
  EXPECT_EQ(t.face_sizes[4], k * K * K) << name << ": " << describe(st);
  EXPECT_EQ(t.F, k * K * K) << name;
  EXPECT_EQ(t.boundary_edges, 2 * k * K) << name;
  EXPECT_EQ(t.non_manifold_edges, 0) << name;
  EXPECT_EQ(t.euler(), 1) << name;
  int interior = 0;
  for (auto [val, cnt] : t.interior_valence) interior += cnt;
  if (K > 1 && k != 4) {
    EXPECT_EQ(t.interior_valence[k], 1) << name;
  }
  if (K > 1) {
    EXPECT_EQ(t.interior_valence[4] + (k != 4 ? 1 : 0), interior) << name;
  }
  // The centre is a vertex of valence k.
  int centre = -1;
  for (Eigen::Index i = 0; i < q.vertices.rows(); ++i)
    if (q.vertices.row(i).norm() < 1e-12) centre = int(i);
  ASSERT_GE(centre, 0) << name;
  std::set<int> nb;
  for (const auto& f : q.faces)
    for (size_t i = 0; i < f.size(); ++i)
      if (f[i] == centre) nb.insert(f[(i + 1) % f.size()]), nb.insert(f[(i + f.size() - 1) % f.size()]);
  EXPECT_EQ(int(nb.size()), k) << name;
}

INSTANTIATE_TEST_SUITE_P(Cones, FanExtract,
                         ::testing::Values(FanCase{3, 1, 2}, FanCase{3, 2, 3}, FanCase{4, 2, 2}, FanCase{5, 1, 1},
                                           FanCase{5, 2, 3}, FanCase{6, 3, 2}));

TEST(ExtractQuads, RejectsWrongShapes) {
  const TriMesh mesh = test::make_grid(2, 2);
  Parametrization P;
  P.corner_uv.resize(3, 6);
  EXPECT_THROW(extract_quads(mesh, P), InputError);
  P = make_param(mesh, [](const Eigen::Vector3d& p, int) { return Eigen::Vector2d(p.x(), p.y()); });
  P.corner_uv(0, 0) = std::nan("");
  EXPECT_THROW(extract_quads(mesh, P), InputError);
  // An edge length far too small: 1e10 grid cells.
  P = make_param(mesh, [](const Eigen::Vector3d& p, int) { return Eigen::Vector2d(1e5 * p.x(), 1e5 * p.y()); });
  EXPECT_THROW(extract_quads(mesh, P), InputError);
}

TEST(ExtractQuads, CancelsThroughProgress) {
  const TriMesh mesh = test::make_grid(4, 4);
  const Parametrization P = make_param(mesh, [](const Eigen::Vector3d& p, int) { return Eigen::Vector2d(2 * p.x(), 2 * p.y()); });
  EXPECT_THROW(extract_quads(mesh, P, {}, [](double, const std::string&) { return false; }), Cancelled);
}

TEST(ExtractQuads, RandomFoldsNeverCrash) {
  // Large random (u,v) noise: many fold-overs. Nothing may throw; all faces stay well formed.
  const TriMesh mesh = test::make_grid(12, 12);
  Parametrization P = make_param(mesh, [](const Eigen::Vector3d& p, int) { return Eigen::Vector2d(5 * p.x(), 5 * p.y()); });
  unsigned seed = 7;
  auto rnd = [&]() { seed = seed * 1103515245u + 12345u; return double((seed >> 8) & 0xFFFF) / 65535.0 - 0.5; };
  std::vector<Eigen::Vector2d> noise(mesh.n_vertices());
  for (auto& n : noise) n = Eigen::Vector2d(rnd(), rnd()) * 0.9;
  for (auto f : mesh.faces()) {
    int k = 0;
    for (auto v : mesh.fv_range(f)) {
      if (!mesh.is_boundary(v)) {
        P.corner_uv(f.idx(), 2 * k) += noise[v.idx()].x();
        P.corner_uv(f.idx(), 2 * k + 1) += noise[v.idx()].y();
      }
      ++k;
    }
  }
  ExtractStats st;
  QuadMesh q;
  EXPECT_NO_THROW(q = extract_quads(mesh, P, {}, {}, &st));
  EXPECT_GT(st.flipped_faces, 0);
  for (const auto& f : q.faces) {
    EXPECT_GE(f.size(), 3u);
    for (int v : f) EXPECT_LT(v, q.vertices.rows());
  }
}

TEST(ExtractQuads, LargeMapGivesEveryGridCell) {
  // 100k triangles, thousands of quads: every unit cell of the grid becomes one quad, without a
  // fold copy, a dropped face or an open boundary. (Its speed: build/tests/bench_extract.)
  const TriMesh mesh = test::make_grid(224, 224);
  for (double scale : {50.3, 160.3}) {
    const Parametrization P =
        make_param(mesh, [&](const Eigen::Vector3d& p, int) { return Eigen::Vector2d(scale * p.x(), scale * p.y()); });
    ExtractStats st;
    const QuadMesh q = extract_quads(mesh, P, {}, {}, &st);
    const int cells = int(scale);
    EXPECT_EQ(int(q.faces.size()), cells * cells) << "scale " << scale << ": " << describe(st);
    EXPECT_EQ(int(q.vertices.rows()), (cells + 1) * (cells + 1)) << "scale " << scale << ": " << describe(st);
    for (size_t f = 0; f < q.faces.size(); ++f)
      ASSERT_EQ(q.faces[f].size(), 4u) << "scale " << scale << ": face " << f;
  }
}

}  // namespace
}  // namespace lq
