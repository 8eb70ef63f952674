// The MIQ field's angles are defined modulo quarter turns together with the period jumps:
// reduce_free_angles picks the representative in [-pi/4, pi/4) without changing the field.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "field_test_meshes.h"
#include "lq/field/miq_field.h"
#include "lq/field/period_jumps.h"
#include "lq/field/reference_frames.h"
#include "lq/field/transport_angle.h"
#include "lq/mesh/face_geometry.h"

namespace lq {
namespace {

struct SphereField {
  TriMesh mesh = test::make_icosphere(3);
  Eigen::VectorXd kappa;
  MiqFieldResult field;
  SphereField() {
    const Eigen::MatrixX3d n = face_normals(mesh);
    kappa = transport_angles(mesh, n, reference_directions(mesh, n));
    const int nf = static_cast<int>(mesh.n_faces());
    field = miq_field(mesh, kappa, Eigen::VectorXd::Ones(mesh.n_edges()), std::vector<char>(nf, 0),
                      Eigen::VectorXd::Zero(nf), MixedIntegerOptions{});
  }
};

// Wind every free angle by a random number of quarter turns (up to 300, as a solver drifting along
// a deep forest would) and compensate in the jumps: the same field, far-off representatives.
void wind(const TriMesh& mesh, std::vector<int>& turns, Eigen::VectorXd& theta, std::vector<int>& jump) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> k(-300, 300);
  for (size_t f = 0; f < turns.size(); ++f) {
    turns[f] = k(rng);
    theta[f] += M_PI / 2 * turns[f];
  }
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
    const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
    jump[e.idx()] -= turns[i] - turns[j];
  }
}

TEST(ReduceFreeAngles, SameFieldAndSameRepresentativeFromAnyWinding) {
  const SphereField s;
  const int nf = static_cast<int>(s.mesh.n_faces());
  const std::vector<char> all(nf, 1);
  Eigen::VectorXd theta = s.field.theta;
  std::vector<int> jump = s.field.period_jump;
  std::vector<int> turns(nf);
  wind(s.mesh, turns, theta, jump);
  int largest = 0;
  for (int p : jump) largest = std::max(largest, std::abs(p));
  ASSERT_GT(largest, kMaxStoredPeriodJump);  // the wound jumps do not fit a stage file

  Eigen::VectorXd reduced = s.field.theta;
  std::vector<int> reduced_jump = s.field.period_jump;
  reduce_free_angles(s.mesh, all, reduced, reduced_jump);
  reduce_free_angles(s.mesh, all, theta, jump);
  for (int f = 0; f < nf; ++f) {
    EXPECT_GE(theta[f], -M_PI / 4 - 1e-12);
    EXPECT_LT(theta[f], M_PI / 4 + 1e-12);
    EXPECT_NEAR(theta[f], reduced[f], 1e-9) << f;
  }
  EXPECT_EQ(jump, reduced_jump);
  const Eigen::VectorXd before = field_deviation(s.mesh, s.field.theta, s.kappa, s.field.period_jump);
  const Eigen::VectorXd after = field_deviation(s.mesh, theta, s.kappa, jump);
  EXPECT_LT((before - after).cwiseAbs().maxCoeff(), 1e-9);  // the field itself did not move
  for (int p : jump) EXPECT_LE(std::abs(p), 3);
}

TEST(ReduceFreeAngles, LeavesFacesThatMayNotMove) {
  const SphereField s;
  const int nf = static_cast<int>(s.mesh.n_faces());
  std::vector<char> movable(nf, 1);
  movable[0] = 0;
  Eigen::VectorXd theta = s.field.theta;
  std::vector<int> jump = s.field.period_jump;
  theta[0] += 7 * M_PI / 2;  // a prescribed angle far from the canonical range stays as given
  for (auto fh : s.mesh.fh_range(FaceHandle(0))) {
    const auto e = s.mesh.edge_handle(fh);
    jump[e.idx()] += s.mesh.face_handle(s.mesh.halfedge_handle(e, 0)).idx() == 0 ? -7 : 7;
  }
  const Eigen::VectorXd before = field_deviation(s.mesh, theta, s.kappa, jump);
  reduce_free_angles(s.mesh, movable, theta, jump);
  EXPECT_EQ(theta[0], s.field.theta[0] + 7 * M_PI / 2);
  EXPECT_LT((field_deviation(s.mesh, theta, s.kappa, jump) - before).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace lq
