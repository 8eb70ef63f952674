#include "lq/normals/filter_normals.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "lq/mesh/face_geometry.h"
#include "lq/mesh/mesh_from_soup.h"
#include "lq/util/errors.h"
#include "normals_test_meshes.h"
#include "test_meshes.h"

namespace lq {
namespace {

using Method = NormalFilterOptions::Method;

// The normals and the figures of one run, for assertions on both.
struct Filtered : NormalFilterStats {
  Eigen::MatrixX3d normals;
};
Filtered filtered(const TriMesh& mesh, const NormalFilterOptions& o) {
  Filtered r;
  r.normals = filter_normals(mesh, o, {}, &r);
  return r;
}

double deg(double rad) { return rad * 180.0 / M_PI; }
double angle_deg(const Eigen::RowVector3d& a, const Eigen::RowVector3d& b) {
  return deg(std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0)));
}

// Mean and max angle between n̂ and the radial direction through each barycenter.
std::pair<double, double> radial_deviation(const TriMesh& mesh, const Eigen::MatrixX3d& n) {
  const Eigen::MatrixX3d C = face_barycenters(mesh);
  double sum = 0, mx = 0;
  for (int f = 0; f < n.rows(); ++f) {
    const double a = angle_deg(n.row(f), C.row(f));
    sum += a;
    mx = std::max(mx, a);
  }
  return {sum / n.rows(), mx};
}

void expect_unit(const Eigen::MatrixX3d& n, const char* what) {
  for (int f = 0; f < n.rows(); ++f) {
    ASSERT_TRUE(n.row(f).allFinite()) << what << ": face " << f << " not finite";
    ASSERT_NEAR(n.row(f).norm(), 1.0, 1e-12) << what << ": face " << f;
  }
}

TEST(FilterNormals, PlaneKeepsItsNormal) {
  const TriMesh mesh = test::make_grid(20, 20);
  for (Method m : {Method::Gaussian, Method::Diffusion}) {
    NormalFilterOptions o;
    o.sigma = 0.1;
    o.method = m;
    const auto r = filtered(mesh, o);
    expect_unit(r.normals, "plane");
    for (int f = 0; f < r.normals.rows(); ++f)
      EXPECT_NEAR((r.normals.row(f) - Eigen::RowVector3d(0, 0, 1)).norm(), 0.0, 1e-12)
          << "plane, method " << int(m) << ", face " << f;
    EXPECT_EQ(r.flipped_faces, 0);
    EXPECT_LT(r.max_angle_deg, 1e-6);
    if (m == Method::Gaussian) {
      EXPECT_GT(r.mean_ball_faces, 20);
    }
  }
}

TEST(FilterNormals, SphereStaysRadial) {
  const TriMesh mesh = test::make_icosphere(3, 1.0);
  for (double sigma : {0.05, 0.1, 0.2}) {  // up to a fifth of the radius
    NormalFilterOptions o;
    o.sigma = sigma;
    const auto r = filtered(mesh, o);
    expect_unit(r.normals, "sphere");
    // The input face normals of icosphere(3) already deviate from radial by 0.35 degrees on average
    // (faces are not equilateral); filtering must not add to that.
    const auto [mean, mx] = radial_deviation(mesh, r.normals);
    std::printf("[ info ] icosphere(3), sigma %.2f: deviation from radial mean %.3f max %.3f deg\n",
                sigma, mean, mx);
    EXPECT_LT(mx, 1.0) << "icosphere(3), sigma " << sigma << ": max deviation from radial (deg)";
    EXPECT_LT(mean, 0.5) << "icosphere(3), sigma " << sigma;
    EXPECT_EQ(r.flipped_faces, 0);
  }
}

TEST(FilterNormals, NoisySphereDeviationFallsWithSigma) {
  TriMesh mesh = test::make_icosphere(4, 1.0);
  test::displace_randomly(mesh, 0.01, 3);
  double previous = 1e9;
  for (double sigma : {0.0, 0.03, 0.06, 0.12, 0.2}) {
    NormalFilterOptions o;
    o.sigma = sigma;
    const auto r = filtered(mesh, o);
    const double mean = radial_deviation(mesh, r.normals).first;
    EXPECT_LT(mean, previous) << "noisy icosphere(4), sigma " << sigma;
    previous = mean;
  }
  EXPECT_LT(previous, 1.0) << "sigma 0.2 should leave < 1 degree of noise";
}

