#include "lq/param/map_validity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lq/field/compute_cross_field.h"
#include "lq/mesh/face_geometry.h"
#include "lq/normals/filter_normals.h"
#include "lq/param/compute_parametrization.h"
#include "lq/param/cut_mesh.h"
#include "lq/util/errors.h"
#include "param_test_checks.h"
#include "test_meshes.h"

namespace lq {
namespace {
using namespace lq::test;

//! Per-corner (u,v) of a planar mesh under a map of the points (x, y).
template <class Map>
Eigen::MatrixXd corner_uv(const TriMesh& mesh, Map map) {
  Eigen::MatrixXd uv(Eigen::Index(mesh.n_faces()), 6);
  for (auto f : mesh.faces()) {
    int k = 0;
    for (auto v : mesh.fv_range(f)) {
      const auto p = mesh.point(v);
      const Eigen::Vector2d q = map(Eigen::Vector2d(p[0], p[1]));
      uv(f.idx(), 2 * k) = q.x();
      uv(f.idx(), 2 * k + 1) = q.y();
      ++k;
    }
  }
  return uv;
}

//! A disk of n triangles around vertex 0 at the origin, ring vertices 1..n on the unit circle.
TriMesh fan(int n) {
  TriangleSoup soup;
  soup.points.emplace_back(0, 0, 0);
  for (int i = 0; i < n; ++i)
    soup.points.emplace_back(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0);
  for (int i = 0; i < n; ++i) soup.triangles.push_back({0, 1 + i, 1 + (i + 1) % n});
  return soup_mesh(soup);
}

//! The fan's map with the polar angle scaled by `turns` (per corner, so that the last face
//! closes the ring at angle 2π·turns, as a seam would).
Eigen::MatrixXd scaled_fan_uv(const TriMesh& mesh, int n, double turns) {
  Eigen::MatrixXd uv(n, 6);
  for (auto f : mesh.faces()) {
    int k = 0;
    const int i = f.idx();
    for (auto v : mesh.fv_range(f)) {
      double angle = 0, r = 0;
      if (v.idx() != 0) {
        const int j = v.idx() - 1;
        angle = 2 * M_PI * turns * (j == i ? i : i + 1) / n;
        r = 1;
      }
      uv(i, 2 * k) = r * std::cos(angle);
      uv(i, 2 * k + 1) = r * std::sin(angle);
      ++k;
    }
  }
  return uv;
}

TEST(MapValidity, FlatGridMapsWithoutBranchPoints) {
  const TriMesh mesh = make_grid(6, 4, 3.0, 2.0);
  const Eigen::MatrixXd uv = corner_uv(mesh, [](const Eigen::Vector2d& p) { return Eigen::Vector2d(2 * p); });
  std::vector<int> quarters(mesh.n_vertices(), 0);
  for (auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    const bool cx = p[0] == 0 || p[0] == 3.0, cy = p[1] == 0 || p[1] == 2.0;
    if (cx && cy) quarters[v.idx()] = 1;  // the four convex corners: index 1/4
  }
  const VertexWindings w = vertex_windings(mesh, uv, quarters, {}, true);
  EXPECT_TRUE(w.branch.empty());
  EXPECT_EQ(w.unjudged, 0);
  for (auto v : mesh.vertices()) {
    EXPECT_TRUE(w.judged[v.idx()]);
    EXPECT_EQ(w.excess_quarters[v.idx()], 0);
  }
}

TEST(MapValidity, BoundaryRingFoldedBackOverTheBoundaryIsABranchPoint) {
  // A regular boundary vertex whose half disk is mapped onto a whole turn (every face positive):
  // 360° where the boundary asks for 180°.
  const int n = 6;
  TriangleSoup soup;
  soup.points.emplace_back(0, 0, 0);
  for (int i = 0; i <= n; ++i) soup.points.emplace_back(std::cos(M_PI * i / n), std::sin(M_PI * i / n), 0);
  for (int i = 0; i < n; ++i) soup.triangles.push_back({0, 1 + i, 2 + i});
  const TriMesh mesh = soup_mesh(soup);
  const auto doubled = [](const Eigen::Vector2d& p) {
    const double r = p.norm(), a = 2 * std::atan2(p.y(), p.x());
    return Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
  };
  VertexWindings w = vertex_windings(mesh, corner_uv(mesh, doubled), {}, {}, true);
  ASSERT_TRUE(w.judged[0]);
  EXPECT_EQ(w.excess_quarters[0], 2);
  EXPECT_GE(w.boundary_branch, 1);
  EXPECT_EQ(std::count(w.branch.begin(), w.branch.end(), 0), 1);
  // The plain half disk: 180°, as a regular boundary vertex must have.
  w = vertex_windings(mesh, corner_uv(mesh, [](const Eigen::Vector2d& p) { return p; }), {}, {}, true);
  EXPECT_TRUE(w.judged[0]);
  EXPECT_EQ(w.excess_quarters[0], 0);
  EXPECT_EQ(std::count(w.branch.begin(), w.branch.end(), 0), 0);
  // Without aligned boundaries the boundary's angles are free: nothing to judge there.
  EXPECT_TRUE(vertex_windings(mesh, corner_uv(mesh, doubled), {}, {}, false).branch.empty());
}

TEST(MapValidity, RingWindingTwiceIsDetected) {
  const int n = 10;
  const TriMesh mesh = fan(n);
  const Eigen::MatrixXd uv = scaled_fan_uv(mesh, n, 2.0);  // 72° corners, 720° in all
  for (Eigen::Index f = 0; f < n; ++f) {
    const double area = (uv(f, 2) - uv(f, 0)) * (uv(f, 5) - uv(f, 1)) - (uv(f, 4) - uv(f, 0)) * (uv(f, 3) - uv(f, 1));
    ASSERT_GT(area, 0) << "a branch point has no flipped face";
  }
  const VertexWindings w = vertex_windings(mesh, uv, {}, {}, false);
  ASSERT_EQ(w.branch.size(), 1u);
  EXPECT_EQ(w.branch[0], 0);
  EXPECT_EQ(w.excess_quarters[0], 4);
  EXPECT_EQ(w.boundary_branch, 0);
}

TEST(MapValidity, ConeCornersAreJudgedAgainstTheIndex) {
  const int n = 12;
  const TriMesh mesh = fan(n);
  std::vector<int> quarters(mesh.n_vertices(), 0);
  quarters[0] = -1;  // a −1/4 cone: 450°
  // Its corners summing to 90°: a full turn short.
  VertexWindings w = vertex_windings(mesh, scaled_fan_uv(mesh, n, 0.25), quarters, {}, false);
  ASSERT_EQ(w.branch.size(), 1u);
  EXPECT_EQ(w.excess_quarters[0], -4);
  // Summing to 450°: what the index implies.
  w = vertex_windings(mesh, scaled_fan_uv(mesh, n, 1.25), quarters, {}, false);
  EXPECT_TRUE(w.branch.empty());
  EXPECT_TRUE(w.judged[0]);
  // A +1/4 cone (270°) judged as regular is not a branch point: a quarter off is no seamless map.
  quarters[0] = 1;
  w = vertex_windings(mesh, scaled_fan_uv(mesh, n, 0.75), quarters, {}, false);
  EXPECT_TRUE(w.branch.empty());
  EXPECT_EQ(w.excess_quarters[0], 0);
}

TEST(MapValidity, VerticesNextToFlippedOrZeroAreaFacesAreNotJudged) {
  const int n = 10;
  const TriMesh mesh = fan(n);
  Eigen::MatrixXd uv = scaled_fan_uv(mesh, n, 2.0);
  std::vector<char> no_area(n, 0);
  no_area[3] = 1;
  VertexWindings w = vertex_windings(mesh, uv, {}, no_area, false);
  EXPECT_TRUE(w.branch.empty());
  EXPECT_FALSE(w.judged[0]);
  EXPECT_EQ(w.unjudged, 1);
  uv.row(2) = uv.row(2).eval();
  std::swap(uv(2, 2), uv(2, 4));  // flip face 2
  std::swap(uv(2, 3), uv(2, 5));
  w = vertex_windings(mesh, uv, {}, {}, false);
  EXPECT_TRUE(w.branch.empty());
  EXPECT_EQ(w.unjudged, 1);
}

TEST(MapValidity, SphereMapHasTheEulerCharacteristicAndNoBranchPoint) {
  // The real upstream stages on a sphere, as lq-param sees it.
  const TriMesh mesh = make_icosphere(3, 1.0);
  const double s = 0.25;
  NormalFilterOptions no;
  no.sigma = s / 2;
  FieldOptions fo;
  fo.sigma = s / 2;
  const CrossField field = compute_cross_field(mesh, filter_normals(mesh, no), fo);
  ParamOptions o;
  o.edge_length = s;
  ParamStats st;
  const Parametrization p = compute_parametrization(mesh, field, o, {}, &st);
  const std::vector<int> q = vertex_quarters(mesh, field.singularities);
  int index_sum = 0;
  for (int x : q) index_sum += x;
  ASSERT_EQ(index_sum, 8) << "Σ I(v) = χ = 2 on a sphere, in quarters";
  ASSERT_EQ(st.flipped, 0);
  const VertexWindings w = vertex_windings(mesh, p.corner_uv, q, {}, true);
  EXPECT_TRUE(w.branch.empty());
  EXPECT_EQ(w.unjudged, 0);
  // Σ_v (2π − angle_v) = 2π χ: with every vertex at its index's angle, no excess anywhere.
  for (auto v : mesh.vertices()) EXPECT_EQ(w.excess_quarters[v.idx()], 0) << "vertex " << v.idx();
  EXPECT_EQ(st.branch_vertices, 0);
  EXPECT_EQ(st.branch_vertices_rounded, 0);
  // Judged as if no vertex were a cone, each cone's angle is off by its index (a quarter, or half
  // a turn for a ±1/2): what the field asks is what the map did.
  const VertexWindings plain = vertex_windings(mesh, p.corner_uv, {}, {}, true);
  for (auto v : mesh.vertices()) EXPECT_EQ(plain.excess_quarters[v.idx()], -q[v.idx()]) << "vertex " << v.idx();
}

TEST(MapValidity, BranchPointsInvalidNeverWritesMoreFoldsAndBranchPointsThanRounding) {
  // A turning field on a square whose least-squares map folds (the repair test's field).
  const TriMesh mesh = make_grid(24, 24, 1.0, 1.0);
  const Eigen::MatrixX3d C = face_barycenters(mesh);
  Eigen::MatrixX3d dir(C.rows(), 3);
  for (Eigen::Index f = 0; f < C.rows(); ++f) {
    const double t = 2 * M_PI * 0.5 * C(f, 0);
    dir.row(f) << std::cos(t), std::sin(t), 0;
  }
  const CrossField field = field_from_directions(mesh, dir);
  ParamOptions o;
  o.edge_length = 0.1;
  o.repair = false;
  ParamStats rounded, judged;
  compute_parametrization(mesh, field, o, {}, &rounded);
  ASSERT_GT(rounded.flipped_other, 0) << "the test needs fold-overs to begin with";
  EXPECT_EQ(rounded.branch_vertices_rounded, rounded.branch_vertices) << "no repair: one map";
  o.repair = true;
  o.branch_points_invalid = true;
  const Parametrization p = compute_parametrization(mesh, field, o, {}, &judged);
  EXPECT_EQ(judged.branch_vertices_rounded, rounded.branch_vertices);
  EXPECT_LE(judged.flipped_other + judged.branch_vertices, rounded.flipped_other + rounded.branch_vertices);
  // The sidecar's count is the written map's.
  const VertexWindings w = vertex_windings(mesh, p.corner_uv, vertex_quarters(mesh, field.singularities), {}, true);
  EXPECT_EQ(int(w.branch.size()), judged.branch_vertices);
  EXPECT_EQ(w.boundary_branch, judged.branch_vertices_boundary);
  EXPECT_EQ(w.unjudged, judged.winding_unjudged_vertices);
  if (judged.repair_undone_for_branch_points) {
    EXPECT_FALSE(judged.repair.accepted);
    EXPECT_EQ(judged.flipped_other, rounded.flipped_other) << "undone: the rounded map";
  }
}

TEST(MapValidity, SizesOfAnotherMeshAreAnInputError) {
  const TriMesh mesh = fan(6);
  EXPECT_THROW(vertex_windings(mesh, Eigen::MatrixXd::Zero(5, 6), {}, {}, false), InputError);
  EXPECT_THROW(vertex_windings(mesh, Eigen::MatrixXd::Zero(6, 6), {0, 1}, {}, false), InputError);
  EXPECT_THROW(vertex_quarters(mesh, {{99, 1}}), InputError);
}

}  // namespace
}  // namespace lq
