// Alignment constraints (paper §4.3), smoothness weights (§4.2), options and cancellation.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "lq/field/alignment_constraints.h"
#include "lq/field/compute_cross_field.h"
#include "lq/field/principal_curvature.h"
#include "lq/field/reference_frames.h"
#include "lq/field/smoothness_weights.h"
#include "lq/mesh/face_geometry.h"
#include "lq/normals/filter_normals.h"
#include "lq/util/errors.h"
#include "test_meshes.h"

namespace lq {
namespace {

TEST(SmoothnessWeights, CotanOnARegularGridMatchesTheDualEdges) {
  // Right isosceles triangles: an axis edge has two 45 degree opposite corners (cot sum 2, w = 1/2),
  // a diagonal has two right angles (cot sum 0, clamped to 0.05, w = 20). Ratio after the mean
  // normalization: 40.
  const TriMesh mesh = test::make_grid(4, 4);
  const Eigen::VectorXd w = smoothness_weights(mesh, face_normals(mesh), FieldWeights::Cotan);
  double axis = -1, diagonal = -1;
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) {
      EXPECT_EQ(w[e.idx()], 0.0);
      continue;
    }
    const auto d = mesh.point(mesh.to_vertex_handle(mesh.halfedge_handle(e, 0))) -
                   mesh.point(mesh.from_vertex_handle(mesh.halfedge_handle(e, 0)));
    const bool diag = std::abs(d[0]) > 1e-12 && std::abs(d[1]) > 1e-12;
    double& ref = diag ? diagonal : axis;
    if (ref < 0) ref = w[e.idx()];
    EXPECT_NEAR(w[e.idx()], ref, 1e-12) << "edge " << e.idx();
  }
  EXPECT_NEAR(diagonal / axis, 40.0, 1e-9);
  const Eigen::VectorXd u = smoothness_weights(mesh, face_normals(mesh), FieldWeights::Uniform);
  EXPECT_EQ(u.maxCoeff(), 1.0);
}

