#include <array>
#include <cmath>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "lq/metrics/element_quality.h"
#include "lq/relax/feature_curves.h"
#include "lq/relax/relax_quads.h"
#include "lq/util/errors.h"
#include "cube_sides.h"
#include "test_meshes.h"

namespace lq::relax {
namespace {

// An n by n grid of squares of side h in the z = 0 plane, counter-clockwise about +z.
QuadMesh quad_grid(int n, double h) {
  QuadMesh q;
  q.vertices.resize((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) q.vertices.row(j * (n + 1) + i) << i * h, j * h, 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      q.faces.push_back({a, a + 1, a + n + 2, a + n + 1});
    }
  return q;
}

double max_displacement(const QuadMesh& a, const QuadMesh& b) {
  return (a.vertices - b.vertices).rowwise().norm().maxCoeff();
}

// The n by n grid of side h with every vertex but the square's corners moved by up to 0.2 h,
// boundary vertices along their side.
QuadMesh jittered_grid(int n, double h) {
  QuadMesh jittered = quad_grid(n, h);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.2 * h, 0.2 * h);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const int v = j * (n + 1) + i;
      const bool bx = i == 0 || i == n, by = j == 0 || j == n;
      if (bx && by) continue;  // the square's corners
      if (!bx) jittered.vertices(v, 0) += u(rng);  // boundary vertices jitter along their side
      if (!by) jittered.vertices(v, 1) += u(rng);
    }
  return jittered;
}

// Every vertex of `out` within 1% of h of its place in the regular grid, and every quad square.
void expect_regular(const QuadMesh& out, const QuadMesh& regular, double h) {
  for (Eigen::Index v = 0; v < out.vertices.rows(); ++v)
    EXPECT_LT((out.vertices.row(v) - regular.vertices.row(v)).norm(), 1e-2 * h) << "vertex " << v;
  EXPECT_GT(element_quality(out, h).scaled_jacobian_min, 0.999);
}

TEST(RelaxQuads, JitteredPlanarGridRelaxesToTheRegularGrid) {
  const int n = 8;
  const double h = 0.125;
  const QuadMesh regular = quad_grid(n, h);
  const QuadMesh jittered = jittered_grid(n, h);
  const TriMesh plane = test::make_grid(4, 4, 1.0, 1.0);
  RelaxOptions o;
  o.shape_iterations = 0;  // the sweeps alone (the shape iterations have their own test)
  // Right angles alone do not make the spacing uniform (any tensor grid has them): the size and
  // equal-legs terms do, and they are weighted up to converge in fewer sweeps.
  o.smoothing_size_weight = 0.5;
  o.aspect_weight = 0.2;
  o.max_sweeps = o.full_sweeps = 400;
  RelaxStats st;
  const QuadMesh out = relax_quads(jittered, plane, h, o, {}, &st);
  EXPECT_EQ(out.faces, jittered.faces);
  EXPECT_EQ(st.fixed_vertices, 4) << "the square corners; sweeps " << st.sweeps << " converged " << st.converged;
  EXPECT_EQ(st.curve_vertices, 4 * (n - 1));
  expect_regular(out, regular, h);
  EXPECT_LE(max_displacement(out, jittered), o.max_displacement * h + 1e-12);
  EXPECT_LT(element_quality(out, h).angle_deviation_max_deg, 0.5);
}

TEST(RelaxQuads, GlobalNewtonStepsAloneRelaxTheJitteredGridToTheRegularGrid) {
  // The same minimizer as the sweeps', reached by the global projected Newton steps alone (no
  // sweep, no shape iteration): every vertex moves at once, so tens of steps do what takes the
  // single-vertex sweeps hundreds.
  const int n = 8;
  const double h = 0.125;
  const QuadMesh regular = quad_grid(n, h);
  const QuadMesh jittered = jittered_grid(n, h);
  const TriMesh plane = test::make_grid(4, 4, 1.0, 1.0);
  RelaxOptions o;
  o.shape_iterations = 0;
  o.max_sweeps = 0;
  o.newton_iterations = 40;
  o.smoothing_size_weight = 0.5;
  o.aspect_weight = 0.2;
  RelaxStats st;
  const QuadMesh out = relax_quads(jittered, plane, h, o, {}, &st);
  EXPECT_EQ(out.faces, jittered.faces);
  EXPECT_GT(st.newton_iterations, 0);
  EXPECT_LT(st.newton_iterations, 40) << "stops once no vertex moves by 1e-3 s";
  expect_regular(out, regular, h);
  EXPECT_LE(max_displacement(out, jittered), o.smoothing_displacement * h + 1e-12);
}

