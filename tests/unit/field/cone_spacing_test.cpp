// Cone spacing: opposite-sign pairs closer than the spacing cancel, the index sum stays chi.
#include <cmath>

#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include "field_test_meshes.h"
#include "lq/field/compute_cross_field.h"
#include "lq/field/cone_spacing.h"
#include "lq/field/gaussian_curvature.h"
#include "lq/field/reference_frames.h"
#include "lq/field/singularity_index.h"
#include "lq/field/transport_angle.h"
#include "lq/mesh/face_geometry.h"

namespace lq {
namespace {

int nearest_vertex(const TriMesh& mesh, double x, double y) {
  int best = -1;
  double bd = 1e300;
  for (auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    const double d = std::hypot(p[0] - x, p[1] - y);
    if (d < bd) { bd = d; best = v.idx(); }
  }
  return best;
}

// The smoothest angles for given jumps, constrained faces fixed (a plain least-squares solve).
Eigen::VectorXd smoothest_angles(const TriMesh& mesh, const Eigen::VectorXd& kappa, const std::vector<char>& fixed,
                                 const Eigen::VectorXd& theta0, const std::vector<int>& p) {
  const int nf = int(mesh.n_faces());
  std::vector<int> var(nf, -1);
  int n = 0;
  for (int f = 0; f < nf; ++f)
    if (!fixed[f]) var[f] = n++;
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
    const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
    double c = kappa[e.idx()] + M_PI / 2 * p[e.idx()];
    if (var[i] < 0) c += theta0[i];
    if (var[j] < 0) c -= theta0[j];
    if (var[i] >= 0) { trip.emplace_back(var[i], var[i], 1.0); g[var[i]] -= c; }
    if (var[j] >= 0) { trip.emplace_back(var[j], var[j], 1.0); g[var[j]] += c; }
    if (var[i] >= 0 && var[j] >= 0) { trip.emplace_back(var[i], var[j], -1.0); trip.emplace_back(var[j], var[i], -1.0); }
  }
  Eigen::SparseMatrix<double> H(n, n);
  H.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(H);
  const Eigen::VectorXd x = solver.solve(g);
  Eigen::VectorXd theta = theta0;
  for (int f = 0; f < nf; ++f)
    if (var[f] >= 0) theta[f] = x[var[f]];
  return theta;
}

TEST(ConeSpacing, PlantedPairThreeTenthsOfSApartCancels) {
  // A flat square, boundary aligned (the field is constant, cones only at the four corners).
  const TriMesh mesh = test::make_grid(40, 40, 1.0, 1.0);
  const double s = 0.3, h = 1.0 / 40;
  FieldOptions o;
  o.cone_spacing = 0;
  const CrossField field = compute_cross_field(mesh, face_normals(mesh), o);
  ASSERT_EQ(field.singularities.size(), 4u);
  // Plant +1/4 at a and -1/4 at b, 0.3 s apart along x: one quarter more on each edge of the path.
  const int a = nearest_vertex(mesh, 0.5, 0.5), b = nearest_vertex(mesh, 0.5 + 0.3 * s, 0.5);
  ASSERT_NEAR((mesh.point(mesh.vertex_handle(b)) - mesh.point(mesh.vertex_handle(a))).norm(), 0.3 * s, h / 2);
  std::vector<int> p = field.period_jump;
  for (int v = a; v != b;) {
    HalfedgeHandle step;
    for (auto g : mesh.voh_range(mesh.vertex_handle(v)))
      if (std::abs(mesh.point(mesh.to_vertex_handle(g))[1] - 0.5) < 1e-9 &&
          mesh.point(mesh.to_vertex_handle(g))[0] > mesh.point(mesh.vertex_handle(v))[0] + 1e-9)
        step = g;
    ASSERT_TRUE(step.is_valid());
    p[mesh.edge_handle(step).idx()] -= static_cast<int>(std::lround((step.idx() & 1) ? 1.0 : -1.0));
    v = mesh.to_vertex_handle(step).idx();
  }
  const Eigen::VectorXd kappa = transport_angles(mesh, field.normals, field.reference);
  Eigen::VectorXd theta = smoothest_angles(mesh, kappa, field.constrained, field.theta, p);
  const Eigen::VectorXd K = gaussian_curvature(mesh, field.normals);
  std::vector<int> q = vertex_indices(mesh, field.normals, field.reference, theta, kappa, p, K).quarters;
  ASSERT_EQ(q[a], 1);
  ASSERT_EQ(q[b], -1);

  ConeSpacingOptions spacing;
  spacing.spacing = s;
  const Eigen::VectorXd weights = Eigen::VectorXd::Ones(mesh.n_edges());
  const ConeSpacingResult r = cancel_close_cone_pairs(mesh, kappa, weights, field.constrained, q, theta, p, spacing);
  EXPECT_EQ(r.pairs_found, 1);
  EXPECT_EQ(r.pairs_cancelled, 1);
  EXPECT_EQ(q[a], 0);
  EXPECT_EQ(q[b], 0);
  // The indices recomputed from the new jumps agree: only the four corners are left.
  const std::vector<int> again = vertex_indices(mesh, field.normals, field.reference, theta, kappa, p, K).quarters;
  int cones = 0, sum = 0;
  for (int x : again) { cones += x != 0; sum += x; }
  EXPECT_EQ(cones, 4);
  EXPECT_EQ(sum, 4);
}

// Raise I(a) by a quarter and lower I(c) by one: along grid lines from a to c (first x, then y),
// one quarter less on each edge, oriented as in cancel_close_cone_pairs.
void plant_pair(const TriMesh& mesh, std::vector<int>& p, int a, int c) {
  const auto target = mesh.point(mesh.vertex_handle(c));
  for (int v = a; v != c;) {
    const auto here = mesh.point(mesh.vertex_handle(v));
    const int axis = std::abs(here[0] - target[0]) > 1e-9 ? 0 : 1;
    const double dir = target[axis] > here[axis] ? 1 : -1;
    HalfedgeHandle step;
    for (auto g : mesh.voh_range(mesh.vertex_handle(v))) {
      const auto d = mesh.point(mesh.to_vertex_handle(g)) - here;
      if (std::abs(d[1 - axis]) < 1e-9 && d[axis] * dir > 1e-9) step = g;
    }
    ASSERT_TRUE(step.is_valid());
    p[mesh.edge_handle(step).idx()] -= (step.idx() & 1) ? 1 : -1;
    v = mesh.to_vertex_handle(step).idx();
  }
}

// Three +1/4 cones planted within 0.5 s of each other on a flat grid of the unit square (s =
// planted_spacing), their -1/4 partners far from them and from each other; the angles re-solved
// for the planted jumps, and the indices they give.
struct PlantedCluster {
  TriMesh mesh;
  CrossField field;
  std::vector<int> p;
  Eigen::VectorXd kappa, theta, K;
  std::vector<int> q;
};
constexpr double planted_spacing = 0.2;

PlantedCluster planted_cluster() {
  PlantedCluster c{test::make_grid(60, 60, 1.0, 1.0), {}, {}, {}, {}, {}, {}};
  FieldOptions o;
  o.cone_spacing = 0;
  c.field = compute_cross_field(c.mesh, face_normals(c.mesh), o);
  c.p = c.field.period_jump;
  const double cluster[3][2] = {{0.5, 0.5}, {0.55, 0.5}, {0.5, 0.55}};
  const double partner[3][2] = {{0.2, 0.2}, {0.8, 0.2}, {0.2, 0.8}};
  for (int k = 0; k < 3; ++k)
    plant_pair(c.mesh, c.p, nearest_vertex(c.mesh, cluster[k][0], cluster[k][1]),
               nearest_vertex(c.mesh, partner[k][0], partner[k][1]));
  c.kappa = transport_angles(c.mesh, c.field.normals, c.field.reference);
  c.theta = smoothest_angles(c.mesh, c.kappa, c.field.constrained, c.field.theta, c.p);
  c.K = gaussian_curvature(c.mesh, c.field.normals);
  c.q = vertex_indices(c.mesh, c.field.normals, c.field.reference, c.theta, c.kappa, c.p, c.K).quarters;
  return c;
}

TEST(ConeSpacing, ClusterOfThreeIsSpreadToTheSpacing) {
  PlantedCluster planted = planted_cluster();
  auto& [mesh, field, p, kappa, theta, K, q] = planted;
  const double s = planted_spacing;
  ASSERT_EQ(cones_of(q).size(), 10u) << "four corners, three +1/4, three -1/4";
  ASSERT_GT(nearest_cone_distances(mesh, cones_of(q), s, s).below, 0);

  ConeSpacingOptions spacing;
  spacing.spacing = s;
  const ConeSpacingResult r = cancel_close_cone_pairs(mesh, kappa, Eigen::VectorXd::Ones(mesh.n_edges()),
                                                      field.constrained, q, theta, p, spacing);
  EXPECT_EQ(r.pairs_found, 0) << "the opposite signs are farther than s";
  EXPECT_GE(r.cones_moved, 2);
  const std::vector<int> again = vertex_indices(mesh, field.normals, field.reference, theta, kappa, p, K).quarters;
  EXPECT_EQ(again, q) << "the indices follow the new jumps";
  const std::vector<Singularity> after = cones_of(again);
  EXPECT_EQ(after.size(), 10u);
  int sum = 0;
  for (const Singularity& c : after) sum += c.quarters;
  EXPECT_EQ(sum, 4);
  const NearestConeDistances nd = nearest_cone_distances(mesh, after, s, s);
  EXPECT_EQ(nd.below, 0);
  EXPECT_GE(nd.min, 1.0);
}

TEST(ConeSpacing, CurvatureForcesOnlyTheIndexItCovers) {
  EXPECT_TRUE(curvature_forces(-2, -1.6)) << "-1.6 quarter turns round to the cluster's -2";
  EXPECT_FALSE(curvature_forces(-3, -1.7)) << "one cone more than the curvature holds";
  EXPECT_TRUE(curvature_forces(2, 4.3));
  EXPECT_FALSE(curvature_forces(2, -2.0)) << "curvature of the other sign";
  EXPECT_FALSE(curvature_forces(0, 0.0)) << "an opposite-sign pair cancels, whatever the curvature";
  EXPECT_FALSE(curvature_forces(0, 3.0));
}

TEST(ConeSpacing, CubeCornersCloserThanTheThresholdAreForced) {
  // The eight corners of the unit cube carry +1/4 each and all of its curvature (pi/2 each):
  // with a threshold of 1.5 every corner's nearest corner (1 apart) is too close, and every pair
  // is forced: the curvature within 1.5 of the pair is exactly the index of its corners.
  const TriMesh mesh = test::make_cube(6);
  const Eigen::VectorXd K = gaussian_curvature(mesh, face_normals(mesh));
  std::vector<Singularity> corners;
  for (auto v : mesh.vertices())
    if (std::abs(K[v.idx()] - M_PI / 2) < 1e-9) corners.push_back({v.idx(), 1});
  ASSERT_EQ(corners.size(), 8u);
  const std::vector<ClosePair> pairs = close_cone_pairs(mesh, K, corners, 1.0, 1.5);
  ASSERT_FALSE(pairs.empty());
  for (const ClosePair& p : pairs) {
    EXPECT_NEAR(p.distance, 1.0, 1e-9);
    EXPECT_EQ(p.quarters, 2);
    EXPECT_EQ(p.cluster_quarters, p.cluster_cones);
    EXPECT_NEAR(p.curvature_quarters, p.cluster_quarters, 1e-6);
    EXPECT_TRUE(p.forced);
  }
  EXPECT_TRUE(close_cone_pairs(mesh, K, corners, 1.0, 0.9).empty()) << "no corner within 0.9 of another";
}

TEST(ConeSpacing, UnforcedConesOnAFlatSquareAreMovedApart) {
  // Three +1/4 planted within 0.5 s on a flat square (no curvature there): every close pair is
  // unforced, and with the spreading off the unforced move alone takes them one spacing apart.
  PlantedCluster planted = planted_cluster();
  auto& [mesh, field, p, kappa, theta, K, q] = planted;
  const double s = planted_spacing;
  const std::vector<ClosePair> before = close_cone_pairs(mesh, K, cones_of(q), s, s);
  ASSERT_FALSE(before.empty());
  for (const ClosePair& c : before) EXPECT_FALSE(c.forced) << "flat: no curvature holds the cluster";

  ConeSpacingOptions spacing;
  spacing.spacing = s;
  spacing.spread = false;
  spacing.move_unforced = true;
  const ConeSpacingResult r = cancel_close_cone_pairs(mesh, kappa, Eigen::VectorXd::Ones(mesh.n_edges()),
                                                      field.constrained, q, theta, p, spacing, &K);
  EXPECT_GE(r.unforced_moved, 2);
  EXPECT_EQ(r.cones_moved, r.unforced_moved);
  const std::vector<int> again = vertex_indices(mesh, field.normals, field.reference, theta, kappa, p, K).quarters;
  EXPECT_EQ(again, q) << "the indices follow the new jumps";
  EXPECT_EQ(cones_of(again).size(), 10u);
  EXPECT_TRUE(close_cone_pairs(mesh, K, cones_of(again), s, s).empty());
}

TEST(ConeSpacing, ForcedCornersAreNotMoved) {
  // The cube's corners with a spacing of 1.5: all close, all forced; the unforced move leaves
  // the field as it is.
  const TriMesh mesh = test::make_cube(6);
  FieldOptions o;
  o.cone_spacing = 0;
  CrossField field = compute_cross_field(mesh, face_normals(mesh), o);
  ASSERT_EQ(field.singularities.size(), 8u);
  const Eigen::VectorXd kappa = transport_angles(mesh, field.normals, field.reference);
  const Eigen::VectorXd K = gaussian_curvature(mesh, field.normals);
  std::vector<int> q = vertex_indices(mesh, field.normals, field.reference, field.theta, kappa, field.period_jump, K).quarters;
  const std::vector<int> p0 = field.period_jump;
  ConeSpacingOptions spacing;
  spacing.spacing = 1.5;
  spacing.spread = false;
  spacing.move_unforced = true;
  const ConeSpacingResult r = cancel_close_cone_pairs(mesh, kappa, Eigen::VectorXd::Ones(mesh.n_edges()),
                                                      field.constrained, q, field.theta, field.period_jump, spacing, &K);
  EXPECT_EQ(r.unforced_moved, 0);
  EXPECT_EQ(field.period_jump, p0);
}

TEST(ConeSpacing, PairFartherThanTheSpacingStays) {
  const TriMesh mesh = test::make_grid(20, 20, 1.0, 1.0);
  FieldOptions o;
  o.cone_spacing = 0;
  CrossField field = compute_cross_field(mesh, face_normals(mesh), o);
  std::vector<int> q(mesh.n_vertices(), 0);
  q[nearest_vertex(mesh, 0.3, 0.5)] = 1;
  q[nearest_vertex(mesh, 0.7, 0.5)] = -1;  // 0.4 apart
  ConeSpacingOptions spacing;
  spacing.spacing = 0.3;
  const ConeSpacingResult r = cancel_close_cone_pairs(mesh, Eigen::VectorXd::Zero(mesh.n_edges()),
                                                      Eigen::VectorXd::Ones(mesh.n_edges()), field.constrained, q,
                                                      field.theta, field.period_jump, spacing);
  EXPECT_EQ(r.pairs_found, 0);
}

// Stock MIQ (sigma = 0) scatters cones on noisy surfaces; spacing at a given s cancels pairs and
// the index sum stays the Euler characteristic.
void expect_sum_is_chi(TriMesh mesh, int chi, double s, double noise) {
  test::displace_randomly(mesh, noise, 3);
  FieldOptions o;
  o.edge_length = s;
  FieldStats st, off;
  compute_cross_field(mesh, face_normals(mesh), o, {}, &st);
  o.cone_spacing = 0;
  compute_cross_field(mesh, face_normals(mesh), o, {}, &off);
  EXPECT_EQ(st.euler_characteristic, chi);
  EXPECT_EQ(st.index_sum_quarters, 4 * chi);
  EXPECT_EQ(off.index_sum_quarters, 4 * chi);
  EXPECT_GT(st.cones_cancelled, 0) << "the noise must leave close pairs to cancel";
  EXPECT_EQ(st.singularities, off.singularities - st.cones_cancelled);
  EXPECT_LE(st.cones_below_spacing, off.cones_below_spacing);
}

TEST(ConeSpacing, IndexSumIsChiOnSphereTorusAndHandle) {
  // Noise of about half an edge length (as in NoisySphereMiqDropsToEight), s of a few edges.
  expect_sum_is_chi(test::make_icosphere(4), 2, 0.3, 0.03);
  expect_sum_is_chi(test::make_torus(2.0, 0.8, 48, 24), 0, 0.8, 0.1);
  expect_sum_is_chi(test::make_sphere_with_handle(4, 0.28, 0.06), 0, 0.3, 0.03);
}

}  // namespace
}  // namespace lq
