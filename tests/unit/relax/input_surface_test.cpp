#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "lq/relax/input_surface.h"
#include "lq/relax/triangle_closest_point.h"
#include "lq/util/errors.h"
#include "test_meshes.h"

namespace lq::relax {
namespace {
using namespace lq::test;

// Distance from x to the closest of many points of the triangle (barycentric lattice): an upper
// bound of the true distance, within the lattice's spacing of it.
double sampled_distance(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c, int n) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double u = double(i) / n, v = double(j) / n;
      best = std::min(best, (a + u * (b - a) + v * (c - a) - x).norm());
    }
  return best;
}

TEST(TriangleClosestPoint, KnownAnswersInEachRegion) {
  const Eigen::Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  EXPECT_LT((closest_point_on_triangle({0.5, 0.5, 3}, a, b, c) - Eigen::Vector3d(0.5, 0.5, 0)).norm(), 1e-15);
  EXPECT_LT((closest_point_on_triangle({-1, -1, 1}, a, b, c) - a).norm(), 1e-15) << "vertex region of a";
  EXPECT_LT((closest_point_on_triangle({3, -1, 0}, a, b, c) - b).norm(), 1e-15) << "vertex region of b";
  EXPECT_LT((closest_point_on_triangle({1, -5, 2}, a, b, c) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15) << "edge ab";
  EXPECT_LT((closest_point_on_triangle({2, 2, 0}, a, b, c) - Eigen::Vector3d(1, 1, 0)).norm(), 1e-15) << "edge bc";
  EXPECT_LT((closest_point_on_triangle({-3, 1, 0}, a, b, c) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-15) << "edge ca";
  // Degenerate (collinear) triangle: the closest point of its segments.
  EXPECT_LT((closest_point_on_triangle({1, 1, 0}, a, b, Eigen::Vector3d(1, 0, 0)) - Eigen::Vector3d(1, 0, 0)).norm(),
            1e-15);
}

TEST(TriangleClosestPoint, NeverFartherThanAnySampleOfTheTriangle) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 200; ++t) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng)),
        x(2 * u(rng), 2 * u(rng), 2 * u(rng));
    const Eigen::Vector3d p = closest_point_on_triangle(x, a, b, c);
    const double d = (p - x).norm(), sampled = sampled_distance(x, a, b, c, 60);
    EXPECT_LE(d, sampled + 1e-12) << "case " << t;
    EXPECT_GE(d, sampled - 4.0 / 60) << "case " << t;  // lattice spacing bounds the sampling error
    // p lies in the triangle's plane (a non-degenerate triangle here).
    EXPECT_NEAR((p - a).dot((b - a).cross(c - a).normalized()), 0.0, 1e-12) << "case " << t;
  }
}

double brute_force_distance(const TriMesh& mesh, const Eigen::Vector3d& x) {
  double best = std::numeric_limits<double>::infinity();
  for (auto f : mesh.faces()) {
    Eigen::Vector3d p[3];
    int k = 0;
    for (auto v : mesh.fv_range(f)) p[k++] = to_eigen(mesh.point(v));
    best = std::min(best, (closest_point_on_triangle(x, p[0], p[1], p[2]) - x).norm());
  }
  return best;
}

TEST(InputSurface, ClosestPointIsTheBruteForceOneNearAndFarFromTheSurface) {
  const TriMesh sphere = make_icosphere(3);
  for (double cell : {0.05, 0.3, 5.0}) {
    const InputSurface surface(sphere, cell);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.6, 1.6);
    for (int t = 0; t < 300; ++t) {
      const Eigen::Vector3d x(u(rng), u(rng), u(rng));
      const SurfacePoint p = surface.closest(x);
      ASSERT_GE(p.face, 0);
      EXPECT_NEAR((p.position - x).norm(), brute_force_distance(sphere, x), 1e-12) << "cell " << cell << " case " << t;
      EXPECT_NEAR(surface.distance_to_face(x, p), (p.position - x).norm(), 1e-15);
    }
  }
}

TEST(InputSurface, WalkFindsTheSameFootPointAsTheSearchOnASmoothSurface) {
  const TriMesh sphere = make_icosphere(4);
  const InputSurface surface(sphere, 0.1);
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0, 1);
  for (int t = 0; t < 200; ++t) {
    const Eigen::Vector3d on = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const SurfacePoint from = surface.closest(on);
    // A tangential move of about a tenth of the radius, slightly off the surface.
    const Eigen::Vector3d x = (on + 0.1 * Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized() * 1.01;
    const SurfacePoint walked = surface.closest_near(x, from);
    EXPECT_NEAR((walked.position - x).norm(), brute_force_distance(sphere, x), 1e-12) << "case " << t;
  }
}

TEST(InputSurface, WalkStaysOnItsOwnSheetOfAThinPart) {
  // A box 1 x 1 x 0.02: its top and bottom sheets are 0.02 apart, joined only at the side walls.
  TriMesh plate = make_cube(8);
  for (auto v : plate.vertices()) {
    auto p = plate.point(v);
    p[2] *= 0.02;
    plate.set_point(v, p);
  }
  const InputSurface surface(plate, 0.1);
  const SurfacePoint top = surface.closest(Eigen::Vector3d(0.5, 0.5, 0.0201));
  ASSERT_NEAR(top.position.z(), 0.02, 1e-15);
  const Eigen::Vector3d x(0.55, 0.5, 0.004);  // nearer to the bottom sheet
  EXPECT_NEAR(surface.closest(x).position.z(), 0.0, 1e-15) << "the search from scratch takes the nearest sheet";
  const SurfacePoint walked = surface.closest_near(x, top);
  EXPECT_NEAR(walked.position.z(), 0.02, 1e-15) << "the walk keeps the top sheet";
  EXPECT_NEAR(walked.position.x(), 0.55, 1e-12);
}

TEST(InputSurface, ZeroAreaFacesAreNeverReturnedAndAnAllDegenerateMeshIsRefused) {
  const TriMesh plate = soup_mesh(thin_plate_with_coincident_rim(1.0, 0.1, 6, 2));
  const InputSurface surface(plate, 0.1);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  for (int t = 0; t < 200; ++t) {
    const Eigen::Vector3d x(u(rng), u(rng), 0.5 * u(rng));
    const SurfacePoint p = surface.closest(x);
    EXPECT_GT(surface.normal(p.face).norm(), 0.5) << "case " << t;
    EXPECT_NEAR((p.position - x).norm(), brute_force_distance(plate, x), 1e-12) << "case " << t;
  }
  TriMesh flat;
  const auto a = flat.add_vertex({0, 0, 0}), b = flat.add_vertex({1, 0, 0}), c = flat.add_vertex({2, 0, 0});
  flat.add_face(a, b, c);
  EXPECT_THROW(InputSurface(flat, 0.1), InputError);
}

}  // namespace
}  // namespace lq::relax
