// The cross field end to end (paper §4): singularity counts and index sums with known answers.
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "field_test_meshes.h"
#include "lq/field/compute_cross_field.h"
#include "lq/field/period_jumps.h"
#include "lq/field/transport_angle.h"
#include "lq/mesh/face_geometry.h"
#include "lq/normals/filter_normals.h"
#include "lq/util/errors.h"

namespace lq {
namespace {

// Gaussian (the paper's filter) by default; the diffusion variant where the ball would cover most
// of the mesh, to keep the suite fast.
Eigen::MatrixX3d filtered(const TriMesh& mesh, double sigma, bool diffusion = false) {
  if (sigma == 0) return face_normals(mesh);
  NormalFilterOptions o;
  o.sigma = sigma;
  o.threads = 1;
  if (diffusion) {
    o.method = NormalFilterOptions::Method::Diffusion;
    o.diffusion_steps = 4;
  }
  return filter_normals(mesh, o);
}

std::string describe(const FieldStats& s) {
  std::ostringstream os;
  os << "singularities " << s.singularities << " {";
  for (auto [q, c] : s.singularities_by_quarters) os << q << ":" << c << " ";
  os << "} sum/4 " << s.index_sum_quarters << " chi " << s.euler_characteristic << " eff "
     << s.effective_euler_characteristic << " dev " << s.worst_index_deviation;
  return os.str();
}

class BothSolvers : public ::testing::TestWithParam<FieldSolver> {};
INSTANTIATE_TEST_SUITE_P(Field, BothSolvers,
                         ::testing::Values(FieldSolver::Miq, FieldSolver::Smoothest),
                         [](const auto& info) { return std::string(to_string(info.param)); });

FieldOptions options_for(FieldSolver solver) {
  FieldOptions o;
  o.solver = solver;
  return o;
}

TEST_P(BothSolvers, SphereHasEightPlusQuarterSingularities) {
  const TriMesh mesh = test::make_icosphere(3);
  for (double sigma : {0.0, 0.15}) {
    FieldStats st;
    FieldOptions o = options_for(GetParam());
    o.sigma = sigma;
    const CrossField field = compute_cross_field(mesh, filtered(mesh, sigma), o, {}, &st);
    EXPECT_EQ(st.singularities, 8) << "sigma " << sigma << ": " << describe(st);
    EXPECT_EQ(st.singularities_by_quarters[1], 8) << "sigma " << sigma << ": " << describe(st);
    EXPECT_EQ(st.index_sum_quarters, 8) << "sigma " << sigma;
    EXPECT_NEAR(st.effective_euler_characteristic, 2.0, 1e-9) << "sigma " << sigma;
    EXPECT_LT(st.worst_index_deviation, 1e-6) << "sigma " << sigma;
    EXPECT_EQ(field.theta.size(), static_cast<Eigen::Index>(mesh.n_faces()));
    EXPECT_EQ(field.period_jump.size(), mesh.n_edges());
  }
}

TEST_P(BothSolvers, IndexSumIsEulerCharacteristicAtSigmaZero) {
  TriMesh noisy_torus = test::make_torus(2.0, 0.8, 30, 14);
  test::displace_randomly(noisy_torus, 0.05, 5);
  const TriMesh meshes[] = {test::make_torus(2.0, 0.8, 30, 14), noisy_torus,
                            test::make_genus2_slab(3)};
  const int chi[] = {0, 0, -2};
  const char* names[] = {"torus", "noisy torus", "genus-2 slab"};
  for (int m = 0; m < 3; ++m) {
    FieldStats st;
    compute_cross_field(meshes[m], face_normals(meshes[m]), options_for(GetParam()), {}, &st);
    EXPECT_EQ(st.euler_characteristic, chi[m]) << names[m];
    EXPECT_EQ(st.index_sum_quarters, 4 * chi[m]) << names[m] << ": " << describe(st);
    EXPECT_LT(st.worst_index_deviation, 1e-6) << names[m];
  }
}

TEST_P(BothSolvers, GenusTwoSlabHasOnlyItsCornerSingularities) {
  // A voxel slab: at sigma = 0 the field follows the flat sides, the singularities sit at the
  // voxel corners: 8 convex outer corners (+1) and 8 concave hole corners... where the index is
  // forced by the cone angle (K = pi/2 gives +1/4, K = -pi/2 gives -1/4).
  const TriMesh mesh = test::make_genus2_slab(3);
  FieldStats st;
  const CrossField field =
      compute_cross_field(mesh, face_normals(mesh), options_for(GetParam()), {}, &st);
  EXPECT_EQ(st.singularities_by_quarters[1], 8) << describe(st);
  EXPECT_EQ(st.singularities_by_quarters[-1], 16) << describe(st);
  EXPECT_EQ(st.singularities, 24) << describe(st);
}

TEST_P(BothSolvers, FlatDiskIsBoundaryAlignedWithoutInteriorSingularity) {
  TriMesh mesh = test::make_grid(12, 9, 1.2, 0.9);
  // Jiggle interior vertices in the plane so the reference frames and triangles vary.
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (auto v : mesh.vertices())
    if (!mesh.is_boundary(v)) mesh.point(v) += OpenMesh::Vec3d(u(rng) * 0.1, u(rng) * 0.1, 0);
  for (FieldWeights w : {FieldWeights::Uniform, FieldWeights::Cotan}) {
    FieldOptions o = options_for(GetParam());
    o.weights = w;
    FieldStats st;
    const CrossField field = compute_cross_field(mesh, face_normals(mesh), o, {}, &st);
    EXPECT_EQ(st.boundary_faces, 2 * (12 + 9) - 2) << "corner faces have two boundary edges";
    for (const Singularity& s : field.singularities) {
      EXPECT_TRUE(mesh.is_boundary(mesh.vertex_handle(s.vertex)))
          << "interior singularity at vertex " << s.vertex << " weights " << to_string(w);
    }
    EXPECT_EQ(st.index_sum_quarters, 4) << "chi of a disk is 1: " << describe(st);
    EXPECT_EQ(st.singularities_by_quarters[1], 4) << "the four corners: " << describe(st);
    // Aligned everywhere: w_0 along x or y up to 1e-6 (the field is constant).
    const Eigen::MatrixX3d w0 = field.direction();
    for (int f = 0; f < w0.rows(); ++f) {
      const double a = std::atan2(w0(f, 1), w0(f, 0));
      EXPECT_NEAR(std::remainder(a, M_PI / 2), 0.0, 1e-6) << "face " << f << " " << to_string(w);
    }
    EXPECT_LT(st.energy, 1e-10);
  }
}

TEST_P(BothSolvers, PeriodJumpsFollowTheConvention) {
  // Rot90^p (T_ij w_0(i)) must be (close to) w_0(j): check it geometrically, not via gamma.
  const TriMesh mesh = test::make_torus(2.0, 0.8, 24, 12);
  const CrossField field =
      compute_cross_field(mesh, face_normals(mesh), options_for(GetParam()), {});
  const Eigen::MatrixX3d w = field.direction();
  double worst = 0;
  for (auto e : mesh.edges()) {
    const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
    const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
    const Eigen::Vector3d ni = field.normals.row(i), nj = field.normals.row(j);
    Eigen::Vector3d t = transport_vector(ni, nj, w.row(i).transpose());
    for (int k = 0; k < ((field.period_jump[e.idx()] % 4) + 4) % 4; ++k) t = nj.cross(t);
    worst = std::max(worst, std::acos(std::clamp(t.dot(w.row(j).transpose()), -1.0, 1.0)));
  }
  EXPECT_LT(worst, M_PI / 4) << "worst mismatch (radians)";
}

TEST(CrossField, NoisyCubeSingularitiesDropWithFiltering) {
  TriMesh mesh = test::make_cube(16, 1.0);
  test::displace_randomly(mesh, 0.5 / 16, 9);
  const double s = 0.2;  // a fifth of the edge
  FieldOptions o;
  o.solver = FieldSolver::Smoothest;
  FieldStats st0, st1;
  compute_cross_field(mesh, filtered(mesh, 0.0), o, {}, &st0);
  o.sigma = s / 2;
  const CrossField field = compute_cross_field(mesh, filtered(mesh, s / 2), o, {}, &st1);
  EXPECT_EQ(st1.singularities, 8) << describe(st1);
  EXPECT_EQ(st1.singularities_by_quarters[1], 8) << describe(st1);
  EXPECT_GT(st0.singularities, 4 * 8) << describe(st0);
  EXPECT_EQ(st0.index_sum_quarters, 8);
  for (const Singularity& sg : field.singularities) {
    const Eigen::Vector3d p = to_eigen(mesh.point(mesh.vertex_handle(sg.vertex)));
    const Eigen::Vector3d corner = p.array().round().matrix();  // nearest cube corner
    EXPECT_LT((p - corner).norm(), s) << "singularity at vertex " << sg.vertex << " far from corners";
  }
}

TEST(CrossField, NoisySphereMiqDropsToEight) {
  // Issue 3's scale check in small: stock MIQ (sigma = 0) on a noisy sphere scatters
  // singularities, MIQ in the filtered planes gives the sphere's 8.
  TriMesh mesh = test::make_icosphere(4);
  test::displace_randomly(mesh, 0.03, 1);  // about 0.45 edge lengths
  FieldOptions o;
  o.solver = FieldSolver::Miq;
  FieldStats st0, st1;
  compute_cross_field(mesh, filtered(mesh, 0.0), o, {}, &st0);
  o.sigma = 0.15;
  compute_cross_field(mesh, filtered(mesh, o.sigma), o, {}, &st1);
  EXPECT_GT(st0.singularities, 24) << describe(st0);
  EXPECT_EQ(st0.index_sum_quarters, 8) << describe(st0);
  EXPECT_EQ(st1.singularities, 8) << describe(st1);
  EXPECT_EQ(st1.singularities_by_quarters[1], 8) << describe(st1);
  EXPECT_GT(st1.integer_variables, 0);
}

TEST(CrossField, SmallHandleDropsOutAtLargeScale) {
  // Paper Fig. 12. See field_test_meshes.h for the construction.
  test::HandleInfo handle;
  const TriMesh mesh = test::make_sphere_with_handle(4, 0.28, 0.06, &handle);
  FieldOptions o;
  o.solver = FieldSolver::Smoothest;
  FieldStats st0, st1;
  const CrossField f0 = compute_cross_field(mesh, filtered(mesh, 0.0), o, {}, &st0);
  EXPECT_EQ(st0.euler_characteristic, 0);
  EXPECT_EQ(st0.index_sum_quarters, 0) << describe(st0);
  int near_negative = 0;
  for (const Singularity& s : f0.singularities) {
    const double d = (to_eigen(mesh.point(mesh.vertex_handle(s.vertex))) - handle.center).norm();
    if (s.quarters < 0 && d < handle.size) ++near_negative;
  }
  // The handle's -2 of Euler characteristic shows as -1/4 singularities on and around it (a few
  // +1/4 of the sphere may settle there too): all negative ones are near the handle.
  EXPECT_GE(near_negative, 6) << "-1/4 singularities crowd the handle: " << describe(st0);
  EXPECT_EQ(near_negative, st0.singularities_by_quarters[-1]) << describe(st0);
  const double s = 3 * handle.size;
  o.sigma = s / 2;
  const CrossField f1 = compute_cross_field(mesh, filtered(mesh, s / 2, true), o, {}, &st1);
  EXPECT_EQ(st1.index_sum_quarters, 8) << "effective chi 2: " << describe(st1);
  EXPECT_NEAR(st1.effective_euler_characteristic, 2.0, 0.05) << describe(st1);
  // The field is that of a sphere: its 8 +1/4 singularities (placed anywhere, the sphere has no
  // preference), none of index -1/4 and none on the tube.
  EXPECT_EQ(st1.singularities_by_quarters[1], 8) << describe(st1);
  EXPECT_EQ(st1.singularities, 8) << describe(st1);
  for (const Singularity& sg : f1.singularities) {
    const Eigen::Vector3d p = to_eigen(mesh.point(mesh.vertex_handle(sg.vertex)));
    EXPECT_NEAR(p.norm(), 1.0, 1e-9) << "singularity " << sg.vertex << " (" << sg.quarters
                                     << ") on the handle's tube: " << describe(st1);
  }
}

TEST(CrossField, UserFeatureEdgesMustExist) {
  const TriMesh mesh = test::make_cube(2);
  FieldOptions o;
  o.alignment.mode = FieldAlignment::Features;
  o.alignment.feature_edges = {{0, 1}, {0, 9999}};
  try {
    compute_cross_field(mesh, face_normals(mesh), o);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("0-9999"), std::string::npos) << e.what();
  }
}

TEST(CrossField, RejectsBadNormals) {
  const TriMesh mesh = test::make_cube(2);
  EXPECT_THROW(compute_cross_field(mesh, Eigen::MatrixX3d::Zero(3, 3), FieldOptions{}), InputError);
  Eigen::MatrixX3d N = face_normals(mesh);
  N.row(5).setZero();
  try {
    compute_cross_field(mesh, N, FieldOptions{});
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("face 5"), std::string::npos) << e.what();
  }
}

