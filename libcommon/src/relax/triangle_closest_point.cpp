#include "lq/relax/triangle_closest_point.h"

#include <algorithm>

#include <Eigen/Geometry>

namespace lq::relax {
namespace {

Eigen::Vector3d closest_on_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  return l2 > 0 ? Eigen::Vector3d(a + std::clamp((x - a).dot(ab) / l2, 0.0, 1.0) * ab) : a;
}

}  // namespace

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ax = x - a;
  if (!(ab.cross(ac).squaredNorm() > 0)) {
    // No plane: the closest of the three edges' closest points.
    Eigen::Vector3d best = closest_on_segment(x, a, b);
    for (const Eigen::Vector3d& p : {closest_on_segment(x, b, c), closest_on_segment(x, c, a)})
      if ((p - x).squaredNorm() < (best - x).squaredNorm()) best = p;
    return best;
  }
  const double d1 = ab.dot(ax), d2 = ac.dot(ax);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bx = x - b;
  const double d3 = ab.dot(bx), d4 = ac.dot(bx);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cx = x - c;
  const double d5 = ab.dot(cx), d6 = ac.dot(cx);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace lq::relax
