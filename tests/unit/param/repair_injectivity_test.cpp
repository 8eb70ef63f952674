#include "lq/param/repair_injectivity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "lq/param/cut_graph.h"
#include "lq/param/map_validity.h"
#include "lq/param/orientation_energy.h"
#include "lq/param/seamless_constraints.h"
#include "lq/param/untangling_energy.h"
#include "lq/solver/mixed_integer_solver.h"
#include "param_test_checks.h"
#include "test_meshes.h"

namespace lq {
namespace {
using namespace lq::test;

// ---- the per-triangle energy ----------------------------------------------------------------

TEST(UntanglingEnergy, IsOneAtTheIdentityForSmallEpsilon) {
  EXPECT_NEAR(untangling_energy(Eigen::Vector4d(1, 0, 0, 1), 1.0 / 128, 1e-8), 1.0, 1e-12);
  // Any rotation is ideal too; a uniform scale by 2 costs more (area term, and the conformal term
  // tr(JᵀJ)/(2 det J) stays 1).
  const double c = std::cos(0.3), s = std::sin(0.3);
  EXPECT_NEAR(untangling_energy(Eigen::Vector4d(c, -s, s, c), 1.0 / 128, 1e-8), 1.0, 1e-12);
  EXPECT_GT(untangling_energy(Eigen::Vector4d(2, 0, 0, 2), 1.0 / 128, 1e-8), 1.0 + 1e-3);
}

TEST(UntanglingEnergy, InvertedJacobiansHaveAFiniteEnergyThatGrowsAsEpsilonShrinks) {
  const Eigen::Vector4d reflected(1, 0, 0, -1);
  const double a = untangling_energy(reflected, 1.0 / 128, 1e-1), b = untangling_energy(reflected, 1.0 / 128, 1e-3);
  EXPECT_TRUE(std::isfinite(a) && std::isfinite(b));
  EXPECT_GT(b, 1000 * a);  // χ(−1, ε) ≈ ε²/4
  EXPECT_NEAR(untangling_chi(-1, 1e-3), 0.25e-6, 1e-12);
  EXPECT_NEAR(untangling_chi(1, 0), 1, 1e-15);
}

TEST(UntanglingEnergy, GradientAndHessianMatchFiniteDifferences) {
  const double lambda = 0.3, eps = 0.2, h = 1e-6;
  for (const Eigen::Vector4d j : {Eigen::Vector4d(1.2, 0.3, -0.4, 0.9), Eigen::Vector4d(0.5, 1.1, 0.7, -0.8),
                                  Eigen::Vector4d(0.01, 0.0, 0.02, -0.03)}) {
    Eigen::Vector4d g;
    Eigen::Matrix4d Hpsd;
    untangling_energy(j, lambda, eps, g, Hpsd);
    const Eigen::Matrix4d H = untangling_energy_exact_hessian(j, lambda, eps);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector4d e = Eigen::Vector4d::Unit(k) * h;
      const double fd = (untangling_energy(j + e, lambda, eps) - untangling_energy(j - e, lambda, eps)) / (2 * h);
      EXPECT_NEAR(g[k], fd, 1e-5 * std::max(1.0, std::abs(fd))) << "gradient " << k << " at " << j.transpose();
      Eigen::Vector4d gp, gm;
      Eigen::Matrix4d unused;
      untangling_energy(j + e, lambda, eps, gp, unused);
      untangling_energy(j - e, lambda, eps, gm, unused);
      const Eigen::Vector4d col = (gp - gm) / (2 * h);
      EXPECT_LT((H.col(k) - col).norm(), 1e-4 * std::max(1.0, col.norm())) << "Hessian column " << k;
    }
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(Hpsd).eigenvalues().minCoeff(), -1e-9);
    // Where the exact Hessian is positive definite the projection leaves it alone.
    if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(H).eigenvalues().minCoeff() > 0)
      EXPECT_LT((H - Hpsd).norm(), 1e-9 * H.norm());
  }
}

