// Tests of lq_metrics on small hand-built meshes with known figures.
#include <gtest/gtest.h>

#include <cmath>

#include "lq/metrics/hausdorff_distance.h"
#include "lq/metrics/mesh_topology.h"
#include "lq/metrics/quality_report.h"
#include "lq/util/errors.h"
#include "test_meshes.h"

namespace lq {
namespace {

// The unit cube as 6 outward quads.
QuadMesh cube_quads() {
  QuadMesh q;
  q.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i) q.vertices.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
  q.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return q;
}

// An n by m grid of unit quads in the z = 0 plane, counter-clockwise seen from +z.
QuadMesh grid_quads(int n, int m, double z = 0.0) {
  QuadMesh q;
  q.vertices.resize((n + 1) * (m + 1), 3);
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) q.vertices.row(j * (n + 1) + i) << i, j, z;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      q.faces.push_back({a, a + 1, a + n + 2, a + n + 1});
    }
  return q;
}

// An n by m torus grid (indices wrap), positions on a torus of radii 2 and 0.5.
QuadMesh torus_quads(int n, int m) {
  QuadMesh q;
  q.vertices.resize(n * m, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      q.vertices.row(i * m + j) << (2 + 0.5 * std::cos(v)) * std::cos(u), (2 + 0.5 * std::cos(v)) * std::sin(u),
          0.5 * std::sin(v);
    }
  auto id = [&](int i, int j) { return ((i + n) % n) * m + (j + m) % m; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) q.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return q;
}


TEST(MeshTopology, CubeOfSixQuads) {
  const MeshTopology t = mesh_topology(cube_quads());
  EXPECT_EQ(t.vertices, 8);
  EXPECT_EQ(t.edges, 12);
  EXPECT_EQ(t.faces, 6);
  EXPECT_EQ(t.euler, 2);
  EXPECT_EQ(t.genus, 0);
  EXPECT_TRUE(t.closed);
  EXPECT_TRUE(t.manifold);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.boundary_loops, 0);
  EXPECT_EQ(t.valence.at(3), 8);
  EXPECT_EQ(t.irregular_vertices, 8);
  EXPECT_EQ(t.face_sizes.at(4), 6);
}

TEST(MeshTopology, GridHasOneBoundaryLoop) {
  const MeshTopology t = mesh_topology(grid_quads(3, 2));
  EXPECT_EQ(t.vertices, 12);
  EXPECT_EQ(t.edges, 17);
  EXPECT_EQ(t.boundary_edges, 10);
  EXPECT_EQ(t.boundary_vertices, 10);
  EXPECT_EQ(t.boundary_loops, 1);
  EXPECT_EQ(t.euler, 1);
  EXPECT_EQ(t.genus, 0);
  EXPECT_FALSE(t.closed);
  EXPECT_TRUE(t.manifold);
  EXPECT_EQ(t.irregular_vertices, 0);  // the two interior vertices have valence 4
  EXPECT_EQ(t.valence.at(2), 4);        // corners
}

TEST(MeshTopology, TorusGridHasGenusOne) {
  const MeshTopology t = mesh_topology(torus_quads(6, 4));
  EXPECT_EQ(t.euler, 0);
  EXPECT_EQ(t.genus, 1);
  EXPECT_TRUE(t.closed);
  EXPECT_EQ(t.valence.at(4), 24);
  EXPECT_EQ(t.irregular_vertices, 0);
}