TEST(RelaxQuads, JacobianPolishAloneReturnsAMovedVertexToTheRegularGrid) {
  // One interior vertex of a regular grid moved by (0.3 h, 0.25 h): its four quads are the worst
  // (below keep_jacobian, raised to 0.9 for them to count), and the position that maximizes their smallest scaled Jacobian is the
  // regular one (four squares, 1). The polish finds it without a sweep, to its last step length.
  const int n = 6;
  const double h = 0.125;
  const QuadMesh regular = quad_grid(n, h);
  QuadMesh moved = regular;
  const int v = 3 * (n + 1) + 3;
  moved.vertices(v, 0) += 0.3 * h;
  moved.vertices(v, 1) += 0.25 * h;
  const TriMesh plane = test::make_grid(4, 4, 0.75, 0.75);
  RelaxOptions o;
  o.shape_iterations = 0;
  o.max_sweeps = 0;
  o.jacobian_polish_passes = 2;
  o.keep_jacobian = 0.9;
  const double before = element_quality(moved, h).scaled_jacobian_min;
  ASSERT_LT(before, o.keep_jacobian);
  RelaxStats st;
  const QuadMesh out = relax_quads(moved, plane, h, o, {}, &st);
  EXPECT_EQ(out.faces, moved.faces);
  EXPECT_GT(st.polish_moves, 0);
  EXPECT_LT((out.vertices.row(v) - regular.vertices.row(v)).norm(), 0.02 * h);
  EXPECT_GT(element_quality(out, h).scaled_jacobian_min, 0.95) << "before " << before;
  o.jacobian_polish_passes = 0;
  EXPECT_EQ(relax_quads(moved, plane, h, o).vertices, moved.vertices) << "nothing moves without the polish";
}

TEST(RelaxQuads, ShapeIterationsAloneRelaxTheJitteredGridToTheRegularGrid) {
  // Squares of side h are the regular grid's quads exactly: it is the one minimizer of the
  // global step's energy with the corners fixed and the sides' vertices on their sides, and the
  // iterations reach it without a sweep (they stop once no vertex moves by 1e-3 s in one).
  const int n = 8;
  const double h = 0.125;
  const QuadMesh regular = quad_grid(n, h);
  const QuadMesh jittered = jittered_grid(n, h);
  const TriMesh plane = test::make_grid(4, 4, 1.0, 1.0);
  RelaxOptions o;
  o.max_sweeps = 0;
  o.shape_iterations = 300;
  o.shape_size_weight = 1.0;
  RelaxStats st;
  const QuadMesh out = relax_quads(jittered, plane, h, o, {}, &st);
  EXPECT_EQ(out.faces, jittered.faces);
  EXPECT_EQ(st.sweeps, 0);
  EXPECT_GT(st.shape_iterations, 10);
  expect_regular(out, regular, h);
  EXPECT_LE(max_displacement(out, jittered), o.max_displacement * h + 1e-12);
}

TEST(RelaxQuads, SizingFieldMovesTheGridTowardsTheSmallerSizesSide) {
  // A slightly jittered grid on the unit square (a perfect one may not move: no quad may lose
  // scaled Jacobian below the input's minimum), the sizing field asking 0.6 h left of x = 0.5 and
  // 1.4 h right of it: the left quads shrink, the right ones grow, so the interior vertical grid
  // lines move left. With the uniform s they stay about where they are.
  const int n = 8;
  const double h = 1.0 / n;
  QuadMesh grid = quad_grid(n, h);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.03 * h, 0.03 * h);
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) grid.vertices.row(j * (n + 1) + i) += Eigen::RowVector3d(u(rng), u(rng), 0);
  const TriMesh plane = test::make_grid(16, 16, 1.0, 1.0);
  Eigen::VectorXd sizing(Eigen::Index(plane.n_faces()));
  for (auto f : plane.faces()) {
    double cx = 0;
    for (auto v : plane.fv_range(f)) cx += plane.point(v)[0] / 3;
    sizing[f.idx()] = cx < 0.5 ? 0.6 * h : 1.4 * h;
  }
  RelaxOptions o;
  o.smoothing_size_weight = 1.0;
  o.max_sweeps = o.full_sweeps = 100;
  const QuadMesh uniform = relax_quads(grid, plane, h, o);
  const QuadMesh sized = relax_quads(grid, plane, h, o, {}, nullptr, sizing);
  EXPECT_EQ(sized.faces, grid.faces);
  const int middle = n / 2;  // the column of vertices at x = 0.5
  auto mean_shift = [&](const QuadMesh& q) {
    double shift = 0;
    for (int j = 1; j < n; ++j) shift += q.vertices(j * (n + 1) + middle, 0) - 0.5;
    return shift / (n - 1);
  };
  EXPECT_LT(std::abs(mean_shift(uniform)), 0.03 * h);
  EXPECT_LT(mean_shift(sized), -0.1 * h);
  EXPECT_LE(max_displacement(sized, grid), o.max_displacement * h + 1e-12);
  EXPECT_GT(element_quality(sized, h).scaled_jacobian_min, 0.5);
  EXPECT_THROW(relax_quads(grid, plane, h, o, {}, nullptr, Eigen::VectorXd::Constant(3, h)), InputError);
  EXPECT_THROW(relax_quads(grid, plane, h, o, {}, nullptr, Eigen::VectorXd::Zero(sizing.size())), InputError);
}

