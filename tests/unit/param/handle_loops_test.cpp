#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "implicit_meshes.h"
#include "lq/param/handle_loops.h"
#include "lq/param/handle_period_check.h"
#include "test_meshes.h"

namespace lq {
namespace {
using namespace lq::test;

TEST(HandleLoops, TorusHasItsMeridianFirstAndTheInnerEquatorSecond) {
  const double R = 1.0, r = 0.25;
  const TriMesh mesh = make_torus(R, r, 96, 32);
  const std::vector<DualLoop> loops = short_handle_loops(mesh);
  ASSERT_EQ(loops.size(), 2u);
  // A dual loop zig-zags through the face centroids of its strip: longer than the smooth
  // circle (up to 1.5 times on this grid of split quads), an upper bound of the geodesic.
  const double meridian = 2 * M_PI * r, inner = 2 * M_PI * (R - r);
  EXPECT_GT(loops[0].length, 0.95 * meridian);
  EXPECT_LT(loops[0].length, 1.5 * meridian);
  EXPECT_GT(loops[1].length, 0.95 * inner);
  EXPECT_LT(loops[1].length, 1.5 * inner);
  EXPECT_NE(loops[0].homology, loops[1].homology);
  for (const DualLoop& loop : loops) {
    ASSERT_EQ(loop.faces.size(), loop.edges.size());
    // Consecutive faces share the listed edge.
    for (size_t i = 0; i < loop.faces.size(); ++i) {
      const EdgeHandle e(loop.edges[i]);
      const int a = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
      const int b = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
      const int f = loop.faces[i], g = loop.faces[(i + 1) % loop.faces.size()];
      EXPECT_TRUE((a == f && b == g) || (a == g && b == f)) << "step " << i;
    }
  }
}

TEST(HandleLoops, GenusZeroGivesNoneEvenWithHoles) {
  EXPECT_TRUE(short_handle_loops(make_icosphere(3)).empty());
  // The loop around an open cylinder goes round a hole, not a handle.
  EXPECT_TRUE(short_handle_loops(make_cylinder(0.3, 1.0, 24, 10)).empty());
}

TEST(HandleLoops, SphereWithHandlesHasTwoPerHandle) {
  const TriMesh mesh = soup_mesh(sphere_with_handles(2, 40));
  const std::vector<DualLoop> loops = short_handle_loops(mesh, 100);
  ASSERT_EQ(loops.size(), 4u);
  for (size_t i = 1; i < loops.size(); ++i) EXPECT_LE(loops[i - 1].length, loops[i].length);
}

//! Each face laid flat in its own chart, isometrically, at `scale` grid units per model unit.
Eigen::MatrixXd flat_charts(const TriMesh& mesh, double scale) {
  Eigen::MatrixXd uv(mesh.n_faces(), 6);
  for (auto f : mesh.faces()) {
    std::vector<Eigen::Vector3d> p;
    for (auto v : mesh.fv_range(f)) p.push_back(to_eigen(mesh.point(v)));
    const Eigen::Vector3d x = (p[1] - p[0]).normalized();
    const Eigen::Vector3d y = ((p[1] - p[0]).cross(p[2] - p[0])).cross(p[1] - p[0]).normalized();
    for (int k = 0; k < 3; ++k) {
      uv(f.idx(), 2 * k) = 7.0 + scale * (p[k] - p[0]).dot(x);  // any chart origin
      uv(f.idx(), 2 * k + 1) = -3.0 + scale * (p[k] - p[0]).dot(y);
    }
  }
  return uv;
}

TEST(HandleLoops, UvLengthOfAnIsometricMapIsThePathThroughCentroidsAndEdgeMidpoints) {
  const TriMesh mesh = make_torus(1.0, 0.25, 48, 16);
  const std::vector<DualLoop> loops = short_handle_loops(mesh);
  ASSERT_FALSE(loops.empty());
  const DualLoop& loop = loops.front();
  auto centroid = [&](int f) {
    Eigen::Vector3d c(0, 0, 0);
    for (auto v : mesh.fv_range(FaceHandle(f))) c += to_eigen(mesh.point(v)) / 3.0;
    return c;
  };
  double path = 0;  // centroid -> shared edge midpoint -> next centroid, in 3-D
  const size_t n = loop.faces.size();
  for (size_t i = 0; i < n; ++i) {
    const auto h = mesh.halfedge_handle(EdgeHandle(loop.edges[i]), 0);
    const Eigen::Vector3d m =
        0.5 * (to_eigen(mesh.point(mesh.from_vertex_handle(h))) + to_eigen(mesh.point(mesh.to_vertex_handle(h))));
    path += (m - centroid(loop.faces[i])).norm() + (centroid(loop.faces[(i + 1) % n]) - m).norm();
  }
  EXPECT_NEAR(loop_uv_length(mesh, loop, flat_charts(mesh, 1.0)), path, 1e-9 * path);
  EXPECT_NEAR(loop_uv_length(mesh, loop, flat_charts(mesh, 4.0)), 4.0 * path, 1e-9 * path);
  EXPECT_GE(path, loop.length) << "the centroid-to-centroid chords are the shorter path";
  // A face mirrored in its chart (a fold) keeps its (u,v) extent: the length does not drop.
  Eigen::MatrixXd folded = flat_charts(mesh, 1.0);
  for (int k = 0; k < 3; ++k) folded(loop.faces[0], 2 * k) *= -1;
  EXPECT_NEAR(loop_uv_length(mesh, loop, folded), path, 1e-9 * path);
  // The centroid sits on the torus' axis circle of radius 1 (the meridian is a small circle).
  const Eigen::Vector3d c = loop_centroid(mesh, loop);
  EXPECT_NEAR(std::hypot(c[0], c[1]), 1.0, 0.1);
}

TEST(HandlePeriodCheck, CountsPeriodsAUnitOrMoreFromTheirRelaxedValue) {
  // One non-rotating loop over two chain translations (x0, x1 in u; x2 in v), one rotating loop.
  LoopForm a;
  a.translation[0] = {{0, 1.0}, {1, -1.0}};
  a.translation[1] = {{2, 1.0}};
  LoopForm rotating;
  rotating.rotation = 1;
  rotating.translation[0] = {{3, 1.0}};
  RoundingCheck check = handle_period_check({a, rotating});
  ASSERT_TRUE(check.active());
  ASSERT_EQ(check.watched.size(), 2u) << "the rotating loop is not watched";
  Eigen::VectorXd relaxed(4);
  relaxed << 2.3, 0.6, -1.8, 7.5;  // u period 1.7, v period -1.8
  check.relaxed(relaxed);
  const double open = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(check.violations({1.0, -2.0}), 0) << "floor and ceiling are fine";
  EXPECT_EQ(check.violations({2.0, -1.0}), 0);
  EXPECT_EQ(check.violations({0.0, -2.0}), 1) << "u pulled towards 0";
  EXPECT_EQ(check.violations({3.0, 0.0}), 2);
  EXPECT_EQ(check.violations({open, 0.0}), 1) << "an undecided form counts nothing";
  Eigen::VectorXd x(4);
  x << 2, 2, 0, 9;
  EXPECT_EQ(handle_periods_moved({a, rotating}, relaxed, x), 2);
}

TEST(HandlePeriodCheck, CombinedChecksAddTheirViolationsAndKeepApartPairs) {
  RoundingCheck a;
  a.watched = {{{0, 1.0}}, {{1, 1.0}}};
  a.apart = {{0, 1}};
  a.violations = [](const std::vector<double>& v) { return int(v.size() == 2 && v[0] == 0 && v[1] == 0); };
  LoopForm loop;
  loop.translation[0] = {{2, 1.0}};
  RoundingCheck b = handle_period_check({loop});
  const RoundingCheck c = combine_checks(a, b);
  ASSERT_EQ(c.watched.size(), 3u);
  ASSERT_EQ(c.apart.size(), 1u);
  EXPECT_EQ(c.apart[0], std::make_pair(0, 1));
  Eigen::VectorXd relaxed = Eigen::VectorXd::Zero(3);
  relaxed[2] = 2.5;
  c.relaxed(relaxed);
  EXPECT_EQ(c.violations({0.0, 0.0, 2.0}), 1);
  EXPECT_EQ(c.violations({0.0, 0.0, 4.0}), 2);
  EXPECT_EQ(c.violations({1.0, 0.0, 3.0}), 0);
  EXPECT_FALSE(combine_checks(RoundingCheck{}, RoundingCheck{}).active());
}

}  // namespace
}  // namespace lq