TEST(UntanglingEnergy, ClosedFormProjectionEqualsTheEigenProjectionOfTheExactHessian) {
  // The projected Hessian comes from a 2×2 block and two known eigenvalues (untangling_energy.cpp);
  // it must be what clamping the eigenvalues of the exact 4×4 Hessian gives, on folded, collapsed,
  // conformal (β = 0) and anti-conformal (α = 0) Jacobians alike.
  const Eigen::Vector4d js[] = {{1.2, 0.3, -0.4, 0.9}, {0.5, 1.1, 0.7, -0.8}, {0.01, 0.0, 0.02, -0.03},
                                {1, 0, 0, 1},           {0.6, -0.8, 0.8, 0.6}, {1, 0, 0, -1},
                                {0, 0, 0, 0},           {-2.0, 0.1, 0.3, 0.4}, {0.2, 3.0, -2.9, 0.1}};
  for (const double lambda : {1.0 / 128, 0.3})
    for (const double eps : {1.0, 0.2, 1e-3})
      for (const Eigen::Vector4d& j : js) {
        Eigen::Vector4d g;
        Eigen::Matrix4d Hpsd;
        untangling_energy(j, lambda, eps, g, Hpsd);
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(untangling_energy_exact_hessian(j, lambda, eps));
        const Eigen::Matrix4d expected =
            eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * eig.eigenvectors().transpose();
        EXPECT_LT((Hpsd - expected).norm(), 1e-9 * std::max(1.0, expected.norm()))
            << "j = " << j.transpose() << ", lambda " << lambda << ", eps " << eps;
      }
}

// ---- the repair on real MIQ constraints ------------------------------------------------------

//! The pieces compute_parametrization builds, solved by the mixed-integer solver.
struct SolvedMap {
  CutGraph graph;
  CutMesh cut;
  ProjectedCross cross;
  SeamlessConstraints sc;
  Eigen::VectorXd S, x;
  std::vector<int> fixed;  // the integers and the translations
};

SolvedMap solve(const TriMesh& mesh, const CrossField& cf, double s) {
  SolvedMap m;
  std::vector<char> singular(mesh.n_vertices(), 0);
  for (const Singularity& v : cf.singularities) singular[v.vertex] = v.quarters != 0;
  m.graph = cut_graph(mesh, singular, cf.period_jump);
  m.cut = cut_mesh(mesh, m.graph.cut);
  m.cross = project_cross(mesh, cf, m.graph.face_rotation);
  m.sc = seamless_constraints(mesh, m.graph, m.cut, m.cross, singular, {}, true);
  m.S = Eigen::VectorXd::Constant(Eigen::Index(mesh.n_faces()), s);
  const OrientationEnergy E = orientation_energy(mesh, m.cut, m.cross, m.S, {}, m.sc.n_variables);
  MixedIntegerProblem p;
  p.H = 2.0 * Eigen::SparseMatrix<double>(E.A.transpose() * E.A);
  p.g = 2.0 * (E.A.transpose() * E.b);
  p.C = m.sc.C;
  p.d = m.sc.d;
  p.integer_variables = m.sc.integer_variables;
  m.x = solve_mixed_integer(p).x;
  m.fixed = m.sc.integer_variables;
  m.fixed.insert(m.fixed.end(), m.sc.integer_coordinates.begin(), m.sc.integer_coordinates.end());
  for (Eigen::Index i = 2 * m.cut.copies(); i < m.sc.n_variables; ++i) m.fixed.push_back(int(i));
  return m;
}

Eigen::VectorXd areas(const SolvedMap& m, const Eigen::VectorXd& x) {
  const Eigen::Index nf = Eigen::Index(m.cut.corner_copy.size() / 3);
  Eigen::VectorXd a(nf);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int* c = &m.cut.corner_copy[3 * f];
    const Eigen::Vector2d p0 = x.segment<2>(2 * c[0]), p1 = x.segment<2>(2 * c[1]), p2 = x.segment<2>(2 * c[2]);
    a[f] = (p1.x() - p0.x()) * (p2.y() - p0.y()) - (p2.x() - p0.x()) * (p1.y() - p0.y());
  }
  return a;
}

bool in_constraints(const SolvedMap& m, int coordinate) {
  const Eigen::SparseMatrix<double> col = m.sc.C.col(coordinate);
  return col.nonZeros() > 0 || std::count(m.fixed.begin(), m.fixed.end(), coordinate) > 0;
}

double residual(const SolvedMap& m, const Eigen::VectorXd& x) { return (m.sc.C * x - m.sc.d).cwiseAbs().maxCoeff(); }

