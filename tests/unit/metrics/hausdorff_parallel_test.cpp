// Hausdorff sampling in parallel: the figures do not depend on the thread count, a caller's
// input tree gives the same figures, and the triangle-soup projector finds known closest points.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lq/metrics/hausdorff_distance.h"
#include "lq/metrics/surface_projector.h"
#include "lq/util/errors.h"
#include "test_meshes.h"

namespace lq {
namespace {


void expect_identical(const HausdorffDistance& a, const HausdorffDistance& b) {
  EXPECT_EQ(a.output_to_input, b.output_to_input);
  EXPECT_EQ(a.input_to_output, b.input_to_output);
  EXPECT_EQ(a.mean_output_to_input, b.mean_output_to_input);
  EXPECT_EQ(a.symmetric, b.symmetric);
  EXPECT_EQ(a.output_samples, b.output_samples);
  EXPECT_EQ(a.input_samples, b.input_samples);
}

TEST(HausdorffParallel, SameFiguresForAnyThreadCount) {
  TriMesh input = test::make_icosphere(4);  // 5120 faces: several sample chunks each way
  TriMesh other = test::make_icosphere(4);
  test::displace_randomly(other, 0.02, 3);
  const QuadMesh q = lq::test::polygon_mesh_of(other);
  HausdorffOptions o;
  o.threads = 1;
  const HausdorffDistance one = hausdorff_distance(q, input, o);
  ASSERT_GT(one.output_samples, 3 * 2048);
  ASSERT_GT(one.symmetric, 0.0);
  for (int t : {2, 3, 8}) {
    o.threads = t;
    expect_identical(hausdorff_distance(q, input, o), one);
  }
}

// input_to_output skips the queries of samples that cannot raise the max: it must still be the
// max over every sample's closest-point distance, to the last bit, for any thread count.
TEST(HausdorffParallel, InputToOutputIsTheMaxOverEverySample) {
  TriMesh input = test::make_icosphere(4);  // dense input under a coarse output: most are skipped
  test::displace_randomly(input, 0.01, 7);
  input.point(VertexHandle(17)) *= 1.3;  // one spike far from the output: the max is there
  const QuadMesh q = lq::test::polygon_mesh_of(test::make_icosphere(2));
  std::vector<Eigen::Vector3d> corners;
  for (const auto& f : q.faces)
    for (size_t i = 1; i + 1 < f.size(); ++i)
      for (int c : {f[0], f[i], f[i + 1]}) corners.push_back(q.vertices.row(c).transpose());
  const SurfaceProjector output(corners);
  std::vector<Eigen::Vector3d> samples;  // input_resolution 0: the vertices, then the centroids
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (auto v : input.vertices()) {
    samples.push_back(to_eigen(input.point(v)));
    lo = lo.cwiseMin(samples.back());
    hi = hi.cwiseMax(samples.back());
  }
  for (auto f : input.faces()) {
    Eigen::Vector3d c[3];
    int k = 0;
    for (auto v : input.fv_range(f)) c[k++] = to_eigen(input.point(v));
    samples.push_back((c[0] + c[1] + c[2]) / 3.0);
  }
  double every = 0;
  for (const auto& x : samples) every = std::max(every, (x - output.closest(x).position).norm());
  const double expected = every / (hi - lo).norm();
  HausdorffOptions o;
  for (int t : {1, 3}) {
    o.threads = t;
    const HausdorffDistance h = hausdorff_distance(q, input, o);
    EXPECT_EQ(h.input_samples, int(samples.size()));
    EXPECT_EQ(h.input_to_output, expected) << t << " threads";
  }
  EXPECT_GT(expected, 0.2 / (hi - lo).norm());  // the spike decides it
}

TEST(HausdorffParallel, KnownDistanceWithManySamples) {
  const TriMesh input = test::make_grid(60, 60, 6.0, 6.0);
  TriMesh lifted = test::make_grid(60, 60, 6.0, 6.0);
  const double t = 0.25;
  for (auto v : lifted.vertices()) lifted.point(v)[2] += t;
  HausdorffOptions o;
  o.threads = 2;
  const HausdorffDistance h = hausdorff_distance(lq::test::polygon_mesh_of(lifted), input, o);
  const double diag = std::sqrt(72.0);
  EXPECT_NEAR(h.output_to_input, t / diag, 1e-12);
  EXPECT_NEAR(h.mean_output_to_input, t / diag, 1e-12);
  EXPECT_NEAR(h.input_to_output, t / diag, 1e-12);
}

TEST(HausdorffParallel, CallersInputTreeGivesTheSameFigures) {
  const TriMesh input = test::make_torus(2.0, 0.5, 40, 20);
  TriMesh other = test::make_torus(2.0, 0.5, 30, 15);
  const QuadMesh q = lq::test::polygon_mesh_of(other);
  const SurfaceProjector surface(input);
  expect_identical(hausdorff_distance(q, input, surface), hausdorff_distance(q, input));
}

TEST(SurfaceProjectorSoup, ClosestPointAndTriangleNumber) {
  // Two unit right triangles side by side in z = 0, and a degenerate one (left out) between them.
  const std::vector<Eigen::Vector3d> corners = {
      {0, 0, 0}, {1, 0, 0}, {0, 1, 0},     // triangle 0
      {5, 0, 0}, {5, 0, 0}, {6, 1, 0},     // triangle 1: zero area
      {10, 0, 0}, {11, 0, 0}, {10, 1, 0},  // triangle 2
  };
  const SurfaceProjector p(corners);
  const SurfacePoint a = p.closest({10.2, 0.3, 2.0});
  EXPECT_EQ(a.face, 2);
  EXPECT_NEAR((a.position - Eigen::Vector3d(10.2, 0.3, 0)).norm(), 0.0, 1e-12);
  const SurfacePoint b = p.closest({-1, -1, 0});
  EXPECT_EQ(b.face, 0);
  EXPECT_NEAR(b.position.norm(), 0.0, 1e-12);
  EXPECT_THROW(SurfaceProjector(std::vector<Eigen::Vector3d>{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}), InputError);
}

}  // namespace
}  // namespace lq
