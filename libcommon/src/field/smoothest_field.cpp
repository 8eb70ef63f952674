#include "lq/field/smoothest_field.h"

#include <cmath>
#include <complex>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "lq/util/errors.h"

namespace lq {
namespace {
using Complex = std::complex<double>;
using SparseC = Eigen::SparseMatrix<Complex>;
// The Hermitian system is factorized as is (half the size and a quarter of the fill of its real
// 2n form) by Eigen's simplicial LDL^T with AMD ordering. CHOLMOD's complex path, through Eigen's
// wrapper, rejected positive definite matrices in our tests (a jiggled flat disk with cotan
// weights), and CHOLMOD on the real form factorized more slowly.
using Factor = Eigen::SimplicialLDLT<SparseC, Eigen::Lower, Eigen::AMDOrdering<int>>;

// The quadratic energy over the free faces' unknowns u (var[f] >= 0): the lower triangle of H,
// the right-hand side the constrained faces' values (fixed) contribute, and the sum of the
// diagonal weights (the scale of the regularizing shift).
struct HermitianSystem {
  std::vector<Eigen::Triplet<Complex>> trip;
  Eigen::VectorXcd rhs;
  double diag_sum = 0;
};

HermitianSystem hermitian_system(const TriMesh& mesh, const Eigen::VectorXd& kappa,
                                 const Eigen::VectorXd& weights, const std::vector<int>& var,
                                 const Eigen::VectorXcd& fixed, int n) {
  HermitianSystem sys;
  sys.trip.reserve(4 * mesh.n_edges());
  sys.rhs = Eigen::VectorXcd::Zero(n);
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
    const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
    const double w = weights[e.idx()];
    // Residual r = a_j u_j + a_i u_i with a_j = 1, a_i = -e^{4 i kappa}; E += w |r|^2, so
    // H_kl += w conj(a_k) a_l and the fixed part moves to the right-hand side.
    const int idx[2] = {i, j};
    const Complex a[2] = {-std::polar(1.0, 4.0 * kappa[e.idx()]), Complex(1.0)};
    for (int k = 0; k < 2; ++k) {
      const int vk = var[idx[k]];
      if (vk < 0) continue;
      for (int l = 0; l < 2; ++l) {
        const Complex h = w * std::conj(a[k]) * a[l];
        const int vl = var[idx[l]];
        if (vl >= 0) {
          if (vl <= vk) sys.trip.emplace_back(vk, vl, h);  // lower triangle only
        } else {
          sys.rhs[vk] -= h * fixed[idx[l]];
        }
      }
      sys.diag_sum += w;
    }
  }
  return sys;
}

// Inverse iteration for the eigenvector of the smallest eigenvalue of H u = λ M u (M = mass, a
// diagonal), u normalized in the M-norm.
Eigen::VectorXcd smallest_eigenvector(const Factor& factor, const SparseC& H,
                                      const Eigen::VectorXd& mass, const Progress& progress,
                                      int& iterations, double& eigenvalue) {
  const Eigen::Index n = mass.size();
  Eigen::VectorXcd u(n);
  // Deterministic, non-symmetric start so that no eigenvector is missed by symmetry.
  for (int k = 0; k < n; ++k) u[k] = Complex(std::cos(0.7 * k + 0.3), std::sin(1.3 * k + 0.1));
  auto mnorm = [&](const Eigen::VectorXcd& x) {
    return std::sqrt((x.cwiseAbs2().array() * mass.array()).sum());
  };
  u /= mnorm(u);
  double previous = -1;
  for (iterations = 1; iterations <= 20; ++iterations) {
    Eigen::VectorXcd y = factor.solve((mass.array() * u.array()).matrix());
    u = y / mnorm(y);
    // Rayleigh quotient of the shifted operator; converged once it stops moving. It converges
    // like the square of the eigenvector error, so 1e-8 is plenty; where the smallest
    // eigenvalues nearly coincide (a sphere) the vector keeps drifting within a set of fields
    // of almost equal energy, and the iteration cap stops it.
    const double rq = std::real(u.dot(H.selfadjointView<Eigen::Lower>() * u));
    eigenvalue = rq;
    if (previous >= 0 && std::abs(rq - previous) <= 1e-8 * std::max(rq, 1e-300)) break;
    previous = rq;
    if (iterations % 5 == 0) report(progress, 0.5 + 0.02 * iterations, "field: solve");
  }
  return u;
}

// Σ_e w |u_j - e^{4 i kappa} u_i|² over the interior edges (free faces from u, the others fixed).
double field_energy(const TriMesh& mesh, const Eigen::VectorXd& kappa,
                    const Eigen::VectorXd& weights, const std::vector<int>& var,
                    const Eigen::VectorXcd& u, const Eigen::VectorXcd& fixed) {
  double energy = 0;
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const int i = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
    const int j = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
    const Complex ui = var[i] >= 0 ? u[var[i]] : fixed[i], uj = var[j] >= 0 ? u[var[j]] : fixed[j];
    energy += weights[e.idx()] * std::norm(uj - std::polar(1.0, 4.0 * kappa[e.idx()]) * ui);
  }
  return energy;
}

}  // namespace

