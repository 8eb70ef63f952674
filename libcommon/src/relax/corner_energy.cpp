#include "lq/relax/corner_energy.h"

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