TEST(FilterNormals, SigmaZeroIsTheInputExactly) {
  TriMesh mesh = test::make_icosphere(3, 1.0);
  test::displace_randomly(mesh, 0.05, 5);
  const Eigen::MatrixX3d N = face_normals(mesh);
  for (Method m : {Method::Gaussian, Method::Diffusion}) {
    NormalFilterOptions o;
    o.method = m;
    const auto r = filtered(mesh, o);
    for (int f = 0; f < N.rows(); ++f)
      for (int k = 0; k < 3; ++k)
        ASSERT_EQ(r.normals(f, k), N(f, k)) << "sigma 0, face " << f;
    EXPECT_EQ(r.mean_angle_deg, 0.0);
    EXPECT_EQ(r.flipped_faces, 0);
  }
}

TEST(FilterNormals, ThinFoldFlips) {
  // A flat strip with a Z-shaped overlap fold of width w = 0.1 (paper Fig. 5/8): the middle panel
  // runs backwards, its faces point down. With s = 0.4 > w the filtered normals there keep pointing
  // up, against their faces; with s well below w the fold is resolved.
  const double a = 1.0, w = 0.1, eps = 0.01, L = 2.0;
  const auto strip = test::make_strip({{0, 0}, {a, 0}, {a - w, eps}, {L, eps}}, 0.02, 10, 0.3);
  const TriMesh& mesh = strip.mesh;
  const Eigen::MatrixX3d N = face_normals(mesh);
  int backwards = 0;
  for (int f = 0; f < N.rows(); ++f) backwards += N(f, 2) < 0;
  ASSERT_GT(backwards, 0);
  NormalFilterOptions o;
  o.sigma = 0.4 / 2;
  const auto big = filtered(mesh, o);
  expect_unit(big.normals, "fold");
  int flipped_fold = 0;
  for (int f = 0; f < N.rows(); ++f) {
    if (N(f, 2) < 0) {
      EXPECT_LT(N.row(f).dot(big.normals.row(f)), 0)
          << "fold face " << f << " (u " << strip.face_u[f] << ") should point against n̂";
      flipped_fold += N.row(f).dot(big.normals.row(f)) < 0;
    } else {
      EXPECT_GT(big.normals(f, 2), 0) << "face " << f;
    }
  }
  EXPECT_EQ(big.flipped_faces, flipped_fold);
  EXPECT_GT(big.flipped_faces, backwards / 2);
  o.sigma = 0.02 / 2;  // s = 0.02 << w: the fold's middle keeps its own orientation
  const auto small = filtered(mesh, o);
  int middle_flipped = 0;
  for (int f = 0; f < N.rows(); ++f) {
    const double u = strip.face_u[f];
    if (N(f, 2) < 0 && u > a + 0.03 && u < a + w - 0.03)
      middle_flipped += N.row(f).dot(small.normals.row(f)) < 0;
  }
  EXPECT_EQ(middle_flipped, 0) << "a small s must not flip the fold's middle";
}

// The 1-D Dirac experiment of §3 on a strip with two creases d apart (each turning the profile by
// 10 degrees): the rate of turn of n̂ along the strip has one maximum (features merged) iff σ >= d/2.
struct CreaseProfile {
  double at_center = 0, at_crease = 0;
};
CreaseProfile crease_profile(double d, double sigma) {
  const double h = 0.02, width = 1.0, alpha = 10.0 * M_PI / 180.0, half = 1.0;
  // Profile: flat to -d/2, turn by alpha, straight to +d/2, turn by alpha, flat.
  const Eigen::Vector2d p1(-d / 2, 0);
  const Eigen::Vector2d p2 = p1 + d * Eigen::Vector2d(std::cos(alpha), std::sin(alpha));
  const Eigen::Vector2d p3 = p2 + half * Eigen::Vector2d(std::cos(2 * alpha), std::sin(2 * alpha));
  const auto strip = test::make_strip({{-d / 2 - half, 0}, p1, p2, p3}, h, 50, width);
  const TriMesh& mesh = strip.mesh;
  const int nf = static_cast<int>(mesh.n_faces());
  // Filter only the faces of the centre row (first triangle of each cell), for speed.
  NormalFilterOptions o;
  o.face_sigma = Eigen::VectorXd::Zero(nf);
  std::vector<int> row;
  for (int f = 0; f < nf; ++f)
    if (std::abs(strip.face_y[f] - width / 2) < h / 2 && f % 2 == 0) {
      o.face_sigma[f] = sigma;
      row.push_back(f);
    }
  const auto r = filtered(mesh, o);
  // Turning angle of n̂ in the xz plane along the arclength u, and its rate.
  std::sort(row.begin(), row.end(),
            [&](int x, int y) { return strip.face_u[x] < strip.face_u[y]; });
  std::vector<double> u, theta;
  for (int f : row) {
    u.push_back(strip.face_u[f]);
    theta.push_back(std::atan2(-r.normals(f, 0), r.normals(f, 2)));
  }
  const double u_center = half + d / 2, u_crease = half;  // arclength of the midpoint / 1st crease
  auto rate_at = [&](double uc) {
    size_t i = 1;
    while (i + 1 < u.size() && u[i] < uc) ++i;
    return (theta[i + 1] - theta[i - 1]) / (u[i + 1] - u[i - 1]);
  };
  return {rate_at(u_center), rate_at(u_crease)};
}