TEST(MeshTopology, CountsComponentsNonManifoldAndMisorientedEdges) {
  QuadMesh q = grid_quads(2, 1);
  // A second component: a translated copy.
  QuadMesh two = q;
  two.vertices.conservativeResize(12, 3);
  two.vertices.bottomRows(6) = q.vertices.array() + 10.0;
  for (auto f : q.faces) {
    for (int& v : f) v += 6;
    two.faces.push_back(f);
  }
  MeshTopology t = mesh_topology(two);
  EXPECT_EQ(t.components, 2);
  EXPECT_EQ(t.boundary_loops, 2);
  EXPECT_EQ(t.genus, 0);
  // A third face on the middle edge (1,4): non-manifold.
  QuadMesh fin = q;
  fin.vertices.conservativeResize(8, 3);
  fin.vertices.row(6) << 1, 0, 1;
  fin.vertices.row(7) << 1, 1, 1;
  fin.faces.push_back({1, 4, 7, 6});
  t = mesh_topology(fin);
  EXPECT_EQ(t.non_manifold_edges, 1);
  EXPECT_FALSE(t.manifold);
  // Flip one face: its shared edge is now used twice in the same direction.
  QuadMesh flip = q;
  std::reverse(flip.faces[1].begin(), flip.faces[1].end());
  t = mesh_topology(flip);
  EXPECT_EQ(t.misoriented_edges, 1);
  EXPECT_FALSE(t.manifold);
  EXPECT_THROW(mesh_topology({{0, 1}}, 3), InputError);
  EXPECT_THROW(mesh_topology({{0, 1, 5}}, 3), InputError);
}

TEST(MeshTopology, TriangleMeshes) {
  const MeshTopology sphere = mesh_topology(test::make_icosphere(2));
  EXPECT_EQ(sphere.genus, 0);
  EXPECT_TRUE(sphere.closed);
  EXPECT_EQ(sphere.irregular_vertices, 12);  // valence 5 against the regular 6
  const MeshTopology torus = mesh_topology(test::make_torus(2, 0.5, 12, 8));
  EXPECT_EQ(torus.genus, 1);
  const MeshTopology cyl = mesh_topology(test::make_cylinder(1, 1, 8, 2));
  EXPECT_EQ(cyl.boundary_loops, 2);
  EXPECT_EQ(cyl.genus, 0);
  EXPECT_EQ(cyl.euler, 0);
}

