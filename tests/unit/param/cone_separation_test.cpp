// Keeping nearby singular vertices off one integer point (lq/param/cone_separation.h).
#include "lq/param/cone_separation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lq/param/compute_parametrization.h"
#include "lq/param/cut_graph.h"
#include "param_test_checks.h"
#include "param_test_fields.h"
#include "test_meshes.h"

namespace lq {
namespace {
using namespace lq::test;

//! A flat grid whose field has a +1/4 cone and a -1/4 cone planted at two vertices that are
//! `spacing` grid steps apart along x: θ = (arg(p − c₊) − arg(p − c₋)) / 4, the centres
//! nudged off the vertices into their dual cells so that each vertex carries one cone.
struct TwoCones {
  TriMesh mesh;
  CrossField field;
  int plus = -1, minus = -1;
};

TwoCones two_close_cones(int n, int i0, int j0, int spacing) {
  TwoCones t;
  t.mesh = make_grid(n, n, 1.0, 1.0);
  const double h = 1.0 / n;
  const Eigen::Vector2d cp(i0 * h + 0.1 * h, j0 * h + 0.05 * h), cm((i0 + spacing) * h + 0.1 * h, j0 * h + 0.05 * h);
  Eigen::MatrixX3d dir(Eigen::Index(t.mesh.n_faces()), 3);
  for (auto f : t.mesh.faces()) {
    Eigen::Vector2d c(0, 0);
    for (auto v : t.mesh.fv_range(f)) c += Eigen::Vector2d(t.mesh.point(v)[0], t.mesh.point(v)[1]) / 3;
    const double theta = (std::atan2(c.y() - cp.y(), c.x() - cp.x()) - std::atan2(c.y() - cm.y(), c.x() - cm.x())) / 4;
    dir.row(f.idx()) << std::cos(theta), std::sin(theta), 0;
  }
  t.field = field_from_directions(t.mesh, dir);
  for (const Singularity& s : t.field.singularities) (s.quarters > 0 ? t.plus : t.minus) = s.vertex;
  return t;
}

Eigen::Vector2d vertex_uv(const TriMesh& mesh, const Parametrization& p, int v) {
  const VertexHandle vh(v);
  return corner(p, mesh, *mesh.vf_range(vh).begin(), vh);
}

TEST(ConeSeparation, TwoPlantedConesCloserThanOneGridUnitNeverShareAPoint) {
  // Grid step 1/20, s = 1/4: the cones are 2/20 = 0.4 grid units apart. The gauge puts one cone
  // at (0,0); the relaxed map puts the other about 0.4 away, so plain rounding puts both on (0,0).
  const TwoCones t = two_close_cones(20, 8, 10, 2);
  ASSERT_EQ(t.field.singularities.size(), 2u);
  ASSERT_GE(t.plus, 0);
  ASSERT_GE(t.minus, 0);
  ParamOptions o;
  o.edge_length = 0.25;
  o.align_boundary = false;
  o.separate_cones = false;
  ParamStats plain, checked;
  const Parametrization pp = compute_parametrization(t.mesh, t.field, o, {}, &plain);
  o.separate_cones = true;
  const Parametrization pc = compute_parametrization(t.mesh, t.field, o, {}, &checked);
  const Eigen::Vector2d d_plain = vertex_uv(t.mesh, pp, t.plus) - vertex_uv(t.mesh, pp, t.minus);
  const Eigen::Vector2d d_checked = vertex_uv(t.mesh, pc, t.plus) - vertex_uv(t.mesh, pc, t.minus);
  std::printf("[ info ] cone offset plain (%g, %g), checked (%g, %g)\n", d_plain.x(), d_plain.y(),
              d_checked.x(), d_checked.y());
  EXPECT_EQ(plain.nearby_cone_pairs, 1) << "counted with the check off too";
  EXPECT_EQ(plain.cones_on_one_point, 1);
  EXPECT_EQ(plain.cone_rejections, 0) << "the check is off";
  EXPECT_EQ(plain.cones_kept_apart, 0);
  EXPECT_EQ(d_plain.cwiseAbs().sum(), 0) << "plain rounding puts both cones on (0,0)";
  EXPECT_EQ(checked.nearby_cone_pairs, 1);
  EXPECT_EQ(checked.cones_on_one_point, 0);
  EXPECT_EQ(checked.cones_kept_apart, 1) << "the pair's last integers are rounded jointly";
  EXPECT_EQ(d_checked.cwiseAbs().sum(), 1) << "the second cone takes the neighbouring point, one unit away";
  EXPECT_TRUE(is_seamless(t.mesh, t.field, pc, 1e-9));
}

TEST(ConeSeparation, FoldAwareRoundingOfThePlantedPairFoldsNoMoreThanPlainRounding) {
  // A +1/4 and a −1/4 cone 0.4 grid units apart: with the fold check the pair's joint choices
  // are ranked by the folds of their local update before keeping the points apart. Whatever it
  // picks, the map is seamless and has no more unintended flips before or after the repair.
  const TwoCones t = two_close_cones(20, 8, 10, 2);
  ASSERT_EQ(t.field.singularities.size(), 2u);
  ParamOptions o;
  o.edge_length = 0.25;
  o.align_boundary = false;
  ParamStats plain, aware;
  compute_parametrization(t.mesh, t.field, o, {}, &plain);
  o.separate_cones = true;
  o.fold_aware_rounding = true;
  const Parametrization p = compute_parametrization(t.mesh, t.field, o, {}, &aware);
  EXPECT_EQ(aware.nearby_cone_pairs, 1);
  EXPECT_LE(aware.repair.unintended_before, plain.repair.unintended_before);
  EXPECT_LE(aware.flipped_other, plain.flipped_other);
  EXPECT_TRUE(is_seamless(t.mesh, t.field, p, 1e-9));
}

TEST(ConeSeparation, PairsAreTheConesWithinTwoEdgeLengthsOnly) {
  for (int spacing : {2, 6, 12}) {  // 0.1, 0.3 and 0.6 model units with s = 0.25 (ball 0.5)
    const TwoCones t = two_close_cones(20, 4, 10, spacing);
    ASSERT_EQ(t.field.singularities.size(), 2u);
    std::vector<char> singular(t.mesh.n_vertices(), 0);
    singular[t.plus] = singular[t.minus] = 1;
    const CutGraph graph = cut_graph(t.mesh, singular, t.field.period_jump);
    const CutMesh cut = cut_mesh(t.mesh, graph.cut);
    const Eigen::VectorXd S = Eigen::VectorXd::Constant(Eigen::Index(t.mesh.n_faces()), 0.25);
    const auto pairs = nearby_cone_copies(t.mesh, cut, singular, S);
    EXPECT_EQ(pairs.empty(), spacing == 12) << "spacing " << spacing;
    for (const auto& [a, b] : pairs) {
      EXPECT_LT(a, b);
      EXPECT_NE(cut.copy_vertex[a], cut.copy_vertex[b]);
    }
  }
}

TEST(ConeSeparation, CheckCountsOnlyDecidedCoincidentPairs) {
  const RoundingCheck check = cone_separation_check({{0, 1}, {1, 2}});
  ASSERT_EQ(check.watched.size(), 4u);
  EXPECT_EQ(check.watched[0], (RoundingCheck::Form{{0, 1.0}, {2, -1.0}})) << "u_0 - u_1";
  EXPECT_EQ(check.watched[3], (RoundingCheck::Form{{3, 1.0}, {5, -1.0}})) << "v_1 - v_2";
  const double nan = std::nan("");
  EXPECT_EQ(check.violations({0, 0, 1, 0}), 1);
  EXPECT_EQ(check.violations({0, 0, 0, 0}), 2);
  EXPECT_EQ(check.violations({0, nan, 0, 0}), 1) << "pair 0 is undecided";
  EXPECT_EQ(check.violations({0.4, -0.4, 0, 0.6}), 1);
  EXPECT_EQ(check.apart, (std::vector<std::pair<int, int>>{{0, 1}, {2, 3}})) << "u and v of each pair";
  EXPECT_FALSE(cone_separation_check({}).active());
}

}  // namespace
}  // namespace lq