TEST(RelaxQuads, PlainAndOverRelaxedSweepsReachTheSameRegularGrid) {
  // Over-relaxation changes the path, not the minimizer: with plain Newton steps and with 1.5
  // times them, the jittered grid ends at the regular grid, and the longer first trials get there
  // in fewer sweeps (the stopping rule: no vertex moved more than 1e-3 s).
  const int n = 8;
  const double h = 0.125;
  const QuadMesh regular = quad_grid(n, h);
  const QuadMesh jittered = jittered_grid(n, h);
  const TriMesh plane = test::make_grid(4, 4, 1.0, 1.0);
  RelaxOptions o;
  o.shape_iterations = 0;
  o.smoothing_size_weight = 0.5;
  o.aspect_weight = 0.2;
  o.max_sweeps = o.full_sweeps = 400;
  RelaxStats plain_stats, over_stats;
  o.over_relaxation = 1.0;
  const QuadMesh plain = relax_quads(jittered, plane, h, o, {}, &plain_stats);
  o.over_relaxation = 1.5;
  const QuadMesh over = relax_quads(jittered, plane, h, o, {}, &over_stats);
  EXPECT_TRUE(plain_stats.converged);
  EXPECT_TRUE(over_stats.converged);
  EXPECT_LT(over_stats.sweeps, plain_stats.sweeps);
  EXPECT_EQ(plain_stats.local_sweeps, 0);
  for (Eigen::Index v = 0; v < over.vertices.rows(); ++v) {
    EXPECT_LT((plain.vertices.row(v) - regular.vertices.row(v)).norm(), 1e-2 * h) << "vertex " << v;
    EXPECT_LT((over.vertices.row(v) - regular.vertices.row(v)).norm(), 1e-2 * h) << "vertex " << v;
  }
}

TEST(RelaxQuads, SweepsAfterTheFullOnesMoveOnlyVerticesNearLowQuads) {
  // A slightly jittered grid (every quad far above 0.2 and above keep_jacobian, so none can fall
  // to 0.2) with one vertex pushed over its neighbour: with no full sweep, only the vertices of
  // quads that share a vertex with the folded quads move (at most two rings around the pushed
  // vertex), the fold is undone, and every other vertex stays exactly where it was.
  const int n = 10;
  const double h = 1.0 / n;
  QuadMesh q = quad_grid(n, h);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.04 * h, 0.04 * h);
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) q.vertices.row(j * (n + 1) + i) += Eigen::RowVector3d(u(rng), u(rng), 0);
  const int ci = 5, cj = 5, v = cj * (n + 1) + ci;
  q.vertices(v, 0) += 1.2 * h;  // past its right neighbour
  q.vertices(v, 1) += 0.3 * h;
  ASSERT_GT(element_quality(q, h).inverted_quads, 0);
  const TriMesh plane = test::make_grid(4, 4, 1.0, 1.0);
  RelaxOptions o;
  o.shape_iterations = 0;
  o.max_displacement = 1.0;
  o.full_sweeps = 0;
  o.max_sweeps = 60;
  RelaxStats st;
  const QuadMesh out = relax_quads(q, plane, h, o, {}, &st);
  EXPECT_EQ(st.local_sweeps, st.sweeps);
  EXPECT_GT(st.accepted_steps, 0);
  EXPECT_EQ(element_quality(out, h).inverted_quads, 0);
  int moved_near = 0;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const int w = j * (n + 1) + i;
      const double moved = (out.vertices.row(w) - q.vertices.row(w)).norm();
      // Only the four quads around the pushed vertex start low (the others cannot fall below
      // 0.5): their vertices lie within one ring of it, the vertices sharing a quad with those
      // within two.
      if (std::abs(i - ci) > 2 || std::abs(j - cj) > 2) EXPECT_EQ(moved, 0.0) << "vertex " << i << "," << j;
      else if (moved > 0) ++moved_near;
    }
  EXPECT_GT(moved_near, 1);
}