Parametrization as_parametrization(const SolvedMap& m, const Eigen::VectorXd& x) {
  Parametrization p;
  const Eigen::Index nf = Eigen::Index(m.cut.corner_copy.size() / 3);
  p.corner_uv.resize(nf, 6);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) p.corner_uv.block<1, 2>(f, 2 * k) = x.segment<2>(2 * m.cut.corner_copy[3 * f + k]).transpose();
  p.seam = m.graph.cut;
  return p;
}

//! A 12×12 grid of the unit square at s = 1/12 (one grid unit per edge) with a constant field:
//! the MIQ map is the regular grid; then vertex (6,6) is pushed 1.7 grid units along u and 0.6
//! along v, across its 1-ring.
struct PlantedFold {
  TriMesh mesh = make_grid(12, 12, 1.0, 1.0);
  CrossField cf = field_from_directions(mesh, constant_directions(mesh, {1, 0, 0}));
  SolvedMap m = solve(mesh, cf, 1.0 / 12);
  int vertex = 6 * 13 + 6;
  Eigen::VectorXd x;
  PlantedFold() {
    x = m.x;
    const int c = m.cut.corner_copy[3 * mesh.vf_begin(VertexHandle(vertex))->idx() +
                                    corner_index(mesh, *mesh.vf_begin(VertexHandle(vertex)), VertexHandle(vertex))];
    EXPECT_FALSE(in_constraints(m, 2 * c) || in_constraints(m, 2 * c + 1)) << "the planted vertex must be free";
    x[2 * c] += 1.7;
    x[2 * c + 1] += 0.6;
  }
};

TEST(RepairInjectivity, PlantedFoldIsRepairedAndTheConstraintsHold) {
  PlantedFold p;
  const Eigen::VectorXd a0 = areas(p.m, p.x);
  ASSERT_GE((a0.array() < 0).count(), 2) << "the test needs a fold to begin with";
  RepairStats st;
  const Eigen::VectorXd x = repair_injectivity(p.mesh, p.m.cut, p.m.cross, p.m.S, p.m.sc.C, p.m.sc.d, p.m.fixed, p.x, {}, &st);
  const Eigen::VectorXd a = areas(p.m, x);
  EXPECT_EQ((a.array() <= 1e-10).count(), 0) << "inverted or collapsed faces left";
  EXPECT_TRUE(st.accepted);
  EXPECT_EQ(st.unintended_before, int((a0.array() < -1e-10).count()));
  EXPECT_EQ(st.unintended_after, 0);
  EXPECT_EQ(st.bad_after, 0);
  EXPECT_GT(st.newton_iterations, 0);
  EXPECT_LT(residual(p.m, x), 1e-9);
  for (int i : p.m.fixed) EXPECT_EQ(x[i], p.x[i]) << "fixed variable " << i << " moved";
  EXPECT_TRUE(is_seamless(p.mesh, p.cf, as_parametrization(p.m, x), 1e-9));
  // Locally injective, not just unflipped: every vertex's (u,v) corner angles sum to 360° (no
  // cones in a constant field), so the fold did not become a ring that winds twice.
  const VertexWindings w = vertex_windings(p.mesh, as_parametrization(p.m, x).corner_uv, {}, {}, true);
  EXPECT_TRUE(w.branch.empty()) << w.branch.size() << " branch points, the first at vertex " << w.branch.front();
  EXPECT_EQ(w.unjudged, 0);
  // Local: vertices farther than the first region (2 target edge lengths around the bad faces,
  // which lie in the 1-ring of the planted vertex) do not move at all.
  const auto centre = p.mesh.point(VertexHandle(p.vertex));
  for (auto v : p.mesh.vertices()) {
    if ((p.mesh.point(v) - centre).norm() <= 3.5 / 12) continue;
    for (auto f : p.mesh.vf_range(v)) {
      const int c = p.m.cut.corner_copy[3 * f.idx() + corner_index(p.mesh, f, v)];
      EXPECT_EQ(x.segment<2>(2 * c), p.x.segment<2>(2 * c)) << "far vertex " << v.idx() << " moved";
    }
  }
}

