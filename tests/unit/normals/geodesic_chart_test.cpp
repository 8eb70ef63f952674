#include "lq/normals/geodesic_chart.h"

#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "lq/mesh/face_geometry.h"
#include "lq/util/errors.h"
#include "test_meshes.h"

namespace lq {
namespace {

int face_near(const TriMesh& mesh, const Eigen::Vector3d& p) {
  const Eigen::MatrixX3d C = face_barycenters(mesh);
  int best = 0;
  for (int f = 1; f < C.rows(); ++f)
    if ((C.row(f).transpose() - p).norm() < (C.row(best).transpose() - p).norm()) best = f;
  return best;
}

std::vector<int> reached(const GeodesicChart& chart, int nv) {
  std::vector<int> out;
  for (int v = 0; v < nv; ++v)
    if (std::isfinite(chart.vertex_distance(v))) out.push_back(v);
  return out;
}

double chart_distance(const GeodesicChart& chart, int v, int w) {
  double a[2], b[2];
  chart.vertex_chart(v, a);
  chart.vertex_chart(w, b);
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

TEST(GeodesicChart, IsAnIsometryOnAPlane) {
  const TriMesh mesh = test::make_grid(40, 40);
  const GeodesicBallMesh gm(mesh);
  GeodesicChart chart(gm);
  const int src = face_near(mesh, {0.5, 0.5, 0});
  const auto& faces = chart.compute(src, 0.3);
  ASSERT_GT(faces.size(), 300u);
  const std::vector<int> vs = reached(chart, static_cast<int>(mesh.n_vertices()));
  ASSERT_GT(vs.size(), 150u);
  const Eigen::Vector3d c = face_barycenters(mesh).row(src).transpose();
  for (int v : vs) {
    double u[2];
    chart.vertex_chart(v, u);
    EXPECT_NEAR(std::hypot(u[0], u[1]), chart.vertex_distance(v), 1e-12) << "|u| = d, vertex " << v;
    EXPECT_NEAR(chart.vertex_distance(v), (to_eigen(mesh.point(VertexHandle(v))) - c).norm(), 1e-9);
    for (int w : {vs.front(), vs[vs.size() / 2], vs.back()}) {
      const double exact =
          (to_eigen(mesh.point(VertexHandle(v))) - to_eigen(mesh.point(VertexHandle(w)))).norm();
      EXPECT_NEAR(chart_distance(chart, v, w), exact, 1e-9) << "vertices " << v << ", " << w;
    }
  }
  // Every face of the chart carries its corners' chart positions.
  for (const ChartFace& f : faces) {
    int k = 0;
    for (auto h : mesh.fh_range(FaceHandle(f.face))) {
      double u[2];
      chart.vertex_chart(mesh.from_vertex_handle(h).idx(), u);
      EXPECT_EQ(f.u[k][0], u[0]);
      EXPECT_EQ(f.u[k][1], u[1]);
      ++k;
    }
  }
}

TEST(GeodesicChart, IsAnIsometryOnACylinder) {
  // A faceted cylinder is developable: unrolled, vertex (i, j) sits at (i·chord, z).
  const int nu = 64, nv = 96;
  const double R = 1, H = 3, chord = 2 * R * std::sin(M_PI / nu);
  const TriMesh mesh = test::make_cylinder(R, H, nu, nv);
  const GeodesicBallMesh gm(mesh);
  GeodesicChart chart(gm);
  const int src = face_near(mesh, {-R, 0.01, H / 2});  // around i = nu/2
  chart.compute(src, 1.5);  // less than half the circumference: the front does not wrap around
  const std::vector<int> vs = reached(chart, static_cast<int>(mesh.n_vertices()));
  ASSERT_GT(vs.size(), 500u);
  auto unrolled = [&](int v) {
    return Eigen::Vector2d((v % nu) * chord, H * (v / nu) / nv);
  };
  double worst = 0;
  for (int v : vs)
    for (int w : {vs.front(), vs[vs.size() / 3], vs.back()}) {
      const double exact = (unrolled(v) - unrolled(w)).norm();
      worst = std::max(worst, std::abs(chart_distance(chart, v, w) - exact));
    }
  EXPECT_LT(worst, 1e-9) << "chart distances on a developable surface";
}

TEST(GeodesicChart, SphereDistortionIsSmallNearTheSource) {
  // Chart distances between points within ρ of the source against great-circle distances: the
  // exponential map of a unit sphere stretches them by O(ρ²) (about ρ²/6 at ρ = 0.3).
  const TriMesh mesh = test::make_icosphere(5, 1.0);
  const GeodesicBallMesh gm(mesh);
  GeodesicChart chart(gm);
  const int src = face_near(mesh, Eigen::Vector3d(1, 1, 1).normalized());
  const double rho = 0.3;
  chart.compute(src, rho);
  const std::vector<int> vs = reached(chart, static_cast<int>(mesh.n_vertices()));
  double worst = 0;
  int pairs = 0;
  for (size_t i = 0; i < vs.size(); i += 7)
    for (size_t j = i + 1; j < vs.size(); j += 11) {
      const int v = vs[i], w = vs[j];
      if (chart.vertex_distance(v) > rho || chart.vertex_distance(w) > rho) continue;
      const Eigen::Vector3d a = to_eigen(mesh.point(VertexHandle(v))).normalized();
      const Eigen::Vector3d b = to_eigen(mesh.point(VertexHandle(w))).normalized();
      const double exact = std::atan2(a.cross(b).norm(), a.dot(b));
      if (exact < 0.05) continue;
      worst = std::max(worst, std::abs(chart_distance(chart, v, w) - exact) / exact);
      ++pairs;
    }
  ASSERT_GT(pairs, 100);
  EXPECT_LT(worst, 0.03) << "relative chart distortion within 0.3 of the source";
  std::printf("[ info ] icosphere(5), rho 0.3: max relative chart distortion %.3f%%\n", 100 * worst);
}

TEST(GeodesicChart, SameDistancesAsTheBall) {
  TriMesh mesh = test::make_icosphere(4, 1.0);
  test::displace_randomly(mesh, 0.01, 3);
  const GeodesicBallMesh gm(mesh);
  GeodesicChart chart(gm);
  GeodesicBall ball(gm);
  for (int src : {0, 100, 2000}) {
    chart.compute(src, 0.4);
    ball.compute(src, 0.4);
    for (int v = 0; v < static_cast<int>(mesh.n_vertices()); ++v) {
      const double a = chart.vertex_distance(v), b = ball.vertex_distance(v);
      if (std::isfinite(a) || std::isfinite(b)) ASSERT_EQ(a, b) << "vertex " << v;
    }
  }
  EXPECT_THROW(chart.compute(-1, 0.1), InputError);
  EXPECT_THROW(chart.compute(0, -1), InputError);
}

}  // namespace
}  // namespace lq