TEST(CrossField, CubeFeaturesAlignEveryFace) {
  // A clean cube with feature alignment: every face on a cube edge is constrained, the field is
  // parallel to the sides, exactly the 8 corners are singular.
  const TriMesh mesh = test::make_cube(6);
  FieldOptions o;
  o.alignment.mode = FieldAlignment::Features;
  FieldStats st;
  const CrossField field = compute_cross_field(mesh, face_normals(mesh), o, {}, &st);
  EXPECT_EQ(st.feature_edges, 12 * 6) << describe(st);
  EXPECT_EQ(st.singularities_by_quarters[1], 8) << describe(st);
  EXPECT_EQ(st.singularities, 8) << describe(st);
  EXPECT_LT(st.energy, 1e-10);
}

TEST(CrossField, CurvatureAlignmentOnCylinderFollowsAxis) {
  // Open cylinder: principal directions are the axis and the circles. Boundary alignment off, so
  // only curvature constrains.
  const TriMesh mesh = test::make_cylinder(1.0, 3.0, 32, 12);
  FieldOptions o;
  o.alignment.mode = FieldAlignment::Curvature;
  o.alignment.boundary = false;
  FieldStats st;
  const CrossField field = compute_cross_field(mesh, face_normals(mesh), o, {}, &st);
  EXPECT_EQ(st.curvature_faces, static_cast<int>(mesh.n_faces())) << describe(st);
  const Eigen::MatrixX3d w = field.direction();
  for (int f = 0; f < w.rows(); ++f) {
    const double along = std::abs(w(f, 2));  // |cos| to the axis z
    EXPECT_TRUE(along > 1 - 1e-6 || along < 1e-3) << "face " << f << " |w.z| = " << along;
  }
}

}  // namespace
}  // namespace lq