TEST(ScaledJacobian, KnownShapes) {
  Eigen::Vector3d sq[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  EXPECT_NEAR(scaled_jacobian(sq), 1.0, 1e-12);
  const double c = std::cos(M_PI / 3), s = std::sin(M_PI / 3);
  Eigen::Vector3d rh[4] = {{0, 0, 0}, {1, 0, 0}, {1 + c, s, 0}, {c, s, 0}};
  EXPECT_NEAR(scaled_jacobian(rh), s, 1e-12);
  Eigen::Vector3d bow[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};  // self-intersecting
  EXPECT_LE(scaled_jacobian(bow), 0.0);
  Eigen::Vector3d degenerate[4] = {{0, 0, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  EXPECT_EQ(scaled_jacobian(degenerate), 0.0);
}

TEST(QualityReport, EdgeLengthSpreadOfTwoLengths) {
  // One 1 x 3 quad: edges 1, 3, 1, 3, so the mean is 2 and the standard deviation 1.
  QuadMesh q;
  q.vertices.resize(4, 3);
  q.vertices << 0, 0, 0, 1, 0, 0, 1, 3, 0, 0, 3, 0;
  q.faces = {{0, 1, 2, 3}};
  const TriMesh input = test::make_grid(1, 1, 1.0, 3.0);
  const QualityReport r = quality_report(q, input, 1.0);
  EXPECT_NEAR(r.edge_length_mean, 2.0, 1e-14);
  EXPECT_NEAR(r.edge_length_std, 1.0, 1e-14);
}

TEST(QualityReport, UnitGridAgainstItsTriangulation) {
  const TriMesh input = test::make_grid(4, 4, 4.0, 4.0);
  const QuadMesh q = grid_quads(4, 4);
  const QualityReport r = quality_report(q, input, 0.5);
  EXPECT_EQ(r.quads, 16);
  EXPECT_EQ(r.other_faces, 0);
  EXPECT_DOUBLE_EQ(r.quad_fraction, 1.0);
  EXPECT_NEAR(r.edge_length_mean, 2.0, 1e-12);  // unit edges, s = 0.5
  EXPECT_NEAR(r.edge_length_std, 0.0, 1e-14);  // two-pass: no cancellation on uniform edges
  EXPECT_NEAR(r.angle_deviation_mean_deg, 0.0, 1e-9);
  EXPECT_NEAR(r.angle_deviation_max_deg, 0.0, 1e-9);
  EXPECT_NEAR(r.scaled_jacobian_min, 1.0, 1e-12);
  EXPECT_NEAR(r.scaled_jacobian_mean, 1.0, 1e-12);
  EXPECT_NEAR(r.distance.symmetric, 0.0, 1e-12);
  EXPECT_EQ(r.output.genus, 0);
  EXPECT_EQ(r.input.genus, 0);
  EXPECT_EQ(r.output.boundary_edges, 16);
  EXPECT_THROW(quality_report(q, input, 0.0), InputError);
}

TEST(QualityReport, ShearedGridAngles) {
  // Shear x += 0.5 y: corner angles 90 +- 26.565 degrees.
  QuadMesh q = grid_quads(2, 2);
  for (Eigen::Index i = 0; i < q.vertices.rows(); ++i) q.vertices(i, 0) += 0.5 * q.vertices(i, 1);
  const TriMesh input = test::make_grid(2, 2, 2.0, 2.0);
  const QualityReport r = quality_report(q, input, 1.0);
  const double dev = 90.0 - std::atan2(1.0, 0.5) * 180.0 / M_PI;
  EXPECT_NEAR(r.angle_deviation_mean_deg, dev, 1e-9);
  EXPECT_NEAR(r.angle_deviation_max_deg, dev, 1e-9);
  EXPECT_NEAR(r.scaled_jacobian_min, 1.0 / std::sqrt(1.25), 1e-9);
}

TEST(HausdorffDistance, OfAMeshToItselfIsZero) {
  const TriMesh sphere = test::make_icosphere(2);
  const HausdorffDistance h = hausdorff_distance(lq::test::polygon_mesh_of(sphere), sphere);
  EXPECT_NEAR(h.symmetric, 0.0, 1e-12);
  EXPECT_NEAR(h.bbox_diagonal, 2 * std::sqrt(3.0), 1e-6);
  EXPECT_GT(h.output_samples, 0);
  EXPECT_GT(h.input_samples, int(sphere.n_vertices()));
}

TEST(HausdorffDistance, OfATranslatedCopyIsTheTranslation) {
  const TriMesh input = test::make_grid(4, 4, 4.0, 4.0);
  const double t = 0.3;
  const QuadMesh q = grid_quads(4, 4, t);
  const HausdorffDistance h = hausdorff_distance(q, input);
  const double diag = std::sqrt(32.0);
  EXPECT_NEAR(h.bbox_diagonal, diag, 1e-12);
  EXPECT_NEAR(h.output_to_input, t / diag, 1e-12);
  EXPECT_NEAR(h.input_to_output, t / diag, 1e-12);
  EXPECT_NEAR(h.symmetric, t / diag, 1e-12);
  // A sideways shift: points beyond the input's border are farther than the shift's normal part.
  QuadMesh side = grid_quads(4, 4);
  side.vertices.col(0).array() += 1.0;
  const HausdorffDistance hs = hausdorff_distance(side, input);
  EXPECT_NEAR(hs.output_to_input, 1.0 / diag, 1e-12);
  EXPECT_NEAR(hs.input_to_output, 1.0 / diag, 1e-12);
}

TEST(HausdorffDistance, EmptyOutputIsInfinitelyFar) {
  const TriMesh input = test::make_grid(2, 2);
  const HausdorffDistance h = hausdorff_distance(QuadMesh{}, input);
  EXPECT_TRUE(std::isinf(h.input_to_output));
  EXPECT_EQ(h.output_to_input, 0.0);
  EXPECT_THROW(hausdorff_distance(QuadMesh{}, TriMesh{}), InputError);
}

}  // namespace
}  // namespace lq
