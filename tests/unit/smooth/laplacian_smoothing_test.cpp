#include "lq/smooth/laplacian_smoothing.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "lq/util/errors.h"
#include "test_meshes.h"

namespace lq {
namespace {

using Weights = LaplacianSmoothingOptions::Weights;

LaplacianSmoothingOptions opts(int iterations, Weights w = Weights::Uniform, double lambda = 0.5) {
  LaplacianSmoothingOptions o;
  o.iterations = iterations;
  o.weights = w;
  o.lambda = lambda;
  return o;
}

// Mean angle (radians) between each face's normal under `X` and the radial direction at its
// barycenter: 0 for a perfect sphere, grows with normal noise.
double mean_radial_deviation(const TriMesh& mesh, const Eigen::MatrixX3d& X) {
  double sum = 0;
  for (const auto f : mesh.faces()) {
    Eigen::Vector3d p[3];
    int k = 0;
    for (const auto v : mesh.fv_range(f)) p[k++] = X.row(v.idx());
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    const Eigen::Vector3d c = ((p[0] + p[1] + p[2]) / 3).normalized();
    sum += std::acos(std::clamp(n.dot(c), -1.0, 1.0));
  }
  return sum / mesh.n_faces();
}

// The positions and the figures of one run, as the tests read them.
struct Smoothed {
  Eigen::MatrixX3d positions;
  LaplacianSmoothingStats stats;
};

Smoothed smooth(const TriMesh& mesh, const LaplacianSmoothingOptions& options) {
  Smoothed s;
  s.positions = laplacian_smoothing(mesh, options, {}, &s.stats);
  return s;
}

Eigen::MatrixX3d positions(const TriMesh& mesh) {
  Eigen::MatrixX3d X(mesh.n_vertices(), 3);
  for (const auto v : mesh.vertices()) X.row(v.idx()) = to_eigen(mesh.point(v)).transpose();
  return X;
}

TEST(LaplacianSmoothing, ZeroIterationsReturnsTheInput) {
  const TriMesh mesh = test::make_icosphere(2);
  const auto r = smooth(mesh, opts(0));
  EXPECT_EQ(r.positions, positions(mesh));
  EXPECT_EQ(r.stats.iterations, 0);
  EXPECT_EQ(r.stats.max_displacement, 0.0);
}

// Known answer: one uniform step with λ = 0.5 moves an interior grid vertex halfway to the mean of
// its (six, on this triangulated grid) neighbours; the others are regular and do not move in x/y.
TEST(LaplacianSmoothing, OneUniformStepMovesHalfwayToTheNeighbourMean) {
  TriMesh mesh = test::make_grid(4, 4, 4.0, 4.0);
  VertexHandle centre;
  for (const auto v : mesh.vertices())
    if ((to_eigen(mesh.point(v)) - Eigen::Vector3d(2, 2, 0)).norm() < 1e-12) centre = v;
  ASSERT_TRUE(centre.is_valid());
  mesh.point(centre)[2] = 1.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto w : mesh.vv_range(centre)) {
    mean += to_eigen(mesh.point(w));
    ++n;
  }
  mean /= n;
  const auto r = smooth(mesh, opts(1));
  const Eigen::Vector3d expected = 0.5 * (Eigen::Vector3d(2, 2, 1) + mean);
  EXPECT_NEAR((Eigen::Vector3d(r.positions.row(centre.idx())) - expected).norm(), 0, 1e-14)
      << "centre vertex moved to " << r.positions.row(centre.idx());
  // A neighbour of the centre moves up by λ·(1/valence) of the bump.
  for (const auto w : mesh.vv_range(centre)) {
    if (mesh.is_boundary(w)) continue;
    const double valence = mesh.valence(w);
    EXPECT_NEAR(r.positions(w.idx(), 2), 0.5 / valence, 1e-14) << "neighbour " << w.idx();
  }
}

// A flat mesh stays in its plane under both weightings (any affine combination of coplanar points
// is coplanar), with its boundary where it was.
TEST(LaplacianSmoothing, PlaneStaysAPlane) {
  TriMesh mesh = test::make_grid(12, 9, 1.2, 0.9);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.03, 0.03);
  for (const auto v : mesh.vertices())
    if (!mesh.is_boundary(v)) mesh.point(v) += OpenMesh::Vec3d(jitter(rng), jitter(rng), 0);
  for (const Weights w : {Weights::Uniform, Weights::Cotan}) {
    const auto r = smooth(mesh, opts(50, w));
    const char* name = w == Weights::Uniform ? "uniform" : "cotan";
    EXPECT_LT(r.positions.col(2).cwiseAbs().maxCoeff(), 1e-15) << name << ": left the plane z = 0";
    EXPECT_GT(r.stats.max_displacement, 1e-3) << name << ": interior jitter was not smoothed at all";
    EXPECT_LE(r.positions.col(0).maxCoeff(), 1.2 + 1e-15) << name;
    EXPECT_GE(r.positions.col(0).minCoeff(), -1e-15) << name;
  }
}

// On an even flat grid cotan smoothing is at a fixed point: the cotan Laplacian of a planar
// (linear) embedding vanishes, whatever the triangle shapes.
TEST(LaplacianSmoothing, CotanFixesALinearEmbedding) {
  TriMesh mesh = test::make_grid(6, 6, 3.0, 1.0);  // non-square cells, still a linear map of a square grid
  const auto r = smooth(mesh, opts(20, Weights::Cotan));
  EXPECT_LT(r.stats.max_displacement, 1e-12);
}