TEST(RelaxQuads, SweepOptionsOutOfRangeAreRefused) {
  const QuadMesh q = quad_grid(2, 0.5);
  const TriMesh plane = test::make_grid(2, 2, 1.0, 1.0);
  for (double w : {0.5, 2.0, std::nan("")}) {
    RelaxOptions o;
    o.over_relaxation = w;
    EXPECT_THROW(relax_quads(q, plane, 0.5, o), InputError) << "over-relaxation " << w;
  }
  RelaxOptions o;
  o.full_sweeps = -1;
  EXPECT_THROW(relax_quads(q, plane, 0.5, o), InputError);
}

TEST(RelaxQuads, InvertedQuadPlantedInAValidGridIsUntangled) {
  const int n = 6;
  const double h = 1.0 / n;
  QuadMesh q = quad_grid(n, h);
  const int v = 3 * (n + 1) + 3;  // an interior vertex, pushed past its right neighbour
  q.vertices(v, 0) += 0.7 * h;
  q.vertices(v, 1) += 0.3 * h;
  const ElementQuality before = element_quality(q, h);
  ASSERT_GT(before.inverted_quads, 0);
  const TriMesh plane = test::make_grid(3, 3, 1.0, 1.0);
  RelaxOptions o;
  o.max_displacement = 1.0;
  RelaxStats st;
  const QuadMesh out = relax_quads(q, plane, h, o, {}, &st);
  const ElementQuality after = element_quality(out, h);
  EXPECT_EQ(after.inverted_quads, 0);
  EXPECT_GE(after.scaled_jacobian_min, 0.9);
  EXPECT_GT(st.folded_corners_before, 0);
  EXPECT_EQ(st.folded_corners_after, 0);
  EXPECT_EQ(out.faces, q.faces);
  EXPECT_LE(max_displacement(out, q), o.max_displacement * h + 1e-12);
}

TEST(RelaxQuads, SphereQuadsStayOnTheSphereWithinTheBound) {
  const double R = 1.0;
  QuadMesh q = test::make_quad_cube(6);
  for (Eigen::Index v = 0; v < q.vertices.rows(); ++v) {
    const Eigen::Vector3d p = q.vertices.row(v).transpose() - Eigen::Vector3d::Constant(0.5);
    q.vertices.row(v) = (R * p.normalized()).transpose();
  }
  const TriMesh sphere = test::make_icosphere(4, R);
  // The inscribed polyhedron is at most this far inside the sphere (its faces' centroids bound it).
  double sag = 0;
  for (auto f : sphere.faces()) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (auto w : sphere.fv_range(f)) c += to_eigen(sphere.point(w)) / 3;
    sag = std::max(sag, R - c.norm());
  }
  const double s = 2 * M_PI * R / 24;
  RelaxOptions o;
  o.max_displacement = 0.3;
  RelaxStats st;
  const QuadMesh out = relax_quads(q, sphere, s, o, {}, &st);
  EXPECT_EQ(out.faces, q.faces);
  EXPECT_GT(st.accepted_steps, 0);
  for (Eigen::Index v = 0; v < out.vertices.rows(); ++v) {
    const double r = out.vertices.row(v).norm();
    EXPECT_LE(r, R + 1e-12) << "vertex " << v;
    EXPECT_GE(r, R - 1.01 * sag) << "vertex " << v;
    EXPECT_LE((out.vertices.row(v) - q.vertices.row(v)).norm(), o.max_displacement * s + 1e-12) << "vertex " << v;
  }
  const ElementQuality before = element_quality(q, s), after = element_quality(out, s);
  EXPECT_GE(after.scaled_jacobian_min, before.scaled_jacobian_min);
  EXPECT_LT(after.angle_deviation_mean_deg, before.angle_deviation_mean_deg);
}

