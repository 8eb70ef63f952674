#include "lq/field/miq_field.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <Eigen/SparseCore>

#include "lq/field/period_jumps.h"

namespace lq {

namespace {

// E = sum_e w (a^T x + c)^2 = 1/2 x^T H x - g^T x + const with H = 2 sum w a a^T, g = -2 sum w c a,
// over the unknowns x (free angles theta_var, free jumps jump_var; the others are constants).
void field_energy(const TriMesh& mesh, const Eigen::VectorXd& kappa, const Eigen::VectorXd& weights,
                  const std::vector<int>& theta_var, const std::vector<int>& jump_var,
                  const Eigen::VectorXd& theta0, const std::vector<int>& period_jump, int n,
                  std::vector<Eigen::Triplet<double>>& trip, Eigen::VectorXd& g) {
  const double quarter = M_PI / 2;
  trip.reserve(9 * mesh.n_edges());
  g = Eigen::VectorXd::Zero(n);
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
    const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
    const double w = weights[e.idx()];
    int idx[3];
    double a[3];
    int k = 0;
    double c = kappa[e.idx()];
    if (theta_var[i] >= 0) { idx[k] = theta_var[i]; a[k++] = 1.0; } else { c += theta0[i]; }
    if (theta_var[j] >= 0) { idx[k] = theta_var[j]; a[k++] = -1.0; } else { c -= theta0[j]; }
    if (jump_var[e.idx()] >= 0) { idx[k] = jump_var[e.idx()]; a[k++] = quarter; }
    else { c += quarter * period_jump[e.idx()]; }
    for (int r = 0; r < k; ++r) {
      g[idx[r]] -= 2.0 * w * c * a[r];
      for (int s = 0; s < k; ++s) trip.emplace_back(idx[r], idx[s], 2.0 * w * a[r] * a[s]);
    }
  }
}

// The relaxed optimum (jumps continuous) in closed form: every free jump can zero its edge's
// term, so the minimum takes every tree edge's term to zero too, i.e. the angles are the fixed
// faces' transported along the dual spanning forest (p = 0 on its edges), and each free jump is
// the one its two angles imply. Only the terms between two fixed faces are left, constants.
Eigen::VectorXd relaxed_by_transport(const TriMesh& mesh, const Eigen::VectorXd& kappa,
                                     const DualSpanningForest& forest, const std::vector<char>& fixed,
                                     const Eigen::VectorXd& theta0, const std::vector<int>& theta_var,
                                     const std::vector<int>& jump_var, int n) {
  const int nf = static_cast<int>(mesh.n_faces());
  Eigen::VectorXd theta = theta0;
  std::vector<char> reached(nf, 0);
  std::vector<int> stack;
  for (int f = 0; f < nf; ++f)
    if (fixed[f]) {
      reached[f] = 1;
      stack.push_back(f);
    }
  while (!stack.empty()) {
    const FaceHandle f = mesh.face_handle(stack.back());
    stack.pop_back();
    for (auto h : mesh.fh_range(f)) {
      const EdgeHandle e = mesh.edge_handle(h);
      const FaceHandle g = mesh.opposite_face_handle(h);
      if (!forest.tree_edge[e.idx()] || !g.is_valid() || reached[g.idx()]) continue;
      // The term theta_i + kappa - theta_j, i the face of halfedge 0, vanishes.
      const bool f_is_i = mesh.face_handle(mesh.halfedge_handle(e, 0)) == f;
      theta[g.idx()] = f_is_i ? theta[f.idx()] + kappa[e.idx()] : theta[f.idx()] - kappa[e.idx()];
      reached[g.idx()] = 1;
      stack.push_back(g.idx());
    }
  }
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int f = 0; f < nf; ++f)
    if (theta_var[f] >= 0) x[theta_var[f]] = theta[f];
  for (auto e : mesh.edges()) {
    if (jump_var[e.idx()] < 0) continue;
    const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
    const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
    x[jump_var[e.idx()]] = (theta[j] - theta[i] - kappa[e.idx()]) / (M_PI / 2);
  }
  return x;
}

}  // namespace

