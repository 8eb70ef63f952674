#include <cmath>
#include <limits>
#include <random>

#include <CGAL/Simple_cartesian.h>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "lq/relax/input_surface.h"
#include "lq/util/errors.h"
#include "test_meshes.h"

namespace lq::relax {
namespace {
using namespace lq::test;

// Distance from x to every face of positive area, one by one (the definition of the closest point).
double brute_force_distance(const TriMesh& mesh, const Eigen::Vector3d& x) {
  using K = CGAL::Simple_cartesian<double>;
  double best2 = std::numeric_limits<double>::infinity();
  for (auto f : mesh.faces()) {
    K::Point_3 p[3];
    int k = 0;
    for (auto v : mesh.fv_range(f)) {
      const auto q = mesh.point(v);
      p[k++] = K::Point_3(q[0], q[1], q[2]);
    }
    const K::Triangle_3 t(p[0], p[1], p[2]);
    if (t.is_degenerate()) continue;
    best2 = std::min(best2, CGAL::squared_distance(K::Point_3(x.x(), x.y(), x.z()), t));
  }
  return std::sqrt(best2);
}

TEST(InputSurface, FootPointOnOneTriangleHasKnownAnswersInEachRegion) {
  TriMesh one;
  const auto a = one.add_vertex({0, 0, 0}), b = one.add_vertex({2, 0, 0}), c = one.add_vertex({0, 2, 0});
  one.add_face(a, b, c);
  const InputSurface surface(one);
  const SurfacePoint from = surface.closest(Eigen::Vector3d(0.5, 0.5, 0));
  ASSERT_EQ(from.face, 0);
  const std::pair<Eigen::Vector3d, Eigen::Vector3d> cases[] = {
      {{0.5, 0.5, 3}, {0.5, 0.5, 0}},  // interior
      {{-1, -1, 1}, {0, 0, 0}},        // vertex a
      {{3, -1, 0}, {2, 0, 0}},         // vertex b
      {{-0.5, 4, -1}, {0, 2, 0}},      // vertex c
      {{1, -5, 2}, {1, 0, 0}},         // edge ab
      {{2, 2, 0}, {1, 1, 0}},          // edge bc
      {{-3, 1, 0}, {0, 1, 0}},         // edge ca
  };
  for (const auto& [x, foot] : cases) {
    EXPECT_LT((surface.closest_near(x, from).position - foot).norm(), 1e-15) << x.transpose();
    EXPECT_LT((surface.closest(x).position - foot).norm(), 1e-15) << x.transpose();
    EXPECT_NEAR(surface.distance_to_face(x, from), (x - foot).norm(), 1e-15) << x.transpose();
  }
}

TEST(InputSurface, WalkFootPointIsCgalsOnRandomTriangles) {
  using K = CGAL::Simple_cartesian<double>;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 200; ++t) {
    TriMesh one;
    Eigen::Vector3d c[3];
    OpenMesh::VertexHandle h[3];
    for (int k = 0; k < 3; ++k) {
      c[k] = Eigen::Vector3d(u(rng), u(rng), u(rng));
      h[k] = one.add_vertex({c[k].x(), c[k].y(), c[k].z()});
    }
    one.add_face(h[0], h[1], h[2]);
    const InputSurface surface(one);
    const SurfacePoint from = surface.closest(c[0]);
    const K::Triangle_3 tri(K::Point_3(c[0].x(), c[0].y(), c[0].z()), K::Point_3(c[1].x(), c[1].y(), c[1].z()),
                            K::Point_3(c[2].x(), c[2].y(), c[2].z()));
    for (int i = 0; i < 20; ++i) {
      const Eigen::Vector3d x(2 * u(rng), 2 * u(rng), 2 * u(rng));
      const K::Point_3 p = K().construct_projected_point_3_object()(tri, K::Point_3(x.x(), x.y(), x.z()));
      EXPECT_LT((surface.closest_near(x, from).position - Eigen::Vector3d(p.x(), p.y(), p.z())).norm(), 1e-12)
          << "triangle " << t << " point " << i;
    }
  }
}

TEST(InputSurface, ClosestPointIsTheBruteForceOneNearAndFarFromTheSurface) {
  const TriMesh sphere = make_icosphere(3);
  const InputSurface surface(sphere);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.6, 1.6);
  for (int t = 0; t < 300; ++t) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    const SurfacePoint p = surface.closest(x);
    ASSERT_GE(p.face, 0);
    EXPECT_EQ(p.triangle, p.face);
    EXPECT_NEAR((p.position - x).norm(), brute_force_distance(sphere, x), 1e-12) << "case " << t;
    EXPECT_NEAR(surface.distance_to_face(x, p), (p.position - x).norm(), 1e-12) << "case " << t;
  }
}

TEST(InputSurface, WalkFindsTheSameFootPointAsTheSearchOnASmoothSurface) {
  const TriMesh sphere = make_icosphere(4);
  const InputSurface surface(sphere);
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
  const InputSurface surface(plate);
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
  const InputSurface surface(plate);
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
  EXPECT_THROW(InputSurface{flat}, InputError);
}

}  // namespace
}  // namespace lq::relax
