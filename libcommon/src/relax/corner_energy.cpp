#include "lq/relax/corner_energy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace lq::relax {

double corner_energy(const Eigen::Vector3d& e1, const Eigen::Vector3d& e2, const Eigen::Vector3d& n,
                     const CornerEnergyParameters& p, Eigen::Vector3d* g1, Eigen::Vector3d* g2) {
  const double il2 = p.inverse_length2, a = p.aspect_weight, w = p.size_weight;
  const double l1 = e1.norm(), l2 = e2.norm();
  const double L = l1 * l2 * il2;
  const double F = (l1 * l1 + l2 * l2) * il2;
  const double D = e1.cross(e2).dot(n) * il2;
  double chi, dchi;
  if (p.epsilon > 0) {
    const double r = std::sqrt(p.epsilon * p.epsilon + D * D);
    // D + r loses every digit when D << 0: use eps² / (r - D) instead, the same number.
    chi = D >= 0 ? 0.5 * (D + r) : 0.5 * p.epsilon * p.epsilon / (r - D);
    dchi = 0.5 * (1.0 + D / r);
  } else {
    if (!(D > 0)) return std::numeric_limits<double>::infinity();
    chi = D;
    dchi = 1.0;
  }
  // The shape term for a target angle phi: (L - cos(phi) C) / sin(phi), C = e1 . e2 / l².
  const double cphi = p.target_cos, sphi = std::sqrt(std::max(0.0, 1 - cphi * cphi));
  const double C = e1.dot(e2) * il2;
  const double S = (L - cphi * C) / sphi;  // S / chi >= 1 (chi = D), = 1 at the target angle
  const double R = 0.5 * a * F + w * (D * D + 1.0);
  // The robust shape term sqrt(2 (S / chi - 1) + delta²) grows like |angle - phi|, not its square.
  const bool robust = p.robust_delta > 0;
  const double inner = robust ? std::max(0.0, 2 * (S / chi - 1)) + p.robust_delta * p.robust_delta : 0;
  const double shape = robust ? (1 - a) * std::sqrt(inner) : (1 - a) * S / chi;
  if (g1 && g2) {
    // d(S / chi) = dS / chi - S chi' / chi² dD; dS/de1 = ((l2 / l1) e1 - cos(phi) e2) / (sin(phi) l²),
    // dF/de1 = 2 e1 / l², dD/de1 = (e2 x n) / l², dD/de2 = (n x e1) / l². The robust term's
    // derivative is d(S / chi) / sqrt(inner) (0 where its argument is clamped).
    const double m = robust ? (2 * (S / chi - 1) > 0 ? (1 - a) / std::sqrt(inner) : 0.0) : (1 - a);
    const double k1 = (m / sphi * (l1 > 0 ? l2 / l1 : 0.0) + a) * il2 / chi;
    const double k2 = (m / sphi * (l2 > 0 ? l1 / l2 : 0.0) + a) * il2 / chi;
    const double kc = -m * cphi / sphi * il2 / chi;
    const double cD = (2.0 * w * D / chi - (m * S + R) * dchi / (chi * chi)) * il2;
    *g1 = k1 * e1 + kc * e2 + cD * e2.cross(n);
    *g2 = k2 * e2 + kc * e1 + cD * n.cross(e1);
  }
  return shape + R / chi;
}

}  // namespace lq::relax