void reduce_free_angles(const TriMesh& mesh, const std::vector<char>& movable,
                        Eigen::VectorXd& theta, std::vector<int>& period_jump) {
  const double quarter = M_PI / 2;
  std::vector<int> turns(mesh.n_faces(), 0);
  for (int f = 0; f < static_cast<int>(mesh.n_faces()); ++f) {
    if (!movable[f]) continue;
    turns[f] = static_cast<int>(std::floor((theta[f] + quarter / 2) / quarter));
    theta[f] -= quarter * turns[f];
  }
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
    const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
    period_jump[e.idx()] += turns[i] - turns[j];
  }
}

MiqFieldResult miq_field(const TriMesh& mesh, const Eigen::VectorXd& kappa,
                         const Eigen::VectorXd& weights, const std::vector<char>& constrained,
                         const Eigen::VectorXd& theta_fixed, const MixedIntegerOptions& options,
                         const Progress& progress) {
  const int nf = static_cast<int>(mesh.n_faces());
  const double quarter = M_PI / 2;
  const DualSpanningForest forest = dual_spanning_forest(mesh, constrained);
  MiqFieldResult out;
  out.anchor_faces = static_cast<int>(forest.anchor_faces.size());
  std::vector<char> fixed(constrained.begin(), constrained.end());
  Eigen::VectorXd theta0 = theta_fixed;
  for (int f : forest.anchor_faces) {
    fixed[f] = 1;
    theta0[f] = 0.0;
  }
  // Unknowns: free thetas first, then the integer jumps.
  std::vector<int> theta_var(nf, -1), jump_var(mesh.n_edges(), -1);
  int n = 0;
  for (int f = 0; f < nf; ++f)
    if (!fixed[f]) theta_var[f] = n++;
  out.period_jump.assign(mesh.n_edges(), 0);
  std::vector<int> integers;
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
    const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
    if (fixed[i] && fixed[j]) {
      out.period_jump[e.idx()] =
          static_cast<int>(std::lround((theta0[j] - theta0[i] - kappa[e.idx()]) / quarter));
      ++out.fixed_jumps;
    } else if (forest.tree_edge[e.idx()]) {
      ++out.tree_jumps;
    } else {
      jump_var[e.idx()] = n;
      integers.push_back(n++);
    }
  }
  out.integer_variables = static_cast<int>(integers.size());

  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd g;
  field_energy(mesh, kappa, weights, theta_var, jump_var, theta0, out.period_jump, n, trip, g);
  out.theta = theta0;
  if (n > 0) {
    MixedIntegerProblem problem;
    problem.H.resize(n, n);
    problem.H.setFromTriplets(trip.begin(), trip.end());
    problem.g = g;
    problem.C.resize(0, n);
    problem.d.resize(0);
    problem.integer_variables = integers;
    problem.relaxed = relaxed_by_transport(mesh, kappa, forest, fixed, theta0, theta_var, jump_var, n);
    out.solver = solve_mixed_integer(problem, options, progress);
    const Eigen::VectorXd& x = out.solver.x;
    for (int f = 0; f < nf; ++f)
      if (theta_var[f] >= 0) out.theta[f] = x[theta_var[f]];
    for (auto e : mesh.edges())
      if (jump_var[e.idx()] >= 0)
        out.period_jump[e.idx()] = static_cast<int>(std::lround(x[jump_var[e.idx()]]));
    int largest = 0;
    for (int p : out.period_jump) largest = std::max(largest, std::abs(p));
    if (largest > kMaxStoredPeriodJump) {
      std::vector<char> movable(nf, 0);
      for (int f = 0; f < nf; ++f) movable[f] = theta_var[f] >= 0;
      reduce_free_angles(mesh, movable, out.theta, out.period_jump);
      out.angles_reduced = true;
    }
  }
  return out;
}

}  // namespace lq