TEST(FilterNormals, DiracFeaturesMergeAtHalfS) {
  const double s = 0.5, d = 0.8 * s;  // two creases closer than s
  const auto merged = crease_profile(d, s / 2);
  EXPECT_GT(merged.at_center, merged.at_crease)
      << "sigma = s/2: creases " << d << " apart should merge into one maximum";
  const auto apart = crease_profile(d, 0.3 * s);
  EXPECT_LT(apart.at_center, apart.at_crease)
      << "sigma = 0.3 s < d/2: two maxima should persist";
}

// The clustered Gaussian (one geodesic chart per cluster of faces) against one geodesic ball per
// face: the same on a developable surface, close on curved and noisy ones, and where a chart tears
// (a tube thinner than the kernel) the faces concerned fall back to their own ball.
double max_angle_between(const Eigen::MatrixX3d& a, const Eigen::MatrixX3d& b, double* mean = nullptr) {
  double worst = 0, sum = 0;
  for (int f = 0; f < a.rows(); ++f) {
    const double x = angle_deg(a.row(f), b.row(f));
    worst = std::max(worst, x);
    sum += x;
  }
  if (mean) *mean = sum / a.rows();
  return worst;
}

// Filter twice with the same options: one geodesic ball per face, then shared charts.
struct ExactAndCharts {
  Filtered exact, charts;
};
ExactAndCharts exact_and_charts(const TriMesh& mesh, NormalFilterOptions o) {
  ExactAndCharts r;
  o.cluster_radius = 0;
  r.exact = filtered(mesh, o);
  o.cluster_radius = 1.0;
  r.charts = filtered(mesh, o);
  return r;
}

TEST(FilterNormals, ClusteredChartsMatchExactBallsOnACylinder) {
  const TriMesh mesh = test::make_cylinder(1.0, 3.0, 64, 96);
  NormalFilterOptions o;
  o.sigma = 0.2;
  const auto [exact, charts] = exact_and_charts(mesh, o);
  EXPECT_EQ(exact.mean_cluster_faces, 0);
  EXPECT_GT(charts.mean_cluster_faces, 20) << "faces share charts";
  EXPECT_LT(charts.exact_ball_faces, static_cast<int>(mesh.n_faces()) / 2)
      << "only faces near the two rims need their own ball";
  EXPECT_GT(charts.exact_ball_faces, 0) << "faces whose ball reaches a rim use their own ball";
  EXPECT_NEAR(charts.mean_ball_faces, exact.mean_ball_faces, 0.5);
  EXPECT_LT(max_angle_between(exact.normals, charts.normals), 1e-5) << "degrees, developable surface";
}

TEST(FilterNormals, ClusteredChartsGoAroundHoles) {
  // A developable cylinder with a square hole: straight chart lines across the hole would be
  // shortcuts, so members whose ball reaches the hole's rim use their own ball. The result must
  // equal one ball per face, as on the whole cylinder.
  const TriMesh full = test::make_cylinder(1.0, 3.0, 64, 96);
  const Eigen::MatrixX3d V = vertex_positions(full), C = face_barycenters(full);
  const Eigen::MatrixX3i F = face_indices(full);
  std::vector<int> keep;
  for (int f = 0; f < F.rows(); ++f)
    if (!(std::abs(C(f, 2) - 1.5) < 0.25 && C(f, 0) < -0.9)) keep.push_back(f);  // hole at x = -R
  Eigen::MatrixX3i G(keep.size(), 3);
  for (size_t i = 0; i < keep.size(); ++i) G.row(i) = F.row(keep[i]);
  const TriMesh mesh = mesh_from_soup(V, G);
  ASSERT_LT(mesh.n_faces(), full.n_faces());
  NormalFilterOptions o;
  o.sigma = 0.2;
  const auto [exact, charts] = exact_and_charts(mesh, o);
  EXPECT_GT(charts.mean_cluster_faces, 20);
  EXPECT_LT(max_angle_between(exact.normals, charts.normals), 1e-5) << "degrees";
}