TEST(LaplacianSmoothing, NoisySphereNormalDeviationFallsWithIterations) {
  TriMesh mesh = test::make_icosphere(4);  // 5120 faces
  test::displace_randomly(mesh, 0.02, 3);
  for (const Weights w : {Weights::Uniform, Weights::Cotan}) {
    const char* name = w == Weights::Uniform ? "uniform" : "cotan";
    double previous = mean_radial_deviation(mesh, positions(mesh));
    const double noisy = previous;
    for (int n : {1, 5, 30}) {
      const auto r = smooth(mesh, opts(n, w));
      const double d = mean_radial_deviation(mesh, r.positions);
      EXPECT_LT(d, previous) << name << ": " << n << " iterations did not reduce the normal deviation";
      previous = d;
    }
    EXPECT_LT(previous, 0.25 * noisy) << name << ": 30 iterations left too much noise";
  }
}

TEST(LaplacianSmoothing, BoundaryVerticesStayFixed) {
  TriMesh mesh = test::make_cylinder(1.0, 2.0, 24, 10);
  test::displace_randomly(mesh, 0.05, 5);
  const Eigen::MatrixX3d X0 = positions(mesh);
  for (const Weights w : {Weights::Uniform, Weights::Cotan}) {
    const auto r = smooth(mesh, opts(40, w));
    int boundary = 0;
    for (const auto v : mesh.vertices()) {
      if (!mesh.is_boundary(v)) continue;
      ++boundary;
      EXPECT_EQ(r.positions.row(v.idx()), X0.row(v.idx())) << "boundary vertex " << v.idx() << " moved";
    }
    EXPECT_EQ(boundary, 48);
    EXPECT_EQ(r.stats.fixed_vertices, 48);
    EXPECT_GT(r.stats.max_displacement, 1e-3);
  }
  LaplacianSmoothingOptions free = opts(5);
  free.fix_boundary = false;
  const auto r = smooth(mesh, free);
  EXPECT_EQ(r.stats.fixed_vertices, 0);
  double moved = 0;
  for (const auto v : mesh.vertices())
    if (mesh.is_boundary(v)) moved = std::max(moved, (r.positions.row(v.idx()) - X0.row(v.idx())).norm());
  EXPECT_GT(moved, 1e-4) << "with fix_boundary = false the rims should move";
}

// Smoothing is a Jacobi iteration: it must not depend on the vertex order. Compare against the
// same mesh with its vertices numbered in reverse.
TEST(LaplacianSmoothing, IndependentOfVertexOrder) {
  TriMesh mesh = test::make_torus(2.0, 0.7, 16, 8);
  test::displace_randomly(mesh, 0.05, 9);
  TriMesh reversed;
  const int nv = int(mesh.n_vertices());
  std::vector<VertexHandle> map(nv);
  for (int i = nv - 1; i >= 0; --i) map[i] = reversed.add_vertex(mesh.point(VertexHandle(i)));
  for (const auto f : mesh.faces()) {
    std::vector<VertexHandle> c;
    for (const auto v : mesh.fv_range(f)) c.push_back(map[v.idx()]);
    reversed.add_face(c);
  }
  const auto a = smooth(mesh, opts(10, Weights::Cotan));
  const auto b = smooth(reversed, opts(10, Weights::Cotan));
  double diff = 0;
  for (int i = 0; i < nv; ++i) diff = std::max(diff, (a.positions.row(i) - b.positions.row(map[i].idx())).norm());
  EXPECT_LT(diff, 1e-12);
}

// The stats are optional (the other stages' convention: data returned, figures through a pointer)
// and describe the positions returned: the displacements are those of the result from the input.
TEST(LaplacianSmoothing, StatsAreOptionalAndDescribeTheReturnedPositions) {
  TriMesh mesh = test::make_icosphere(2);
  test::displace_randomly(mesh, 0.05, 4);
  const Eigen::MatrixX3d without = laplacian_smoothing(mesh, opts(5, Weights::Cotan));
  const Smoothed with = smooth(mesh, opts(5, Weights::Cotan));
  EXPECT_EQ(without, with.positions);
  const Eigen::VectorXd d = (with.positions - positions(mesh)).rowwise().norm();
  EXPECT_EQ(with.stats.iterations, 5);
  EXPECT_EQ(with.stats.fixed_vertices, 0) << "a closed surface has no boundary";
  EXPECT_DOUBLE_EQ(with.stats.max_displacement, d.maxCoeff());
  EXPECT_DOUBLE_EQ(with.stats.mean_displacement, d.mean());
  EXPECT_GT(with.stats.mean_displacement, 0.0);
  EXPECT_GE(with.stats.seconds, 0.0);
}

TEST(LaplacianSmoothing, RejectsBadParameters) {
  const TriMesh mesh = test::make_icosphere(1);
  EXPECT_THROW(laplacian_smoothing(mesh, opts(-1)), InputError);
  EXPECT_THROW(laplacian_smoothing(mesh, opts(3, Weights::Uniform, 0.0)), InputError);
  EXPECT_THROW(laplacian_smoothing(mesh, opts(3, Weights::Uniform, 1.5)), InputError);
  EXPECT_THROW(laplacian_smoothing(mesh, opts(3, Weights::Uniform, std::nan(""))), InputError);
  EXPECT_THROW(laplacian_smoothing(TriMesh(), opts(3)), InputError);
}

TEST(LaplacianSmoothing, ProgressCanCancel) {
  const TriMesh mesh = test::make_icosphere(2);
  int calls = 0;
  const Progress stop_after_two = [&](double, const std::string& phase) {
    EXPECT_EQ(phase, "smoothing");
    return ++calls < 2;
  };
  EXPECT_THROW(laplacian_smoothing(mesh, opts(10), stop_after_two), Cancelled);
  EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace lq