TEST(RepairInjectivity, AFaceWithAReversedCrossStaysFlipped) {
  PlantedFold p;
  const Eigen::VectorXd a0 = areas(p.m, p.x);
  // Ask one of the folded faces of the 1-ring to flip, as a reversed projected cross does.
  int intended = -1;
  for (auto f : p.mesh.vf_range(VertexHandle(p.vertex)))
    if (a0[f.idx()] < 0) intended = f.idx();
  ASSERT_GE(intended, 0);
  p.m.cross.reversed[intended] = 1;
  p.m.cross.w1.row(intended) *= -1;
  RepairStats st;
  const Eigen::VectorXd x = repair_injectivity(p.mesh, p.m.cut, p.m.cross, p.m.S, p.m.sc.C, p.m.sc.d, p.m.fixed, p.x, {}, &st);
  const Eigen::VectorXd a = areas(p.m, x);
  EXPECT_LT(a[intended], -1e-10) << "the intended flip was undone";
  for (Eigen::Index f = 0; f < a.size(); ++f)
    if (f != intended) EXPECT_GT(a[f], 1e-10) << "face " << f;
  EXPECT_EQ(st.unintended_after, 0);
  EXPECT_LT(residual(p.m, x), 1e-9);
}

TEST(RepairInjectivity, AValidMapIsReturnedUnchanged) {
  PlantedFold p;
  RepairStats st;
  const Eigen::VectorXd x = repair_injectivity(p.mesh, p.m.cut, p.m.cross, p.m.S, p.m.sc.C, p.m.sc.d, p.m.fixed, p.m.x, {}, &st);
  EXPECT_EQ(x, p.m.x);
  EXPECT_FALSE(st.accepted);
  EXPECT_EQ(st.bad_before, 0);
  EXPECT_EQ(st.newton_iterations, 0);
}

TEST(RepairInjectivity, CylinderSeamStaysSeamlessWithIntegerTranslation) {
  // A fold planted on the seam of a cylinder: both copies of a seam vertex pushed alike, so the
  // planted map is still seamless; the repair must keep the seam's translation and rotation.
  const TriMesh mesh = make_cylinder(1.0, 2.0, 32, 8);
  const CrossField cf = field_from_directions(mesh, constant_directions(mesh, {0, 0, 1}));
  SolvedMap m = solve(mesh, cf, 0.25);
  ASSERT_FALSE(m.sc.chains.empty());
  const SeamChain& chain = m.sc.chains[0];
  int pick = -1;
  for (size_t k = 0; k < chain.copies.size() && pick < 0; ++k) {
    const auto [A, B] = chain.copies[k];
    const double z = mesh.point(VertexHandle(m.cut.copy_vertex[A]))[2];
    bool free = true;
    for (int i : {2 * A, 2 * A + 1, 2 * B, 2 * B + 1}) free = free && !std::count(m.fixed.begin(), m.fixed.end(), i);
    if (std::abs(z - 1.0) < 1e-9 && free) pick = int(k);
  }
  ASSERT_GE(pick, 0) << "no seam vertex at mid height";
  Eigen::VectorXd x0 = m.x;
  const auto [A, B] = chain.copies[pick];
  const Eigen::Vector2d delta(1.1, 0.9);
  x0.segment<2>(2 * A) += delta;
  x0.segment<2>(2 * B) += rotate_quarters(delta, chain.rotation);
  ASSERT_LT(residual(m, x0), 1e-9);
  ASSERT_GT((areas(m, x0).array() < 0).count(), 0) << "the test needs a fold";
  RepairStats st;
  const Eigen::VectorXd x = repair_injectivity(mesh, m.cut, m.cross, m.S, m.sc.C, m.sc.d, m.fixed, x0, {}, &st);
  EXPECT_EQ((areas(m, x).array() <= 1e-10).count(), 0);
  EXPECT_LT(residual(m, x), 1e-9);
  for (int i : m.fixed) EXPECT_EQ(x[i], x0[i]);
  std::vector<std::pair<int, Eigen::Vector2d>> before, after;
  EXPECT_TRUE(is_seamless(mesh, cf, as_parametrization(m, x0), 1e-9, &before));
  EXPECT_TRUE(is_seamless(mesh, cf, as_parametrization(m, x), 1e-9, &after));
  ASSERT_EQ(before.size(), after.size());
  for (size_t k = 0; k < before.size(); ++k) {
    EXPECT_EQ(before[k].first, after[k].first);
    EXPECT_LT((before[k].second - after[k].second).norm(), 1e-9) << "seam translation changed";
  }
}