Eigen::VectorXd smoothest_field(const TriMesh& mesh, const Eigen::VectorXd& kappa,
                                const Eigen::VectorXd& weights, const Eigen::VectorXd& areas,
                                const std::vector<char>& constrained,
                                const Eigen::VectorXd& theta_fixed, const Progress& progress,
                                SmoothestFieldInfo* info) {
  const int nf = static_cast<int>(mesh.n_faces());
  // Free faces get consecutive unknowns; constrained ones contribute to the right-hand side.
  std::vector<int> var(nf, -1);
  int n = 0;
  for (int f = 0; f < nf; ++f)
    if (!constrained[f]) var[f] = n++;
  Eigen::VectorXd theta = theta_fixed;
  if (n == 0) return theta;
  const double total_area = areas.sum() > 0 ? areas.sum() : 1.0;

  Eigen::VectorXcd fixed(nf);
  for (int f = 0; f < nf; ++f)
    fixed[f] = constrained[f] ? std::polar(1.0, 4.0 * theta_fixed[f]) : Complex(0);
  HermitianSystem sys = hermitian_system(mesh, kappa, weights, var, fixed, n);
  Eigen::VectorXd mass(n);
  for (int f = 0; f < nf; ++f)
    if (var[f] >= 0) mass[var[f]] = areas[f] / total_area;
  const bool has_constraints = n < nf;
  // A tiny mass shift keeps the factorization definite when E has a null space (e.g. a flat disk
  // without constraints, where every parallel field has zero energy); it does not move the
  // eigenvectors and barely perturbs the linear solve.
  const double shift = 1e-9 * sys.diag_sum / std::max(1e-300, mass.sum());
  for (int k = 0; k < n; ++k) sys.trip.emplace_back(k, k, Complex(shift * mass[k]));
  SparseC H(n, n);
  H.setFromTriplets(sys.trip.begin(), sys.trip.end());
  report(progress, 0.2, "field: factorization");
  Factor factor;
  factor.compute(H);
  if (factor.info() != Eigen::Success) throw SolverError("smoothest field: factorization failed");
  report(progress, 0.5, "field: solve");

  Eigen::VectorXcd u(n);
  int iterations = 0;
  double eigenvalue = 0;
  if (has_constraints)
    u = factor.solve(sys.rhs);
  else
    u = smallest_eigenvector(factor, H, mass, progress, iterations, eigenvalue);
  if (!u.allFinite()) throw SolverError("smoothest field: solve produced non-finite values");
  for (int f = 0; f < nf; ++f)
    if (var[f] >= 0) theta[f] = std::arg(u[var[f]]) / 4.0;
  if (info) {
    info->iterations = iterations;
    info->eigenvalue = eigenvalue;
    info->energy = field_energy(mesh, kappa, weights, var, u, fixed);
  }
  report(progress, 1.0, "field: solve");
  return theta;
}

}  // namespace lq