TEST(FilterNormals, ClusteredChartsStayCloseToExactBallsOnANoisySphere) {
  TriMesh mesh = test::make_icosphere(5, 1.0);
  test::displace_randomly(mesh, 0.01, 5);
  NormalFilterOptions o;
  o.sigma = 0.1;
  const auto [exact, charts] = exact_and_charts(mesh, o);
  EXPECT_GT(charts.mean_cluster_faces, 20);
  double mean = 0;
  const double worst = max_angle_between(exact.normals, charts.normals, &mean);
  EXPECT_LT(mean, 0.05) << "degrees";
  EXPECT_LT(worst, 1.0) << "degrees";
  std::printf("[ info ] noisy icosphere(5), sigma 0.1: clustered vs exact mean %.4f max %.3f deg, "
              "%.1f faces per chart, %d exact balls\n", mean, worst, charts.mean_cluster_faces,
              charts.exact_ball_faces);
}

TEST(FilterNormals, ClusteredChartsFallBackToBallsWhereTheyTear) {
  // A tube of circumference 0.31 with a kernel radius of 0.3: the fronts meet behind the tube and
  // every chart tears there, so faces use their own geodesic ball and agree with the exact method.
  const TriMesh mesh = test::make_cylinder(0.05, 1.2, 16, 60);
  NormalFilterOptions o;
  o.sigma = 0.15;
  const auto [exact, charts] = exact_and_charts(mesh, o);
  EXPECT_GT(charts.exact_ball_faces, static_cast<int>(mesh.n_faces()) / 2);
  EXPECT_LT(max_angle_between(exact.normals, charts.normals), 0.5) << "degrees";
}

TEST(FilterNormals, ClusteredChartsFollowAVaryingSigma) {
  // A sizing field: σ grows with z from 0.05 to 0.15, and a band of faces has σ = 0 (kept exactly).
  TriMesh mesh = test::make_icosphere(5, 1.0);
  test::displace_randomly(mesh, 0.003, 9);
  const Eigen::MatrixX3d C = face_barycenters(mesh);
  NormalFilterOptions o;
  o.face_sigma.resize(C.rows());
  for (int f = 0; f < C.rows(); ++f)
    o.face_sigma[f] = std::abs(C(f, 2) - 0.3) < 0.05 ? 0.0 : 0.1 + 0.05 * C(f, 2);
  const auto [exact, charts] = exact_and_charts(mesh, o);
  EXPECT_GT(charts.mean_cluster_faces, 10);
  const Eigen::MatrixX3d N = face_normals(mesh);
  for (int f = 0; f < C.rows(); ++f)
    if (o.face_sigma[f] == 0)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(charts.normals(f, k), N(f, k)) << "σ = 0, face " << f;
  double mean = 0;
  const double worst = max_angle_between(exact.normals, charts.normals, &mean);
  EXPECT_LT(mean, 0.05) << "degrees";
  EXPECT_LT(worst, 1.0) << "degrees";
}

void expect_bitwise_equal(const Eigen::MatrixX3d& a, const Eigen::MatrixX3d& b, const char* what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  for (int f = 0; f < a.rows(); ++f)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(a(f, k), b(f, k)) << what << ", face " << f;
}