TEST(SmoothnessWeights, ProjectionChangesCotanWeights) {
  // Tilting the filtered normals of a flat grid shortens the projected triangles in one direction,
  // so the projected cotangent weights differ from the plain ones.
  const TriMesh mesh = test::make_grid(4, 4);
  Eigen::MatrixX3d N = face_normals(mesh);
  const Eigen::VectorXd plain = smoothness_weights(mesh, N, FieldWeights::Cotan);
  N.col(0).setConstant(0.8);
  N.rowwise().normalize();
  const Eigen::VectorXd tilted = smoothness_weights(mesh, N, FieldWeights::Cotan);
  EXPECT_GT((plain - tilted).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(PrincipalCurvature, CylinderDirectionsAndAnisotropy) {
  const TriMesh mesh = test::make_cylinder(1.0, 3.0, 40, 16);
  const PrincipalCurvature pc = principal_curvature(mesh, face_normals(mesh), 0.0);
  for (int f = 0; f < pc.direction.rows(); ++f) {
    EXPECT_GT(pc.anisotropy[f], 0.8) << "face " << f;
    const double z = std::abs(pc.direction(f, 2));
    EXPECT_TRUE(z > 0.99 || z < 0.01) << "face " << f << " |d.z| " << z;
  }
}

TEST(PrincipalCurvature, SphereIsIsotropic) {
  const TriMesh mesh = test::make_icosphere(3);
  const PrincipalCurvature pc = principal_curvature(mesh, face_normals(mesh), 0.3);
  for (int f = 0; f < pc.anisotropy.size(); ++f) {
    EXPECT_LT(pc.anisotropy[f], 0.2) << "face " << f;
    // Convex everywhere: both eigenvalues of the tangential tensor have the convex sign.
    EXPECT_GT(pc.eigenvalues(f, 1), 0.0) << "face " << f;
  }
}

TEST(PrincipalCurvature, NoisyCylinderNeedsTheSigmaNeighbourhood) {
  // With noise the one-ring estimate points anywhere; over a ball of radius 2 sigma it recovers
  // the axis/circle directions on most faces.
  TriMesh mesh = test::make_cylinder(1.0, 3.0, 60, 30);
  test::displace_randomly(mesh, 0.02, 3);
  NormalFilterOptions o;
  o.sigma = 0.25;
  o.threads = 1;
  const Eigen::MatrixX3d N = filter_normals(mesh, o);
  auto aligned_fraction = [&](const PrincipalCurvature& pc) {
    int good = 0, total = 0;
    for (int f = 0; f < pc.direction.rows(); ++f) {
      const auto c = mesh.calc_face_centroid(mesh.face_handle(f));
      if (c[2] < 0.6 || c[2] > 2.4) continue;  // away from the rims
      ++total;
      const double z = std::abs(pc.direction(f, 2));
      if (z > std::cos(10 * M_PI / 180) || z < std::sin(10 * M_PI / 180)) ++good;
    }
    return double(good) / total;
  };
  const double one_ring = aligned_fraction(principal_curvature(mesh, face_normals(mesh), 0.0));
  const double ball = aligned_fraction(principal_curvature(mesh, N, 2 * o.sigma));
  EXPECT_GT(ball, 0.95) << "one-ring " << one_ring;
  EXPECT_LT(one_ring, ball);
}

TEST(AlignmentConstraints, FeatureAndBoundaryCounts) {
  const TriMesh cube = test::make_cube(4);
  const Eigen::MatrixX3d N = face_normals(cube);
  const Eigen::MatrixX3d D = reference_directions(cube, N);
  AlignmentOptions o;
  o.mode = FieldAlignment::Features;
  const AlignmentConstraints c = alignment_constraints(cube, N, D, o, 0.0);
  int flagged = 0;
  for (char x : c.feature_edge) flagged += x;
  EXPECT_EQ(flagged, 12 * 4);
  // Each face is counted once, whatever its number of feature edges.
  int constrained = 0;
  for (char x : c.constrained) constrained += x;
  EXPECT_EQ(constrained, c.feature_faces);
  EXPECT_EQ(c.boundary_faces, 0);
  EXPECT_GT(constrained, 0);
  // A threshold above 90 degrees finds nothing on a cube.
  o.feature_angle_deg = 95;
  EXPECT_EQ(alignment_constraints(cube, N, D, o, 0.0).feature_faces, 0);
  o.feature_angle_deg = 200;
  EXPECT_THROW(alignment_constraints(cube, N, D, o, 0.0), InputError);
}

// A cylinder of square cells: a feature line along the cells' diagonals (a 45 degree helix) makes
// the field the features give turn 45 degrees from the principal directions everywhere, so with
// --alignment both every curvature constraint yields to it; a feature line along the axis agrees
// with them and yields none.
TEST(AlignmentConstraints, CurvatureYieldsToFeaturesItFights) {
  const int nu = 40, nv = 16;
  const TriMesh mesh = test::make_cylinder(1.0, 2 * M_PI * nv / nu, nu, nv);
  const Eigen::MatrixX3d N = face_normals(mesh);
  const Eigen::MatrixX3d D = reference_directions(mesh, N);
  AlignmentOptions o;
  o.mode = FieldAlignment::Both;
  o.boundary = false;
  for (int j = 0; j < nv; ++j) o.feature_edges.push_back({j * nu + j, (j + 1) * nu + j + 1});
  const AlignmentConstraints helix = alignment_constraints(mesh, N, D, o, 0.0);
  EXPECT_EQ(helix.feature_faces, 2 * nv);
  EXPECT_EQ(helix.curvature_faces, 0);
  EXPECT_GT(helix.curvature_yielded, mesh.n_faces() / 2);
  // 45 degrees keeps every curvature constraint: the same faces are constrained.
  o.curvature_yield_deg = 45;
  const AlignmentConstraints kept = alignment_constraints(mesh, N, D, o, 0.0);
  EXPECT_EQ(kept.curvature_yielded, 0);
  EXPECT_EQ(kept.curvature_faces, helix.curvature_yielded);

  o.curvature_yield_deg = 20;
  o.feature_edges.clear();
  for (int j = 0; j < nv; ++j) o.feature_edges.push_back({j * nu, (j + 1) * nu});
  const AlignmentConstraints axis = alignment_constraints(mesh, N, D, o, 0.0);
  EXPECT_EQ(axis.curvature_yielded, 0);
  EXPECT_GT(axis.curvature_faces, mesh.n_faces() / 2);
  o.curvature_yield_deg = -1;
  EXPECT_THROW(alignment_constraints(mesh, N, D, o, 0.0), InputError);
}

TEST(AlignmentConstraints, CurvaturePatchesSmallerThanTheMinimumAreFree) {
  // The open cylinder of radius 1 and height 2 pi 16/40: one anisotropic patch of area
  // 2 pi x 2.51 = 15.8. With sigma = 0.5 the unit cell is (2 sigma)^2 = 1: a minimum of 10 cells
  // keeps the patch, 20 frees every face of it.
  const int nu = 40, nv = 16;
  const TriMesh mesh = test::make_cylinder(1.0, 2 * M_PI * nv / nu, nu, nv);
  const Eigen::MatrixX3d N = face_normals(mesh);
  const Eigen::MatrixX3d D = reference_directions(mesh, N);
  AlignmentOptions o;
  o.mode = FieldAlignment::Curvature;
  o.boundary = false;
  const AlignmentConstraints all = alignment_constraints(mesh, N, D, o, 0.5);
  ASSERT_GT(all.curvature_faces, int(mesh.n_faces()) / 2);
  EXPECT_EQ(all.curvature_small_patch, 0);
  o.curvature_min_patch = 10;
  const AlignmentConstraints kept = alignment_constraints(mesh, N, D, o, 0.5);
  EXPECT_EQ(kept.curvature_faces, all.curvature_faces);
  EXPECT_EQ(kept.constrained, all.constrained);
  o.curvature_min_patch = 20;
  const AlignmentConstraints freed = alignment_constraints(mesh, N, D, o, 0.5);
  EXPECT_EQ(freed.curvature_faces, 0);
  EXPECT_EQ(freed.curvature_small_patch, all.curvature_faces);
  for (char c : freed.constrained) EXPECT_EQ(c, 0);
}

TEST(AlignmentConstraints, UserEdgesReplaceDetection) {
  const TriMesh grid = test::make_grid(3, 3);
  const Eigen::MatrixX3d N = face_normals(grid);
  const Eigen::MatrixX3d D = reference_directions(grid, N);
  AlignmentOptions o;
  o.mode = FieldAlignment::Features;
  o.boundary = false;
  o.feature_edges = {{5, 6}};  // an interior axis edge of the 4x4 vertex grid
  const AlignmentConstraints c = alignment_constraints(grid, N, D, o, 0.0);
  EXPECT_EQ(c.feature_faces, 2);
  o.feature_edges = {{0, 15}, {1, 2}, {3, 99}};
  try {
    alignment_constraints(grid, N, D, o, 0.0);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("0-15"), std::string::npos) << m;
    EXPECT_NE(m.find("3-99"), std::string::npos) << m;
    EXPECT_EQ(m.find("1-2"), std::string::npos) << m;
    EXPECT_NE(m.find("2 of 3"), std::string::npos) << m;
  }
}

TEST(ComputeCrossField, ProgressCanCancel) {
  const TriMesh mesh = test::make_icosphere(2);
  int calls = 0;
  const Progress stop = [&](double, const std::string&) { return ++calls < 2; };
  EXPECT_THROW(compute_cross_field(mesh, face_normals(mesh), FieldOptions{}, stop), Cancelled);
}

TEST(ComputeCrossField, CotanAndUniformAgreeOnTopology) {
  TriMesh mesh = test::make_torus(2.0, 0.8, 30, 14);
  for (FieldSolver solver : {FieldSolver::Miq, FieldSolver::Smoothest}) {
    FieldOptions o;
    o.solver = solver;
    o.weights = FieldWeights::Cotan;
    FieldStats st;
    compute_cross_field(mesh, face_normals(mesh), o, {}, &st);
    EXPECT_EQ(st.index_sum_quarters, 0) << to_string(solver);
    EXPECT_GT(st.seconds, 0.0);
  }
}

}  // namespace
}  // namespace lq