TEST(RelaxQuads, FeatureVerticesOfACubeStayOnTheirEdgesAndCornersStayPut) {
  const int n = 5;
  const QuadMesh regular = test::make_quad_cube(n);
  QuadMesh q = regular;
  const TriMesh cube = test::make_cube(4);
  // Jitter every vertex along the cube's surface: inside a side in both directions, on an edge
  // along the edge; corners stay.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.15 / n, 0.15 / n);
  for (Eigen::Index v = 0; v < q.vertices.rows(); ++v)
    for (int k = 0; k < 3; ++k) {
      const double x = q.vertices(v, k);
      if (x > 1e-12 && x < 1 - 1e-12) q.vertices(v, k) += u(rng);
    }
  auto on_faces = [](const Eigen::Vector3d& p) {  // coordinates at 0 or 1
    int k = 0;
    for (int i = 0; i < 3; ++i) k += std::abs(p[i]) < 1e-9 || std::abs(p[i] - 1) < 1e-9;
    return k;
  };
  RelaxStats st;
  const QuadMesh out = relax_quads(q, cube, 1.0 / n, {}, {}, &st);
  EXPECT_EQ(st.fixed_vertices, 8);
  EXPECT_EQ(st.curve_vertices, 12 * (n - 1));
  EXPECT_GT(st.accepted_steps, 0);
  for (Eigen::Index v = 0; v < out.vertices.rows(); ++v) {
    const Eigen::Vector3d a = q.vertices.row(v).transpose(), b = out.vertices.row(v).transpose();
    EXPECT_EQ(on_faces(b), on_faces(a)) << "vertex " << v << " left its edge or side";
    if (on_faces(a) == 3) EXPECT_EQ((a - b).norm(), 0.0) << "corner " << v;
    if (on_faces(a) == 2)  // the two coordinates that make it an edge vertex are unchanged
      for (int k = 0; k < 3; ++k)
        if (std::abs(a[k]) < 1e-9 || std::abs(a[k] - 1) < 1e-9) EXPECT_NEAR(b[k], a[k], 1e-12) << "vertex " << v;
  }
  EXPECT_LT(element_quality(out, 1.0 / n).angle_deviation_mean_deg, element_quality(q, 1.0 / n).angle_deviation_mean_deg);
}

TEST(RelaxQuads, NonQuadFacesKeepTheirVerticesAndBadOptionsAreRefused) {
  QuadMesh q = quad_grid(4, 0.25);
  q.vertices(6, 0) += 0.05;
  q.faces.push_back({0, 1, 6});  // a stray triangle over the first quads' vertices
  const TriMesh plane = test::make_grid(2, 2, 1.0, 1.0);
  const QuadMesh out = relax_quads(q, plane, 0.25);
  for (int v : {0, 1, 6}) EXPECT_EQ((out.vertices.row(v) - q.vertices.row(v)).norm(), 0.0) << "vertex " << v;
  EXPECT_THROW(relax_quads(q, plane, 0.0), InputError);
  RelaxOptions bad;
  bad.max_displacement = -1;
  EXPECT_THROW(relax_quads(q, plane, 0.25, bad), InputError);
}

TEST(FeatureCurves, CubeHasTwelveEdgeCurvesBetweenEightCornersAndASquareFourSides) {
  const FeatureCurves cube = feature_curves(test::make_cube(3), 40);
  EXPECT_EQ(cube.curves.size(), 12u);
  int corners = 0;
  for (char c : cube.corner) corners += c;
  EXPECT_EQ(corners, 8);
  for (const auto& c : cube.curves) {
    EXPECT_EQ(c.segments(), 3);
    EXPECT_FALSE(c.closed);
    EXPECT_FALSE(c.boundary);
  }
  const FeatureCurves square = feature_curves(test::make_grid(3, 2, 1.0, 1.0), 40);
  EXPECT_EQ(square.curves.size(), 4u) << "the boundary loop, cut at the square's corners";
  for (const auto& c : square.curves) EXPECT_TRUE(c.boundary);
  const FeatureCurves none = feature_curves(test::make_cube(3), 180);
  EXPECT_TRUE(none.curves.empty());
}

TEST(FeatureCurves, ClosestPointSlidesAlongItsOwnStretchOnly) {
  FeatureCurve c;  // a hairpin: two parallel stretches 0.1 apart
  c.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 0.1, 0}, {1, 0.1, 0}, {0, 0.1, 0}};
  const CurvePoint near_start = closest_on_curve(c, 0, 0.5, {0.5, 0.09, 0});
  EXPECT_EQ(near_start.segment, 0);
  EXPECT_NEAR(near_start.position.y(), 0.0, 1e-15);
  const CurvePoint anywhere = closest_on_curve(c, 0, 100, {0.5, 0.09, 0});
  EXPECT_EQ(anywhere.segment, 4);
}

}  // namespace
}  // namespace lq::relax