TEST(FilterNormals, ThreadCountDoesNotChangeTheResult) {
  TriMesh mesh = test::make_icosphere(4, 1.0);
  test::displace_randomly(mesh, 0.02, 11);
  NormalFilterOptions o;
  o.sigma = 0.08;
  o.threads = 1;
  const auto one = filtered(mesh, o);
  o.threads = 2;
  const auto two = filtered(mesh, o);
  o.threads = 3;
  const auto three = filtered(mesh, o);
  EXPECT_EQ(two.threads, 2);
  expect_bitwise_equal(one.normals, two.normals, "threads 1 vs 2");
  expect_bitwise_equal(one.normals, three.normals, "threads 1 vs 3");
  o.threads = 1;
  expect_bitwise_equal(filter_normals(mesh, o), one.normals, "without stats");
  EXPECT_EQ(one.mean_ball_faces, two.mean_ball_faces);
  // Clustered charts on a mesh cut into several Morton ranges: the same clusters, the same sums.
  TriMesh large = test::make_icosphere(6, 1.0);
  test::displace_randomly(large, 0.005, 12);
  o.sigma = 0.04;
  o.threads = 1;
  const auto c1 = filtered(large, o);
  o.threads = 2;
  const auto c2 = filtered(large, o);
  EXPECT_GT(c1.mean_cluster_faces, 10);
  expect_bitwise_equal(c1.normals, c2.normals, "clustered, threads 1 vs 2");
  // The diffusion solver's sums run over fixed row blocks: also bitwise identical.
  TriMesh big = test::make_icosphere(6, 1.0);  // 81920 faces: several CG blocks
  o.method = Method::Diffusion;
  o.threads = 1;
  const auto d1 = filtered(big, o);
  o.threads = 2;
  const auto d2 = filtered(big, o);
  expect_bitwise_equal(d1.normals, d2.normals, "diffusion, threads 1 vs 2");
}

TEST(FilterNormals, DiffusionAgreesWithGaussianOnSmoothMesh) {
  // Documented agreement (filter_normals.h): on a smooth mesh the two methods differ by a small
  // fraction of the normal variation they remove.
  const TriMesh mesh = test::make_torus(1.0, 0.4, 96, 40);
  NormalFilterOptions o;
  o.sigma = 0.08;
  const auto g = filtered(mesh, o);
  o.method = Method::Diffusion;
  const auto d = filtered(mesh, o);
  expect_unit(d.normals, "torus diffusion");
  const Eigen::Vector3d st = normal_angle_stats_deg(g.normals, d.normals);
  std::printf("[ info ] torus sigma 0.08: gaussian vs diffusion mean %.3f, 95%% %.3f, max %.3f deg\n",
              st[0], st[2], st[1]);
  EXPECT_LT(st[0], 1.0);
  EXPECT_LT(st[1], 2.0);
  // The direct (Cholesky) and iterative (CG) solvers give the same field.
  o.diffusion_solver = NormalFilterOptions::Solver::Direct;
  const auto direct = filtered(mesh, o);
  EXPECT_LT(normal_angle_stats_deg(direct.normals, d.normals)[1], 1e-2) << "CG vs Cholesky";
  o.diffusion_solver = NormalFilterOptions::Solver::Iterative;
  o.diffusion_steps = 4;
  const auto d4 = filtered(mesh, o);
  const Eigen::Vector3d st4 = normal_angle_stats_deg(g.normals, d4.normals);
  std::printf("[ info ] torus sigma 0.08, 4 steps: mean %.3f, max %.3f deg\n", st4[0], st4[1]);
  EXPECT_LT(st4[0], 1.0);
}

TEST(FilterNormals, DegenerateFacesGetTheirNeighbourhood) {
  // A grid with one triangle collapsed to zero area (a vertex moved onto the opposite edge).
  TriMesh mesh = test::make_grid(6, 6);
  // Face {id(i,j), id(i+1,j), id(i+1,j+1)} for i=j=2: move id(3,2) to the midpoint of the other two.
  auto id = [](int i, int j) { return j * 7 + i; };
  const auto p = 0.5 * (mesh.point(VertexHandle(id(2, 2))) + mesh.point(VertexHandle(id(3, 3))));
  mesh.set_point(VertexHandle(id(3, 2)), p);
  const Eigen::VectorXd A = face_areas(mesh);
  int degenerate = -1;
  for (int f = 0; f < A.rows(); ++f)
    if (A[f] == 0) degenerate = f;
  ASSERT_GE(degenerate, 0);
  for (double sigma : {0.0, 0.2})
    for (Method m : {Method::Gaussian, Method::Diffusion}) {
      NormalFilterOptions o;
      o.sigma = sigma;
      o.method = m;
      const auto r = filtered(mesh, o);
      expect_unit(r.normals, "degenerate");
      EXPECT_EQ(r.degenerate_faces, 1);
      EXPECT_GT(r.normals(degenerate, 2), 0.9)
          << "sigma " << sigma << " method " << int(m) << ": degenerate face gets ~ +z";
    }
  // The same on a finer grid, where balls are large enough for the clustered charts.
  TriMesh fine = test::make_grid(40, 40);
  auto fid = [](int i, int j) { return j * 41 + i; };
  fine.set_point(VertexHandle(fid(21, 20)),
                 0.5 * (fine.point(VertexHandle(fid(20, 20))) + fine.point(VertexHandle(fid(21, 21)))));
  NormalFilterOptions o;
  o.sigma = 0.1;
  const auto r = filtered(fine, o);
  EXPECT_GT(r.mean_cluster_faces, 10) << "charts were used";
  EXPECT_EQ(r.degenerate_faces, 1);
  expect_unit(r.normals, "degenerate, clustered");
  for (int f = 0; f < r.normals.rows(); ++f) ASSERT_GT(r.normals(f, 2), 0.999) << "face " << f;
}

