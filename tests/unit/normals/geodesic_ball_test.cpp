#include "lq/normals/geodesic_ball.h"

#include <cmath>
#include <random>
#include <set>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "lq/mesh/face_geometry.h"
#include "lq/util/errors.h"
#include "normals_test_meshes.h"
#include "test_meshes.h"

namespace lq {
namespace {

// The face of a grid whose barycenter is nearest to (x, y).
int nearest_face(const Eigen::MatrixX3d& C, double x, double y) {
  int best = 0;
  double bd = 1e300;
  for (int f = 0; f < C.rows(); ++f) {
    const double d = std::hypot(C(f, 0) - x, C(f, 1) - y);
    if (d < bd) {
      bd = d;
      best = f;
    }
  }
  return best;
}

TEST(TriangleDiskArea, KnownValues) {
  const double a[2] = {0, 0}, b[2] = {10, 0}, c[2] = {0, 10};
  const double in[2] = {2, 2};
  EXPECT_NEAR(triangle_disk_area(a, b, c, in, 1.0), M_PI, 1e-12) << "disk inside the triangle";
  const double far[2] = {-5, -5};
  EXPECT_NEAR(triangle_disk_area(a, b, c, far, 1.0), 0.0, 1e-12) << "disk outside";
  const double corner[2] = {0, 0};
  EXPECT_NEAR(triangle_disk_area(a, b, c, corner, 1.0), M_PI / 4, 1e-12) << "right-angle corner";
  EXPECT_NEAR(triangle_disk_area(a, b, c, corner, 100.0), 50.0, 1e-9) << "triangle inside disk";
  // Disk centred on the hypotenuse's midpoint, radius 1: half disk.
  const double mid[2] = {5, 5};
  EXPECT_NEAR(triangle_disk_area(a, b, c, mid, 1.0), M_PI / 2, 1e-12) << "half disk";
  // Orientation does not matter.
  EXPECT_NEAR(triangle_disk_area(a, c, b, in, 1.0), M_PI, 1e-12);
  // Circular segment: disk at (0,-0.5) radius 1 cut by the edge y = 0 on a wide triangle.
  const double a2[2] = {-10, 0}, b2[2] = {10, 0}, c2[2] = {0, 10}, seg[2] = {0, -0.5};
  const double theta = 2 * std::acos(0.5);
  EXPECT_NEAR(triangle_disk_area(a2, b2, c2, seg, 1.0), 0.5 * (theta - std::sin(theta)), 1e-12);
}

// Independent reference: the disk/triangle area as a sum of signed sector and triangle pieces over
// the fans (center, edge), one atan2 per sector.
double fan_piece(double ax, double ay, double bx, double by, double r) {
  auto cross = [](double px, double py, double qx, double qy) { return px * qy - py * qx; };
  auto sector = [&](double px, double py, double qx, double qy) {
    return 0.5 * r * r * std::atan2(cross(px, py, qx, qy), px * qx + py * qy);
  };
  const double dx = bx - ax, dy = by - ay;
  const double a = dx * dx + dy * dy;
  if (a <= 0) return 0;
  const double b = ax * dx + ay * dy;
  const double c = ax * ax + ay * ay - r * r;
  const double disc = b * b - a * c;
  if (disc <= 0) return sector(ax, ay, bx, by);
  const double t1 = (-b - std::sqrt(disc)) / a, t2 = (-b + std::sqrt(disc)) / a;
  if (t2 <= 0 || t1 >= 1) return sector(ax, ay, bx, by);
  const double s1 = std::max(t1, 0.0), s2 = std::min(t2, 1.0);
  const double px = ax + s1 * dx, py = ay + s1 * dy, qx = ax + s2 * dx, qy = ay + s2 * dy;
  return sector(ax, ay, px, py) + 0.5 * cross(px, py, qx, qy) + sector(qx, qy, bx, by);
}

double reference_disk_area(const double a[2], const double b[2], const double c[2],
                           const double o[2], double r) {
  const double P[3][2] = {{a[0] - o[0], a[1] - o[1]}, {b[0] - o[0], b[1] - o[1]},
                          {c[0] - o[0], c[1] - o[1]}};
  double s = 0;
  for (int k = 0; k < 3; ++k) s += fan_piece(P[k][0], P[k][1], P[(k + 1) % 3][0], P[(k + 1) % 3][1], r);
  return std::abs(s);
}

TEST(TriangleDiskArea, MatchesTheSectorFormulaOnRandomTriangles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  int cut = 0;
  for (int i = 0; i < 20000; ++i) {
    const double a[2] = {u(rng), u(rng)}, b[2] = {u(rng), u(rng)}, c[2] = {u(rng), u(rng)};
    const double o[2] = {0.5 * u(rng), 0.5 * u(rng)};
    const double r = 0.05 + std::abs(u(rng));
    const double ref = reference_disk_area(a, b, c, o, r);
    const double got = triangle_disk_area(a, b, c, o, r);
    const double full = 0.5 * std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    cut += ref > 1e-9 && ref < std::min(full, M_PI * r * r) - 1e-9;
    ASSERT_NEAR(got, ref, 1e-11 * (1 + ref)) << "triangle " << i;
  }
  EXPECT_GT(cut, 5000) << "most random cases should be partial overlaps";
  // Near-tangent and short arcs (the kernel rim: chord much shorter than r), both series and atan2.
  for (double r : {1.0, 10.0, 100.0, 1000.0}) {
    const double a[2] = {-0.3, r - 0.01}, b[2] = {0.4, r - 0.02}, c[2] = {0.1, r + 0.3};
    const double o[2] = {0, 0};
    EXPECT_NEAR(triangle_disk_area(a, b, c, o, r), reference_disk_area(a, b, c, o, r), 1e-10)
        << "r " << r;
  }
}

TEST(GeodesicBall, PlaneDistancesAndAreasAreExact) {
  const TriMesh mesh = test::make_grid(40, 40);  // h = 0.025
  const Eigen::MatrixX3d C = face_barycenters(mesh);
  const Eigen::VectorXd A = face_areas(mesh);
  const int src = nearest_face(C, 0.5, 0.5);
  const double r = 0.3;
  const auto ball = geodesic_ball(mesh, src, r);
  ASSERT_FALSE(ball.empty());
  EXPECT_EQ(ball.front().face, src);
  EXPECT_EQ(ball.front().distance, 0.0);
  double area = 0, max_rel = 0;
  std::set<int> seen;
  for (const auto& b : ball) {
    EXPECT_TRUE(seen.insert(b.face).second) << "face " << b.face << " listed twice";
    const double exact = (C.row(b.face) - C.row(src)).norm();
    // Exact inside the ball; faces beyond r (cut by the rim only) see the ring of vertices just
    // outside, whose values may miss a triangle update from farther out.
    EXPECT_NEAR(b.distance, exact, exact <= r ? 1e-9 : 1e-3 * exact) << "plane, face " << b.face;
    if (exact > 0.05) max_rel = std::max(max_rel, std::abs(b.distance - exact) / exact);
    EXPECT_GT(b.area, 0) << "face " << b.face;
    EXPECT_LE(b.area, A[b.face] * (1 + 1e-12)) << "face " << b.face;
    area += b.area;
  }
  EXPECT_LT(max_rel, 0.05);
  // Every face cut by the circle is listed with its partial area, so the areas add up to the disk.
  EXPECT_NEAR(area, M_PI * r * r, 1e-9 * r * r) << "sum of partial areas on a plane";
  // Every face with its barycenter inside the ball is listed.
  for (int f = 0; f < C.rows(); ++f) {
    if ((C.row(f) - C.row(src)).norm() < r - 1e-9) {
      EXPECT_TRUE(seen.count(f)) << "face " << f << " inside the ball is missing";
    }
  }
}

TEST(GeodesicBall, RimFaceGetsItsPartialArea) {
  // A face cut by the circle: its weight is the analytic area of the cut, not the face area.
  const TriMesh mesh = test::make_grid(10, 10);  // h = 0.1
  const Eigen::MatrixX3d C = face_barycenters(mesh);
  const Eigen::VectorXd A = face_areas(mesh);
  const int src = nearest_face(C, 0.5, 0.5);
  const double r = 0.23;
  const auto ball = geodesic_ball(mesh, src, r);
  int partial = 0;
  for (const auto& b : ball) {
    // Analytic: the triangle in the z=0 plane against the disk around c(src).
    double P[3][2];
    int k = 0;
    for (auto v : mesh.fv_range(FaceHandle(b.face))) {
      P[k][0] = mesh.point(v)[0];
      P[k][1] = mesh.point(v)[1];
      ++k;
    }
    const double c[2] = {C(src, 0), C(src, 1)};
    const double exact = triangle_disk_area(P[0], P[1], P[2], c, r);
    EXPECT_NEAR(b.area, exact, 1e-12) << "face " << b.face;
    if (exact < A[b.face] * 0.99) ++partial;
  }
  EXPECT_GT(partial, 10) << "the rim must contain faces with partial area";
}

TEST(GeodesicBall, SphereWithinFivePercentBeyondTwoEdges) {
  const TriMesh mesh = test::make_icosphere(4, 1.0);
  const double h = mean_edge_length(mesh);
  const Eigen::MatrixX3d C = face_barycenters(mesh);
  GeodesicBallMesh gm(mesh);
  GeodesicBall ball(gm);
  double max_rel = 0;
  int checked = 0;
  for (int src : {0, 100, 2500}) {
    for (const auto& b : ball.compute(src, 1.2)) {
      const Eigen::Vector3d p = C.row(src).transpose(), q = C.row(b.face).transpose();
      // Great-circle distance through the barycenters' directions, at their mean radius.
      const double R = 0.5 * (p.norm() + q.norm());
      const double exact = R * std::atan2(p.cross(q).norm(), p.dot(q));
      if (exact < 2 * h) continue;
      const double rel = std::abs(b.distance - exact) / exact;
      max_rel = std::max(max_rel, rel);
      EXPECT_LT(rel, 0.05) << "icosphere(4) source " << src << " face " << b.face
                           << " geodesic " << b.distance << " exact " << exact;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  RecordProperty("sphere_max_rel_error", std::to_string(max_rel));
  std::printf("[ info ] icosphere(4): max relative distance error beyond 2h: %.4f%%\n",
              100 * max_rel);
}

TEST(GeodesicBall, ParallelPlatesAreFarApart) {
  // A U: plate z=0 from x=0 to L, a wall at x=L, plate z=g back to x=0. The two plates' ends at
  // x=0 are g apart in space but 2L+g along the surface.
  const double L = 1.0, g = 0.05, width = 0.4;
  const auto strip = test::make_strip({{0, 0}, {L, 0}, {L, g}, {0, g}}, 0.025, 16, width);
  const TriMesh& mesh = strip.mesh;
  int src = 0;  // a face near u=0.05, y = width/2
  double bd = 1e300;
  for (size_t f = 0; f < strip.face_u.size(); ++f) {
    const double d = std::hypot(strip.face_u[f] - 0.05, strip.face_y[f] - width / 2);
    if (d < bd) {
      bd = d;
      src = static_cast<int>(f);
    }
  }
  const Eigen::MatrixX3d C = face_barycenters(mesh);
  GeodesicBallMesh gm(mesh);
  GeodesicBall ball(gm);
  // Small ball: nothing of the upper plate, although it is Euclidean-near.
  for (const auto& b : ball.compute(src, 0.5)) {
    EXPECT_LT(C(b.face, 2), g / 2) << "face " << b.face << " of the upper plate in a ball of 0.5";
  }
  // Large ball: distances are the unfolded ones, the long way round.
  int upper = 0;
  for (const auto& b : ball.compute(src, 3.0)) {
    const double exact = std::hypot(strip.face_u[b.face] - strip.face_u[src],
                                    strip.face_y[b.face] - strip.face_y[src]);
    if (exact < 0.05) continue;
    EXPECT_NEAR(b.distance, exact, 0.05 * exact) << "face " << b.face;
    if (C(b.face, 2) > g * 0.99 && C(b.face, 0) < 0.1) {
      ++upper;
      EXPECT_GT(b.distance, 2 * L - 0.2) << "upper-plate face " << b.face << " reached by a shortcut";
    }
  }
  EXPECT_GT(upper, 0);
}

TEST(GeodesicBall, ReusedWorkspaceGivesIdenticalBalls) {
  TriMesh mesh = test::make_icosphere(3, 1.0);
  test::displace_randomly(mesh, 0.02, 7);
  GeodesicBallMesh gm(mesh);
  GeodesicBall a(gm), b(gm);
  const auto first = a.compute(17, 0.5);
  a.compute(300, 0.9);
  const auto again = a.compute(17, 0.5);
  const auto other = b.compute(17, 0.5);
  ASSERT_EQ(first.size(), again.size());
  ASSERT_EQ(first.size(), other.size());
  for (size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].face, again[i].face);
    EXPECT_EQ(first[i].distance, again[i].distance);
    EXPECT_EQ(first[i].area, again[i].area);
    EXPECT_EQ(first[i].distance, other[i].distance);
  }
  // Vertex distances are reported for accepted vertices.
  for (int v : a.vertices()) EXPECT_LE(a.vertex_distance(v), 0.5);
}

TEST(GeodesicBall, RejectsBadArguments) {
  const TriMesh mesh = test::make_grid(2, 2);
  GeodesicBallMesh gm(mesh);
  GeodesicBall ball(gm);
  EXPECT_THROW(ball.compute(-1, 0.1), InputError);
  EXPECT_THROW(ball.compute(8, 0.1), InputError);
  EXPECT_THROW(ball.compute(0, -0.1), InputError);
  EXPECT_THROW(ball.compute(0, std::nan("")), InputError);
  EXPECT_TRUE(ball.compute(0, 0.0).empty());
}

}  // namespace
}  // namespace lq