//! The uv copy of a free vertex of the solved map (the test grids have no seams).
int free_copy(const TriMesh& mesh, const SolvedMap& m, int vertex) {
  const FaceHandle f = *mesh.cvf_begin(VertexHandle(vertex));
  const int c = m.cut.corner_copy[3 * f.idx() + corner_index(mesh, f, VertexHandle(vertex))];
  EXPECT_FALSE(in_constraints(m, 2 * c) || in_constraints(m, 2 * c + 1)) << "vertex " << vertex << " must be free";
  return c;
}

TEST(RepairInjectivity, AFoldNoMoveCanUndoDoesNotHoldBackAnother) {
  // A 16×16 grid, one grid unit per edge. Fold A: vertex (4,4) pushed across its 1-ring, as in
  // PlantedFold. Fold B, far away: vertex (12,12) put on the (u,v) of its neighbour (13,12) and
  // both pinned there, so the two faces on their edge are collapsed whatever the rest does.
  const TriMesh mesh = make_grid(16, 16, 1.0, 1.0);
  const CrossField cf = field_from_directions(mesh, constant_directions(mesh, {1, 0, 0}));
  SolvedMap m = solve(mesh, cf, 1.0 / 16);
  Eigen::VectorXd x0 = m.x;
  const int a = free_copy(mesh, m, 4 * 17 + 4), b = free_copy(mesh, m, 12 * 17 + 12), b2 = free_copy(mesh, m, 12 * 17 + 13);
  x0[2 * a] += 1.7;
  x0[2 * a + 1] += 0.6;
  x0.segment<2>(2 * b) = x0.segment<2>(2 * b2);
  for (int i : {2 * b, 2 * b + 1, 2 * b2, 2 * b2 + 1}) m.fixed.push_back(i);
  const Eigen::VectorXd a0 = areas(m, x0);
  ASSERT_GE((a0.array() < -1e-10).count(), 2) << "the test needs fold A";
  ASSERT_EQ((a0.array().abs() <= 1e-10).count(), 2) << "the test needs B's two collapsed faces";
  RepairOptions o;
  o.separate_parts = true;
  RepairStats st;
  const Eigen::VectorXd x = repair_injectivity(mesh, m.cut, m.cross, m.S, m.sc.C, m.sc.d, m.fixed, x0, o, &st);
  const Eigen::VectorXd a1 = areas(m, x);
  EXPECT_TRUE(st.accepted);
  EXPECT_GE(st.parts, 2) << "two folds far apart are independent parts";
  EXPECT_EQ(st.bad_after, 2) << "only B's collapsed faces are left";
  EXPECT_EQ(st.unintended_after, 0);
  EXPECT_EQ((a1.array() < -1e-10).count(), 0);
  EXPECT_EQ((a1.array().abs() <= 1e-10).count(), 2);
  EXPECT_LT(residual(m, x), 1e-9);
  for (int i : m.fixed) EXPECT_EQ(x[i], x0[i]);
}

TEST(RepairInjectivity, APartThatMakesANewBranchPointIsRejected) {
  // Tell the repair that the planted vertex is a cone of index +4 quarters, whose corners should
  // sum to 0°: the repaired 1-ring (360°, unflipped) is then a branch point its map did not have
  // (the folded ring had no winding to judge), with and without the rotation term, so the part is
  // rejected and the input comes back.
  PlantedFold p;
  RepairOptions o;
  o.reject_branch_points = true;
  o.vertex_quarters.assign(p.mesh.n_vertices(), 0);
  o.vertex_quarters[size_t(p.vertex)] = 4;
  RepairStats st;
  const Eigen::VectorXd x = repair_injectivity(p.mesh, p.m.cut, p.m.cross, p.m.S, p.m.sc.C, p.m.sc.d, p.m.fixed, p.x, o, &st);
  EXPECT_EQ(st.parts_branch_rejected, 1);
  EXPECT_EQ(st.parts_accepted, 0);
  EXPECT_FALSE(st.accepted);
  EXPECT_EQ(x, p.x);
  // The check is off unless asked for.
  o.reject_branch_points = false;
  repair_injectivity(p.mesh, p.m.cut, p.m.cross, p.m.S, p.m.sc.C, p.m.sc.d, p.m.fixed, p.x, o, &st);
  EXPECT_TRUE(st.accepted);
  o.reject_branch_points = true;
  // With the true indices (all 0) the same fold is repaired: the check rejects only branch points.
  o.vertex_quarters[size_t(p.vertex)] = 0;
  const Eigen::VectorXd y = repair_injectivity(p.mesh, p.m.cut, p.m.cross, p.m.S, p.m.sc.C, p.m.sc.d, p.m.fixed, p.x, o, &st);
  EXPECT_TRUE(st.accepted);
  EXPECT_EQ(st.parts_branch_rejected, 0);
  EXPECT_EQ(st.bad_after, 0);
  EXPECT_EQ((areas(p.m, y).array() <= 1e-10).count(), 0);
}