TEST(FilterNormals, PerFaceSigmaOverridesSigma) {
  TriMesh mesh = test::make_icosphere(3, 1.0);
  test::displace_randomly(mesh, 0.03, 2);
  const Eigen::MatrixX3d N = face_normals(mesh);
  NormalFilterOptions o;
  o.sigma = 0.5;  // ignored
  o.face_sigma = Eigen::VectorXd::Constant(mesh.n_faces(), 0.1);
  for (int f = 0; f < o.face_sigma.size(); f += 2) o.face_sigma[f] = 0;
  const auto r = filtered(mesh, o);
  NormalFilterOptions u;
  u.sigma = 0.1;
  const auto uniform = filtered(mesh, u);
  for (int f = 0; f < N.rows(); ++f) {
    if (f % 2 == 0) {
      ASSERT_EQ(r.normals.row(f), N.row(f)) << "face " << f << " with sigma 0";
    } else {
      ASSERT_EQ(r.normals.row(f), uniform.normals.row(f)) << "face " << f << " with sigma 0.1";
    }
  }
}

TEST(FilterNormals, ReportsProgressAndCancels) {
  const TriMesh mesh = test::make_icosphere(3, 1.0);
  NormalFilterOptions o;
  o.sigma = 0.1;
  o.threads = 2;
  std::vector<double> seen;
  filter_normals(mesh, o, [&](double x, const std::string& phase) {
    EXPECT_EQ(phase, "filtering normals");
    seen.push_back(x);
    return true;
  });
  ASSERT_GE(seen.size(), 3u);
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
  int calls = 0;
  EXPECT_THROW(filter_normals(mesh, o,
                              [&](double, const std::string&) { return ++calls < 3; }),
               Cancelled);
  o.method = Method::Diffusion;
  EXPECT_THROW(filter_normals(mesh, o, [](double, const std::string&) { return false; }),
               Cancelled);
}

TEST(FilterNormals, RejectsBadOptions) {
  const TriMesh mesh = test::make_grid(3, 3);
  auto with = [](auto set) {
    NormalFilterOptions o;
    set(o);
    return o;
  };
  EXPECT_THROW(filter_normals(mesh, with([](auto& o) { o.sigma = -1; })), InputError);
  EXPECT_THROW(filter_normals(mesh, with([](auto& o) { o.sigma = std::nan(""); })), InputError);
  EXPECT_THROW(filter_normals(mesh, with([](auto& o) { o.radius_factor = 0; })), InputError);
  EXPECT_THROW(filter_normals(mesh, with([](auto& o) { o.cluster_radius = -0.1; })), InputError);
  EXPECT_THROW(filter_normals(mesh, with([](auto& o) { o.cluster_radius = 2.5; })), InputError);
  EXPECT_THROW(filter_normals(mesh, with([](auto& o) { o.threads = -1; })), InputError);
  EXPECT_THROW(filter_normals(mesh, with([](auto& o) { o.diffusion_steps = 0; })), InputError);
  EXPECT_THROW(filter_normals(mesh, with([](auto& o) { o.face_sigma = Eigen::VectorXd::Ones(3); })),
               InputError);
  EXPECT_THROW(filter_normals(TriMesh(), NormalFilterOptions()), InputError);
  EXPECT_THROW(normal_angle_stats_deg(Eigen::MatrixX3d(2, 3), Eigen::MatrixX3d(3, 3)), InputError);
}

}  // namespace
}  // namespace lq
