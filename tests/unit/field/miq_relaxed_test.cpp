// lq-field's MIQ hands the solver its relaxed optimum in closed form (the fixed angles transported
// along the dual spanning forest): the solver must take it, and the field must be the known one.
#include <cmath>

#include <gtest/gtest.h>

#include "field_test_meshes.h"
#include "lq/field/gaussian_curvature.h"
#include "lq/field/miq_field.h"
#include "lq/field/period_jumps.h"
#include "lq/field/reference_frames.h"
#include "lq/field/singularity_index.h"
#include "lq/field/transport_angle.h"
#include "lq/mesh/face_geometry.h"

namespace lq {
namespace {

struct FieldFrames {
  Eigen::MatrixX3d normals;
  Eigen::MatrixX3d reference;
  Eigen::VectorXd kappa;
  explicit FieldFrames(const TriMesh& mesh)
      : normals(face_normals(mesh)), reference(reference_directions(mesh, normals)),
        kappa(transport_angles(mesh, normals, reference)) {}
};

MiqFieldResult solve(const TriMesh& mesh, const FieldFrames& s, const std::vector<char>& constrained,
                     const Eigen::VectorXd& theta, FinalSolve final_solve = FinalSolve::Cheaper) {
  MixedIntegerOptions o;
  o.final_solve = final_solve;
  return miq_field(mesh, s.kappa, Eigen::VectorXd::Ones(mesh.n_edges()), constrained, theta, o);
}

TEST(MiqRelaxed, PlaneFieldIsConstant) {
  const TriMesh mesh = test::make_grid(12, 9);
  const FieldFrames s(mesh);
  const int nf = static_cast<int>(mesh.n_faces());
  const MiqFieldResult r = solve(mesh, s, std::vector<char>(nf, 0), Eigen::VectorXd::Zero(nf));
  EXPECT_TRUE(r.solver.relaxed_given);
  // Parallel transport in a plane is the identity: every cross is the anchor's, E_smooth = 0, and
  // the rounded solution is as good as the relaxed one (the solver's energies omit E's constant).
  const Eigen::VectorXd gamma = field_deviation(mesh, r.theta, s.kappa, r.period_jump);
  EXPECT_LT(gamma.lpNorm<Eigen::Infinity>(), 1e-10);
  EXPECT_NEAR(r.solver.energy, r.solver.relaxed_energy, 1e-10 * (1 + std::abs(r.solver.relaxed_energy)));
}

TEST(MiqRelaxed, ConstrainedDiskTakesTheTransportedAngles) {
  const TriMesh mesh = test::make_grid(10, 10);
  const FieldFrames s(mesh);
  const int nf = static_cast<int>(mesh.n_faces());
  std::vector<char> constrained(nf, 0);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(nf);
  for (auto f : mesh.faces())
    for (auto h : mesh.fh_range(f))
      if (mesh.is_boundary(mesh.edge_handle(h))) {
        constrained[f.idx()] = 1;
        theta[f.idx()] = 0.1 * std::sin(3.0 * f.idx());  // not parallel: the interior must bend
      }
  const MiqFieldResult r = solve(mesh, s, constrained, theta);
  EXPECT_TRUE(r.solver.relaxed_given);
  EXPECT_GT(field_deviation(mesh, r.theta, s.kappa, r.period_jump).squaredNorm(), 1e-6);
  for (int f = 0; f < nf; ++f)
    if (constrained[f]) EXPECT_EQ(r.theta[f], theta[f]);
}

TEST(MiqRelaxed, SphereIndexSumIsTwoAndTheFinalSolveReuseMatches) {
  const TriMesh mesh = test::make_icosphere(3);
  const FieldFrames s(mesh);
  const int nf = static_cast<int>(mesh.n_faces());
  const std::vector<char> none(nf, 0);
  const MiqFieldResult reuse = solve(mesh, s, none, Eigen::VectorXd::Zero(nf), FinalSolve::Reuse);
  const MiqFieldResult fresh = solve(mesh, s, none, Eigen::VectorXd::Zero(nf), FinalSolve::Refactorize);
  EXPECT_TRUE(reuse.solver.relaxed_given);
  EXPECT_TRUE(reuse.solver.final_solve_reused);
  EXPECT_FALSE(fresh.solver.final_solve_reused);
  EXPECT_EQ(reuse.solver.full_solves + 1, fresh.solver.full_solves);
  EXPECT_EQ(reuse.period_jump, fresh.period_jump);
  EXPECT_LT((reuse.theta - fresh.theta).lpNorm<Eigen::Infinity>(), 1e-10);
  const VertexIndices idx = vertex_indices(mesh, s.normals, s.reference, reuse.theta, s.kappa,
                                           reuse.period_jump, gaussian_curvature(mesh, s.normals));
  int sum = 0;
  for (int q : idx.quarters) sum += q;
  EXPECT_EQ(sum, 8);  // index sum chi = 2, in quarters
}

}  // namespace
}  // namespace lq
