// Tests of lq/field/smoothest_field.h on a strip one square wide, whose faces form a chain (each
// triangle has one neighbour across the square's diagonal and at most one across a vertical
// side): there the smoothest field has closed-form answers.
//  - Without constraints the dual graph is a tree, so every transport can be followed exactly:
//    the energy and the eigenvalue are 0 and theta_j = theta_i + kappa_e (mod pi/2) on every edge.
//  - With the two end faces fixed and kappa = 0, uniform weights and equal areas, the free u are
//    the discrete harmonic (linear) interpolation of the two fixed u along the chain.
#include "lq/field/smoothest_field.h"

#include <cmath>
#include <complex>
#include <vector>

#include <gtest/gtest.h>

#include "lq/mesh/face_geometry.h"
#include "test_meshes.h"

namespace lq {
namespace {

// The faces of a chain-shaped mesh in chain order, from one end to the other.
std::vector<int> chain_order(const TriMesh& mesh) {
  std::vector<std::vector<int>> next(mesh.n_faces());
  for (const auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
    const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
    next[i].push_back(j);
    next[j].push_back(i);
  }
  int start = -1;
  for (size_t f = 0; f < next.size(); ++f) {
    EXPECT_LE(next[f].size(), 2u) << "not a chain at face " << f;
    if (next[f].size() == 1) start = int(f);
  }
  std::vector<int> order{start};
  for (int previous = -1, f = start; order.size() < mesh.n_faces();) {
    const int g = next[f][0] != previous ? next[f][0] : next[f][1];
    previous = f;
    f = g;
    order.push_back(f);
  }
  return order;
}

// The difference of two cross angles modulo a quarter turn, in (-pi/4, pi/4].
double quarter_turn_difference(double a, double b) { return std::remainder(a - b, M_PI / 2); }

TEST(SmoothestField, WithoutConstraintsATreeFollowsEveryTransportExactly) {
  const TriMesh mesh = test::make_grid(10, 1, 10.0, 1.0);
  Eigen::VectorXd kappa = Eigen::VectorXd::Zero(mesh.n_edges());
  for (const auto e : mesh.edges())
    if (!mesh.is_boundary(e)) kappa[e.idx()] = 0.9 * std::sin(1.7 * e.idx() + 0.4);  // arbitrary
  const Eigen::VectorXd weights = Eigen::VectorXd::Ones(mesh.n_edges());
  const std::vector<char> none(mesh.n_faces(), 0);
  SmoothestFieldInfo info;
  const Eigen::VectorXd theta = smoothest_field(mesh, kappa, weights, face_areas(mesh), none,
                                                Eigen::VectorXd::Zero(mesh.n_faces()), {}, &info);
  ASSERT_EQ(theta.size(), Eigen::Index(mesh.n_faces()));
  int edges = 0;
  for (const auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    ++edges;
    const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
    const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
    EXPECT_NEAR(quarter_turn_difference(theta[j], theta[i] + kappa[e.idx()]), 0.0, 1e-6) << "edge " << e.idx();
  }
  EXPECT_EQ(edges, int(mesh.n_faces()) - 1) << "the strip's faces form a chain";
  EXPECT_NEAR(info.energy, 0.0, 1e-9);
  EXPECT_NEAR(info.eigenvalue, 0.0, 1e-6);
  EXPECT_GE(info.iterations, 1) << "the unconstrained case is an eigenproblem";
}

TEST(SmoothestField, WithTheEndsFixedTheFreeFacesInterpolateLinearly) {
  const TriMesh mesh = test::make_grid(8, 1, 8.0, 1.0);
  const std::vector<int> order = chain_order(mesh);
  const int n = int(order.size());
  ASSERT_EQ(n, 16);
  const double theta_a = 0.1, theta_b = 0.3;
  std::vector<char> constrained(n, 0);
  Eigen::VectorXd fixed = Eigen::VectorXd::Zero(n);
  constrained[order.front()] = constrained[order.back()] = 1;
  fixed[order.front()] = theta_a;
  fixed[order.back()] = theta_b;
  SmoothestFieldInfo info;
  const Eigen::VectorXd theta =
      smoothest_field(mesh, Eigen::VectorXd::Zero(mesh.n_edges()), Eigen::VectorXd::Ones(mesh.n_edges()),
                      face_areas(mesh), constrained, fixed, {}, &info);
  const std::complex<double> ua = std::polar(1.0, 4 * theta_a), ub = std::polar(1.0, 4 * theta_b);
  for (int k = 0; k < n; ++k) {
    const std::complex<double> u = ua + (double(k) / (n - 1)) * (ub - ua);
    EXPECT_NEAR(theta[order[k]], std::arg(u) / 4, 1e-7) << "face " << k << " of the chain";
  }
  EXPECT_EQ(theta[order.front()], theta_a) << "constrained faces are returned unchanged";
  EXPECT_EQ(theta[order.back()], theta_b);
  // n - 1 equal steps of (ub - ua) / (n - 1).
  EXPECT_NEAR(info.energy, std::norm(ub - ua) / (n - 1), 1e-8);
  EXPECT_EQ(info.iterations, 0) << "one linear solve";
}

TEST(SmoothestField, EveryFaceConstrainedReturnsTheFixedAngles) {
  const TriMesh mesh = test::make_grid(3, 2);
  const std::vector<char> all(mesh.n_faces(), 1);
  Eigen::VectorXd fixed(mesh.n_faces());
  for (Eigen::Index f = 0; f < fixed.size(); ++f) fixed[f] = 0.05 * double(f);
  const Eigen::VectorXd theta = smoothest_field(mesh, Eigen::VectorXd::Zero(mesh.n_edges()),
                                                Eigen::VectorXd::Ones(mesh.n_edges()), face_areas(mesh), all, fixed);
  EXPECT_EQ(theta, fixed);
}

}  // namespace
}  // namespace lq