namespace lq::relax {
namespace {

// A function of the four scalars q = (|e1|², |e2|², e1 . e2, D) with its gradient and Hessian.
struct Scalar4 {
  double value = 0;
  Eigen::Vector4d grad = Eigen::Vector4d::Zero();
  Eigen::Matrix4d hess = Eigen::Matrix4d::Zero();
};

// N / chi(D), D the fourth scalar, from N's derivatives and chi, chi', chi'' at D.
Scalar4 over_chi(const Scalar4& N, double chi, double dchi, double ddchi) {
  Scalar4 r;
  const double ic = 1 / chi;
  r.value = N.value * ic;
  r.grad = N.grad * ic;
  r.grad[3] -= N.value * dchi * ic * ic;
  r.hess = N.hess * ic;
  for (int i = 0; i < 4; ++i) {
    r.hess(i, 3) -= N.grad[i] * dchi * ic * ic;
    r.hess(3, i) -= N.grad[i] * dchi * ic * ic;
  }
  r.hess(3, 3) += N.value * (2 * dchi * dchi * ic - ddchi) * ic * ic;
  return r;
}

}  // namespace

double corner_energy_hessian(const Eigen::Vector3d& e1, const Eigen::Vector3d& e2, const Eigen::Vector3d& n,
                             const CornerEnergyParameters& p, Eigen::Matrix<double, 6, 1>& g,
                             Eigen::Matrix<double, 6, 6>& H) {
  const double k = p.inverse_length2, a = p.aspect_weight, w = p.size_weight;
  const double P1 = e1.squaredNorm(), P2 = e2.squaredNorm(), C = e1.dot(e2);
  const Eigen::Vector3d e2n = e2.cross(n), ne1 = n.cross(e1);
  const double D = e1.dot(e2n) * k;
  double chi, dchi, ddchi;
  if (p.epsilon > 0) {
    const double r = std::sqrt(p.epsilon * p.epsilon + D * D);
    chi = D >= 0 ? 0.5 * (D + r) : 0.5 * p.epsilon * p.epsilon / (r - D);
    dchi = 0.5 * (1.0 + D / r);
    ddchi = 0.5 * p.epsilon * p.epsilon / (r * r * r);
  } else {
    if (!(D > 0)) return std::numeric_limits<double>::infinity();
    chi = D;
    dchi = 1.0;
    ddchi = 0.0;
  }
  // L = k sqrt(P1 P2) and its derivatives in P1, P2 (none where an edge has zero length).
  const double L = k * std::sqrt(P1 * P2);
  Scalar4 S;  // (L - cos(phi) k C) / sin(phi)
  const double cphi = p.target_cos, sphi = std::sqrt(std::max(0.0, 1 - cphi * cphi));
  S.value = (L - cphi * k * C) / sphi;
  if (P1 > 0 && P2 > 0) {
    S.grad[0] = L / (2 * P1) / sphi;
    S.grad[1] = L / (2 * P2) / sphi;
    S.hess(0, 0) = -L / (4 * P1 * P1) / sphi;
    S.hess(1, 1) = -L / (4 * P2 * P2) / sphi;
    S.hess(0, 1) = S.hess(1, 0) = L / (4 * P1 * P2) / sphi;
  }
  S.grad[2] = -cphi * k / sphi;
  Scalar4 R;  // a F / 2 + w (D² + 1)
  R.value = 0.5 * a * k * (P1 + P2) + w * (D * D + 1);
  R.grad << 0.5 * a * k, 0.5 * a * k, 0, 2 * w * D;
  R.hess(3, 3) = 2 * w;
  const Scalar4 T = over_chi(S, chi, dchi, ddchi), U = over_chi(R, chi, dchi, ddchi);
  // f = (1 - a) Phi(T) + U, Phi the identity or the robust sqrt(2 (T - 1) + delta²).
  double phi = T.value, dphi = 1, ddphi = 0;
  if (p.robust_delta > 0) {
    const double excess = 2 * (T.value - 1);
    phi = std::sqrt(std::max(0.0, excess) + p.robust_delta * p.robust_delta);
    dphi = excess > 0 ? 1 / phi : 0.0;
    ddphi = excess > 0 ? -1 / (phi * phi * phi) : 0.0;
  }
  const Eigen::Vector4d fq = (1 - a) * dphi * T.grad + U.grad;
  const Eigen::Matrix4d fqq = (1 - a) * (ddphi * T.grad * T.grad.transpose() + dphi * T.hess) + U.hess;
  // The scalars' gradients in (e1, e2), rows of J, and their constant Hessians.
  Eigen::Matrix<double, 4, 6> J;
  J.row(0) << 2 * e1.transpose(), 0, 0, 0;
  J.row(1) << 0, 0, 0, 2 * e2.transpose();
  J.row(2) << e2.transpose(), e1.transpose();
  J.row(3) << k * e2n.transpose(), k * ne1.transpose();
  g = J.transpose() * fq;
  H = J.transpose() * fqq * J;
  H.topLeftCorner<3, 3>().diagonal().array() += 2 * fq[0];
  H.bottomRightCorner<3, 3>().diagonal().array() += 2 * fq[1];
  H.topRightCorner<3, 3>().diagonal().array() += fq[2];
  H.bottomLeftCorner<3, 3>().diagonal().array() += fq[2];
  // D = e1 . (e2 x n) = e1^T M e2 with M = -[n]x: d²D/de1 de2 = M, d²D/de2 de1 = M^T = [n]x.
  Eigen::Matrix3d nx;
  nx << 0, -n.z(), n.y(), n.z(), 0, -n.x(), -n.y(), n.x(), 0;
  H.topRightCorner<3, 3>() -= k * fq[3] * nx;
  H.bottomLeftCorner<3, 3>() += k * fq[3] * nx;
  return (1 - a) * phi + U.value;
}

}  // namespace lq::relax
