#include "lq/param/untangling_energy.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace lq {
namespace {

//! ∂det/∂j for j = (J00, J01, J10, J11), det = J00 J11 − J01 J10.
Eigen::Vector4d det_gradient(const Eigen::Vector4d& j) { return {j[3], -j[2], -j[1], j[0]}; }

//! ∂²det/∂j² (constant).
Eigen::Matrix4d det_hessian() {
  Eigen::Matrix4d H = Eigen::Matrix4d::Zero();
  H(0, 3) = H(3, 0) = 1;
  H(1, 2) = H(2, 1) = -1;
  return H;
}

struct Parts {
  double D, chi, dchi, ddchi, N;
  Eigen::Vector4d gD, gN;
};

Parts parts(const Eigen::Vector4d& j, double lambda, double epsilon) {
  Parts p;
  p.D = j[0] * j[3] - j[1] * j[2];
  const double r = std::sqrt(epsilon * epsilon + p.D * p.D);
  p.chi = untangling_chi(p.D, epsilon);
  p.dchi = 0.5 * (1 + p.D / r);
  p.ddchi = 0.5 * epsilon * epsilon / (r * r * r);
  p.N = 0.5 * (1 - lambda) * j.squaredNorm() + 0.5 * lambda * (p.D * p.D + 1);
  p.gD = det_gradient(j);
  p.gN = (1 - lambda) * j + lambda * p.D * p.gD;
  return p;
}

}  // namespace

double untangling_chi(double D, double epsilon) {
  // For D < 0 the sum D + sqrt(ε² + D²) cancels; ε² / (sqrt(ε² + D²) − D) is the same value
  // without the cancellation.
  const double r = std::sqrt(epsilon * epsilon + D * D);
  return D >= 0 ? 0.5 * (D + r) : 0.5 * epsilon * epsilon / (r - D);
}

double untangling_energy(const Eigen::Vector4d& j, double lambda, double epsilon) {
  const double D = j[0] * j[3] - j[1] * j[2];
  const double N = 0.5 * (1 - lambda) * j.squaredNorm() + 0.5 * lambda * (D * D + 1);
  return N / untangling_chi(D, epsilon);
}

Eigen::Matrix4d untangling_energy_exact_hessian(const Eigen::Vector4d& j, double lambda, double epsilon) {
  const Parts p = parts(j, lambda, epsilon);
  const Eigen::Matrix4d HD = det_hessian();
  const Eigen::Matrix4d HN = (1 - lambda) * Eigen::Matrix4d::Identity() + lambda * (p.gD * p.gD.transpose() + p.D * HD);
  const double c = p.chi;
  // f = N / χ(D): product and chain rules.
  return HN / c - (p.gN * p.gD.transpose() + p.gD * p.gN.transpose()) * (p.dchi / (c * c)) -
         (p.ddchi * p.gD * p.gD.transpose() + p.dchi * HD) * (p.N / (c * c)) +
         p.gD * p.gD.transpose() * (2 * p.N * p.dchi * p.dchi / (c * c * c));
}

namespace {

//! The projected Hessian in closed form. With J = conformal (a, b) + anti-conformal (c, d) parts,
//! j = M z for z = (a, b, c, d) and MᵀM = 2 Id, and f depends on z only through α = a² + b² and
//! β = c² + d² (tr JᵀJ / 2 = α + β, det J = α − β). The Hessian of such an F(α, β) has the
//! eigenvector p⊥ = (−b, a, 0, 0) with eigenvalue 2 F_α, q⊥ = (0, 0, −d, c) with 2 F_β, and a 2×2
//! block on (p̂, 0), (0, q̂): clamping its eigenvalues costs a 2×2 solve instead of a 4×4 one.
Eigen::Matrix4d projected_hessian(const Eigen::Vector4d& j, double lambda, double epsilon) {
  const double a = 0.5 * (j[0] + j[3]), b = 0.5 * (j[2] - j[1]), c = 0.5 * (j[0] - j[3]), d = 0.5 * (j[2] + j[1]);
  const double alpha = a * a + b * b, beta = c * c + d * d, D = alpha - beta;
  const double r = std::sqrt(epsilon * epsilon + D * D);
  const double chi = untangling_chi(D, epsilon), dchi = 0.5 * (1 + D / r), ddchi = 0.5 * epsilon * epsilon / (r * r * r);
  const double N = (1 - lambda) * (alpha + beta) + 0.5 * lambda * (D * D + 1);
  const double Na = (1 - lambda) + lambda * D, Nb = (1 - lambda) - lambda * D;
  const double c2 = chi * chi, c3 = c2 * chi;
  const double Fa = Na / chi - N * dchi / c2, Fb = Nb / chi + N * dchi / c2;
  // F_uv = N_uv/χ − (N_u D_v + N_v D_u) χ'/χ² − N χ'' D_u D_v/χ² + 2 N χ'² D_u D_v/χ³, D_α = 1, D_β = −1.
  const double common = -N * ddchi / c2 + 2 * N * dchi * dchi / c3;
  const double Faa = lambda / chi - 2 * Na * dchi / c2 + common;
  const double Fbb = lambda / chi + 2 * Nb * dchi / c2 + common;
  const double Fab = -lambda / chi - (Nb - Na) * dchi / c2 - common;
  const double np = std::sqrt(alpha), nq = std::sqrt(beta);
  const Eigen::Vector2d ph = np > 0 ? Eigen::Vector2d(a / np, b / np) : Eigen::Vector2d(1, 0);
  const Eigen::Vector2d qh = nq > 0 ? Eigen::Vector2d(c / nq, d / nq) : Eigen::Vector2d(1, 0);
  // Eigenvectors in z, then j = M z / sqrt 2 keeps them orthonormal; H_j = M H_z Mᵀ / 4.
  Eigen::Vector4d e_p(ph[0], ph[1], 0, 0), e_q(0, 0, qh[0], qh[1]);
  Eigen::Vector4d e_pp(-ph[1], ph[0], 0, 0), e_qp(0, 0, -qh[1], qh[0]);
  Eigen::Matrix2d B;
  B << 2 * Fa + 4 * Faa * alpha, 4 * Fab * np * nq, 4 * Fab * np * nq, 2 * Fb + 4 * Fbb * beta;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(B, Eigen::ComputeEigenvectors);
  Eigen::Matrix4d Hz = std::max(2 * Fa, 0.0) * e_pp * e_pp.transpose() + std::max(2 * Fb, 0.0) * e_qp * e_qp.transpose();
  for (int k = 0; k < 2; ++k) {
    const double ev = eig.eigenvalues()[k];
    if (ev <= 0) continue;
    const Eigen::Vector4d e = eig.eigenvectors()(0, k) * e_p + eig.eigenvectors()(1, k) * e_q;
    Hz += ev * e * e.transpose();
  }
  Eigen::Matrix4d M;
  M << 1, 0, 1, 0,  //
      0, -1, 0, 1,  //
      0, 1, 0, 1,   //
      1, 0, -1, 0;
  return 0.25 * M * Hz * M.transpose();
}

}  // namespace

double untangling_energy(const Eigen::Vector4d& j, double lambda, double epsilon,
                         Eigen::Vector4d& gradient, Eigen::Matrix4d& hessian) {
  const Parts p = parts(j, lambda, epsilon);
  gradient = p.gN / p.chi - p.gD * (p.N * p.dchi / (p.chi * p.chi));
  hessian = projected_hessian(j, lambda, epsilon);
  return p.N / p.chi;
}

}  // namespace lq