//! Vertices of a 24×24 grid (one grid unit per edge) at (i, j) with |i − ci|, |j − cj| <= 2, for
//! the planted patches of DeepInversions below.
std::vector<int> patch_vertices(int ci, int cj) {
  std::vector<int> v;
  for (int j = cj - 2; j <= cj + 2; ++j)
    for (int i = ci - 2; i <= ci + 2; ++i) v.push_back(j * 25 + i);
  return v;
}

TEST(RepairInjectivity, DeepInversionsAreUntangled) {
  // Four 5×5 patches, each mirrored about its centre line and blown up k times (u' = c − k (u − c)
  // along one axis, v' = c + k (v − c) along the other), so their inner faces are inverted at k² times their target area (as
  // the folds of coarse rounded maps are, 35–200×), the rims stretched as much. With ε from the
  // worst det and more Newton steps per ε (the converging schedule) every one is untangled.
  const TriMesh mesh = make_grid(24, 24, 1.0, 1.0);
  const CrossField cf = field_from_directions(mesh, constant_directions(mesh, {1, 0, 0}));
  SolvedMap m = solve(mesh, cf, 1.0 / 24);
  Eigen::VectorXd x0 = m.x;
  const struct { int ci, cj, axis; double k; } patches[] = {{6, 6, 0, 6}, {17, 6, 1, 8}, {6, 17, 0, 10}, {17, 17, 1, 12}};
  for (const auto& p : patches) {
    const Eigen::Vector2d centre = x0.segment<2>(2 * free_copy(mesh, m, p.cj * 25 + p.ci));
    for (int v : patch_vertices(p.ci, p.cj)) {
      const int c = free_copy(mesh, m, v);
      const int other = 1 - p.axis;
      x0[2 * c + p.axis] = centre[p.axis] - p.k * (x0[2 * c + p.axis] - centre[p.axis]);
      x0[2 * c + other] = centre[other] + p.k * (x0[2 * c + other] - centre[other]);
    }
  }
  const Eigen::VectorXd a0 = areas(m, x0);
  ASSERT_GE((a0.array() < -1e-10).count(), 4 * 32) << "the test needs the four inverted patches";
  ASSERT_LT(a0.minCoeff(), -100) << "inverted at more than 100 times the target area (twice the area is 1)";
  RepairOptions o;
  o.converging_schedule = true;
  RepairStats st;
  const Eigen::VectorXd x = repair_injectivity(mesh, m.cut, m.cross, m.S, m.sc.C, m.sc.d, m.fixed, x0, o, &st);
  EXPECT_TRUE(st.accepted);
  EXPECT_EQ(st.bad_after, 0);
  EXPECT_EQ(st.unintended_after, 0);
  EXPECT_EQ((areas(m, x).array() <= 1e-10).count(), 0);
  EXPECT_LT(residual(m, x), 1e-9);
  for (int i : m.fixed) EXPECT_EQ(x[i], x0[i]);
}

TEST(RepairInjectivity, NothingMovesUnderAZeroNewtonBudget) {
  PlantedFold p;
  RepairOptions o;
  o.max_total_newton_iterations = 0;
  RepairStats st;
  const Eigen::VectorXd x = repair_injectivity(p.mesh, p.m.cut, p.m.cross, p.m.S, p.m.sc.C, p.m.sc.d, p.m.fixed, p.x, o, &st);
  EXPECT_EQ(x, p.x) << "no improvement: the input comes back";
  EXPECT_FALSE(st.accepted);
  EXPECT_EQ(st.bad_after, st.bad_before);
}

}  // namespace
}  // namespace lq
