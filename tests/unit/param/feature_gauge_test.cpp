// Feature iso-lines and the gauge (lq/param/seamless_constraints.h, feature_constraints.h): the
// coordinate the gauge pins is an integer (0), so feature rows that tie it to the seams'
// translations are consistent, and a consistent set of features is kept whole.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "lq/param/cut_graph.h"
#include "lq/param/cut_mesh.h"
#include "lq/param/feature_constraints.h"
#include "lq/param/parametrize_with_features.h"
#include "lq/param/projected_cross.h"
#include "lq/param/seamless_constraints.h"
#include "lq/solver/constraint_elimination.h"
#include "param_test_checks.h"

namespace lq {
namespace {
using namespace lq::test;

// The cube's own field (each face's direction one of the cube axes) on the flat cube, not the
// sphere: its 12 edges are sharp features that the field follows exactly.
struct FlatCube {
  TriMesh mesh;
  CrossField field;
  std::vector<std::pair<int, int>> features;
};

FlatCube flat_cube(int n) {
  FlatCube c;
  c.mesh = make_cube(n);
  const Eigen::MatrixX3d N = face_normals(c.mesh);
  Eigen::MatrixX3d dir(N.rows(), 3);
  for (Eigen::Index f = 0; f < N.rows(); ++f) {
    Eigen::Index axis;
    N.row(f).cwiseAbs().maxCoeff(&axis);
    dir.row(f) = Eigen::RowVector3d::Unit((axis + 1) % 3);
  }
  c.field = field_from_directions(c.mesh, dir);
  for (auto e : c.mesh.edges()) {
    const HalfedgeHandle h = c.mesh.halfedge_handle(e, 0);
    const int f = c.mesh.face_handle(h).idx(), g = c.mesh.face_handle(c.mesh.opposite_halfedge_handle(h)).idx();
    if (N.row(f).dot(N.row(g)) < 0.5)
      c.features.emplace_back(c.mesh.from_vertex_handle(h).idx(), c.mesh.to_vertex_handle(h).idx());
  }
  return c;
}

// The gauge's pins are constants before any other row: each pinned coordinate is eliminated by
// its own pin row (x_k = 0), not as a combination of translations by a seam row through the cone.
TEST(FeatureGauge, PinnedCoordinatesAreEliminatedByTheirPinRows) {
  const CubeSphere cs = cube_sphere(4, 1.0);
  std::vector<char> singular(cs.mesh.n_vertices(), 0);
  for (const Singularity& s : cs.field.singularities) singular[s.vertex] = 1;
  const CutGraph graph = cut_graph(cs.mesh, singular, cs.field.period_jump);
  const CutMesh cut = cut_mesh(cs.mesh, graph.cut);
  const ProjectedCross cross = project_cross(cs.mesh, cs.field, graph.face_rotation, 0.1);
  const SeamlessConstraints sc = seamless_constraints(cs.mesh, graph, cut, cross, singular, {}, true);
  ASSERT_EQ(sc.pinned.size(), 2u);
  for (int k : sc.pinned) ASSERT_TRUE(singular[cut.copy_vertex[k / 2]]) << "the gauge pins a cone's copy";
  std::vector<char> is_integer(sc.n_variables, 0);
  for (int i : sc.integer_variables) is_integer[i] = 1;
  const ConstraintElimination el = eliminate_constraints(sc.C, sc.d, is_integer);
  const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = sc.C;
  for (int k : sc.pinned) {
    const int r = el.eliminating_row[k];
    ASSERT_GE(r, 0) << "pinned coordinate " << k << " not eliminated";
    EXPECT_EQ(rows.row(r).nonZeros(), 1) << "pinned coordinate " << k << " eliminated by row " << r
                                         << ", not by its pin row";
    EXPECT_EQ(el.q[k], 0.0);
    EXPECT_EQ(el.P.row(k).norm(), 0.0);
  }
}

TEST(FeatureGauge, CubeEdgesAreConsistentWithTheSeams) {
  const FlatCube c = flat_cube(6);
  ASSERT_EQ(c.field.singularities.size(), 8u);
  ASSERT_EQ(c.features.size(), 12u * 6u);
  EXPECT_TRUE(conflicting_feature_edges(c.mesh, c.field, c.features, 0.1, true).empty());
}

TEST(FeatureGauge, CubeKeepsEveryFeatureEdgeOnAnIntegerIsoLine) {
  const FlatCube c = flat_cube(6);
  ParamOptions o;
  o.edge_length = 0.2;
  o.feature_edges = c.features;
  const FeatureParametrization fp = parametrize_with_features(c.mesh, c.field, o);
  EXPECT_TRUE(fp.warnings.empty()) << fp.warnings.front();
  EXPECT_EQ(fp.feature_edges.size(), c.features.size());
  EXPECT_TRUE(is_seamless(c.mesh, c.field, fp.param, 1e-9));
  // Each feature edge keeps one coordinate constant and integer in the faces on both sides.
  for (const auto& [a, b] : c.features) {
    const HalfedgeHandle h = c.mesh.find_halfedge(VertexHandle(a), VertexHandle(b));
    for (const FaceHandle f : {FaceHandle(c.mesh.face_handle(h)), FaceHandle(c.mesh.opposite_face_handle(h))}) {
      const Eigen::Vector2d ga = corner(fp.param, c.mesh, f, VertexHandle(a));
      const Eigen::Vector2d gb = corner(fp.param, c.mesh, f, VertexHandle(b));
      const int axis = std::abs(gb[0] - ga[0]) < std::abs(gb[1] - ga[1]) ? 0 : 1;
      EXPECT_NEAR(ga[axis], gb[axis], 1e-9) << "feature edge (" << a << "," << b << ")";
      EXPECT_NEAR(ga[axis], std::round(ga[axis]), 1e-9) << "feature edge (" << a << "," << b << ")";
    }
  }
  EXPECT_EQ(fp.stats.flipped, 0);
}

}  // namespace
}  // namespace lq
