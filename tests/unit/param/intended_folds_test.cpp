#include "lq/param/intended_folds.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lq/param/cut_graph.h"
#include "lq/param/cut_mesh.h"
#include "lq/param/orientation_energy.h"
#include "lq/param/repair_injectivity.h"
#include "lq/param/seamless_constraints.h"
#include "lq/solver/mixed_integer_solver.h"
#include "lq/util/errors.h"
#include "param_test_fields.h"
#include "test_meshes.h"

namespace lq {
namespace {
using namespace lq::test;

// A 12×12 grid of the unit square at S = 1/12: every grid edge is one grid unit, every face half a
// cell in space. Faces are numbered row by row, two per square (make_grid).
struct Grid {
  TriMesh mesh = make_grid(12, 12, 1.0, 1.0);
  Eigen::VectorXd S = Eigen::VectorXd::Constant(Eigen::Index(mesh.n_faces()), 1.0 / 12);
  ProjectedCross cross;
  Eigen::MatrixXd uv;
  Grid() {
    const Eigen::Index nf = Eigen::Index(mesh.n_faces());
    cross.reversed.assign(size_t(nf), 0);
    cross.w0.setZero(nf, 3);
    cross.w1.setZero(nf, 3);
    cross.projected_area.setZero(nf);
    uv.resize(nf, 6);
    for (auto f : mesh.faces()) {
      int k = 0;
      for (auto v : mesh.fv_range(f)) {
        uv(f.idx(), 2 * k) = 12 * mesh.point(v)[0];
        uv(f.idx(), 2 * k + 1) = 12 * mesh.point(v)[1];
        ++k;
      }
    }
  }
  //! Faces of the squares [x0, x1) × [y0, y1) (in grid units).
  std::vector<int> block(int x0, int x1, int y0, int y1) const {
    std::vector<int> faces;
    for (auto f : mesh.faces()) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (auto v : mesh.fv_range(f)) c += to_eigen(mesh.point(v)) * 12 / 3;
      if (c.x() > x0 && c.x() < x1 && c.y() > y0 && c.y() < y1) faces.push_back(f.idx());
    }
    return faces;
  }
  //! Reverse the crosses of `faces` and flip their images, scaled by `scale` (per-corner: the test
  //! judges areas only).
  void fold(const std::vector<int>& faces, double scale) {
    for (int f : faces) {
      cross.reversed[size_t(f)] = 1;
      for (int k = 0; k < 3; ++k) uv(f, 2 * k) = -scale * uv(f, 2 * k), uv(f, 2 * k + 1) *= scale;
    }
  }
};

TEST(IntendedFolds, AFoldBelowOneCellIsIntended) {
  Grid g;
  g.fold(g.block(3, 4, 3, 4), 0.95);     // one square: two faces, 0.9 cells in (u,v), 1 in space
  g.fold({g.block(7, 8, 7, 8)[0]}, 1.5);  // one face stretched 1.5²: 1.125 cells, 0.5 in space
  const IntendedFolds k = classify_folds(g.mesh, g.cross, g.S, g.uv, {});
  EXPECT_EQ(k.folds, 2);
  EXPECT_EQ(k.refused_folds, 1) << "only the face stretched beyond its own area and past a cell";
  EXPECT_EQ(k.refused_faces, 1);
  EXPECT_EQ(k.refused[size_t(g.block(7, 8, 7, 8)[0])], 1);
  for (int f : g.block(3, 4, 3, 4)) EXPECT_EQ(k.refused[size_t(f)], 0) << "a fold of its own size";
}

TEST(IntendedFolds, AWideFoldOfItsOwnSizeIsIntendedAndOneStretchedBeyondItIsRefused) {
  // A long crease folded over at the scale of its area in space (paper §6, Fig. 5; projected, a
  // little smaller) is intended however many cells it covers; the same fold stretched twice in
  // (u,v) is the map's, not the surface's.
  Grid kept, stretched;
  kept.fold(kept.block(2, 10, 5, 6), 0.9);
  stretched.fold(stretched.block(2, 10, 5, 6), 2.0);
  const IntendedFolds a = classify_folds(kept.mesh, kept.cross, kept.S, kept.uv, {});
  const IntendedFolds b = classify_folds(stretched.mesh, stretched.cross, stretched.S, stretched.uv, {});
  EXPECT_EQ(a.folds, 1);
  EXPECT_EQ(a.refused_folds, 0);
  EXPECT_EQ(b.folds, 1);
  EXPECT_EQ(b.refused_folds, 1);
  EXPECT_EQ(b.refused_faces, 16);
  EXPECT_NEAR(b.largest_refused_cells, 32.0, 1e-9);
}

TEST(IntendedFolds, SmallFoldsStayIntendedHoweverStretched) {
  Grid g;
  g.fold({g.block(5, 6, 5, 6)[0]}, 1.3);  // 0.845 cells against 0.5 in space: below a cell
  EXPECT_EQ(classify_folds(g.mesh, g.cross, g.S, g.uv, {}).refused_folds, 0);
}

TEST(IntendedFolds, FlipsWithoutAReversedCrossAreNoFoldsAndFacesWithoutAreaAreLeftOut) {
  Grid g;
  const std::vector<int> faces = g.block(2, 10, 5, 6);
  g.fold(faces, 2.0);
  for (int f : faces) g.cross.reversed[size_t(f)] = 0;
  EXPECT_EQ(classify_folds(g.mesh, g.cross, g.S, g.uv, {}).folds, 0);
  for (int f : faces) g.cross.reversed[size_t(f)] = 1;
  std::vector<char> no_orientation(g.mesh.n_faces(), 0);
  for (int f : faces) no_orientation[size_t(f)] = 1;
  EXPECT_EQ(classify_folds(g.mesh, g.cross, g.S, g.uv, no_orientation).folds, 0);
  EXPECT_THROW(classify_folds(g.mesh, g.cross, g.S, g.uv.topRows(3), {}), InputError);
}

TEST(IntendedFolds, WithdrawingAReversalReflectsTheFrame) {
  Grid g;
  const std::vector<int> faces = g.block(2, 10, 5, 6);
  g.fold(faces, 2.0);
  g.cross.w0.row(faces[0]) << 1, 0, 0;
  g.cross.w1.row(faces[0]) << 0, -1, 0;
  const ProjectedCross w = withdraw_refused_reversals(g.cross, classify_folds(g.mesh, g.cross, g.S, g.uv, {}));
  EXPECT_EQ(w.reversed[size_t(faces[0])], 0);
  EXPECT_EQ(w.w1.row(faces[0]), Eigen::RowVector3d(0, 1, 0));
  EXPECT_EQ(w.w0.row(faces[0]), Eigen::RowVector3d(1, 0, 0));
}

// ---- the repair of a refused fold ---------------------------------------------------------------

//! The MIQ map of a 12×12 grid at s = 1/12 with a constant field (the regular grid), one interior
//! vertex pushed `push` grid units along u across its ring, and the faces that flips given reversed
//! crosses, as a filtered normal pointing away from them would.
struct StretchedReversedFold {
  TriMesh mesh = make_grid(12, 12, 1.0, 1.0);
  CrossField cf = field_from_directions(mesh, constant_directions(mesh, {1, 0, 0}));
  CutGraph graph;
  CutMesh cut;
  ProjectedCross cross;
  SeamlessConstraints sc;
  Eigen::VectorXd S, x;
  std::vector<int> fixed;
  std::vector<int> folded;
  explicit StretchedReversedFold(double push) {
    std::vector<char> singular(mesh.n_vertices(), 0);
    graph = cut_graph(mesh, singular, cf.period_jump);
    cut = cut_mesh(mesh, graph.cut);
    cross = project_cross(mesh, cf, graph.face_rotation);
    sc = seamless_constraints(mesh, graph, cut, cross, singular, {}, true);
    S = Eigen::VectorXd::Constant(Eigen::Index(mesh.n_faces()), 1.0 / 12);
    const OrientationEnergy E = orientation_energy(mesh, cut, cross, S, {}, sc.n_variables);
    MixedIntegerProblem p;
    p.H = 2.0 * Eigen::SparseMatrix<double>(E.A.transpose() * E.A);
    p.g = 2.0 * (E.A.transpose() * E.b);
    p.C = sc.C;
    p.d = sc.d;
    p.integer_variables = sc.integer_variables;
    x = solve_mixed_integer(p).x;
    fixed = sc.integer_variables;
    fixed.insert(fixed.end(), sc.integer_coordinates.begin(), sc.integer_coordinates.end());
    for (Eigen::Index i = 2 * cut.copies(); i < sc.n_variables; ++i) fixed.push_back(int(i));
    const VertexHandle v(6 * 13 + 6);
    const int c = cut.corner_copy[3 * mesh.vf_begin(v)->idx() + corner_index(mesh, *mesh.vf_begin(v), v)];
    x[2 * c] += push;
    const Eigen::VectorXd a = areas(x);
    for (Eigen::Index f = 0; f < a.size(); ++f)
      if (a[f] < -1e-10) {
        folded.push_back(int(f));
        cross.reversed[size_t(f)] = 1;
        cross.w1.row(f) *= -1;
      }
  }
  Eigen::VectorXd areas(const Eigen::VectorXd& y) const {
    Eigen::VectorXd a(Eigen::Index(mesh.n_faces()));
    for (Eigen::Index f = 0; f < a.size(); ++f) {
      const int* k = &cut.corner_copy[3 * f];
      const Eigen::Vector2d p0 = y.segment<2>(2 * k[0]), p1 = y.segment<2>(2 * k[1]), p2 = y.segment<2>(2 * k[2]);
      a[f] = (p1.x() - p0.x()) * (p2.y() - p0.y()) - (p2.x() - p0.x()) * (p1.y() - p0.y());
    }
    return a;
  }
  Eigen::MatrixXd corner_uv(const Eigen::VectorXd& y) const {
    Eigen::MatrixXd uv(Eigen::Index(mesh.n_faces()), 6);
    for (Eigen::Index f = 0; f < uv.rows(); ++f)
      for (int k = 0; k < 3; ++k) uv.block<1, 2>(f, 2 * k) = y.segment<2>(2 * cut.corner_copy[3 * f + k]).transpose();
    return uv;
  }
};

TEST(IntendedFolds, TheRepairUnflipsARefusedFoldAndKeepsAnIntendedOne) {
  // Pushed 4 units, the ring's folded faces cover more than a cell and more than their area in
  // space: refused, and the repair, asked to unflip them, leaves every face positive.
  StretchedReversedFold big(4.0);
  ASSERT_GE(big.folded.size(), 2u);
  const IntendedFolds k = classify_folds(big.mesh, big.cross, big.S, big.corner_uv(big.x), {});
  EXPECT_EQ(k.refused_folds, 1);
  EXPECT_EQ(k.refused_faces, int(big.folded.size()));
  const ProjectedCross targets = withdraw_refused_reversals(big.cross, k);
  RepairStats st;
  const Eigen::VectorXd y =
      repair_injectivity(big.mesh, big.cut, targets, big.S, big.sc.C, big.sc.d, big.fixed, big.x, {}, &st);
  EXPECT_TRUE(st.accepted);
  EXPECT_EQ((big.areas(y).array() <= 1e-10).count(), 0) << "faces left flipped or collapsed";
  // Without the classification the same faces count as intended and nothing is repaired.
  RepairStats plain;
  repair_injectivity(big.mesh, big.cut, big.cross, big.S, big.sc.C, big.sc.d, big.fixed, big.x, {}, &plain);
  EXPECT_EQ(plain.bad_before, 0);
  EXPECT_FALSE(plain.accepted);
  // Pushed 1.2 units, the fold stays below a cell: intended, kept flipped by the repair.
  StretchedReversedFold small(1.2);
  ASSERT_GE(small.folded.size(), 1u);
  const IntendedFolds s = classify_folds(small.mesh, small.cross, small.S, small.corner_uv(small.x), {});
  EXPECT_EQ(s.refused_folds, 0);
  const Eigen::VectorXd z = repair_injectivity(small.mesh, small.cut, withdraw_refused_reversals(small.cross, s),
                                               small.S, small.sc.C, small.sc.d, small.fixed, small.x);
  for (int f : small.folded) EXPECT_LT(small.areas(z)[f], -1e-10) << "intended flip of face " << f << " undone";
}

}  // namespace
}  // namespace lq
