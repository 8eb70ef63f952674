#include "lq/relax/square_fit.h"

#include <cmath>

#include <Eigen/Geometry>

namespace lq::relax {

void best_fitting_square(const Eigen::Vector3d p[4], const Eigen::Vector3d& n, double length, double size_weight,
                         Eigen::Vector3d offsets[4]) {
  static const double kSquare[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  const Eigen::Vector3d any = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = n.cross(any).normalized(), w = n.cross(u);
  const Eigen::Vector3d c = 0.25 * (p[0] + p[1] + p[2] + p[3]);
  double a = 0, b = 0;  // sum S . p and sum S x p
  for (int i = 0; i < 4; ++i) {
    const double x = u.dot(p[i] - c), y = w.dot(p[i] - c);
    a += kSquare[i][0] * x + kSquare[i][1] * y;
    b += kSquare[i][0] * y - kSquare[i][1] * x;
  }
  const double r = std::hypot(a, b);
  const double cs = r > 0 ? a / r : 1.0, sn = r > 0 ? b / r : 0.0;
  const double side = (1 - size_weight) * r / 2.0 + size_weight * length;
  for (int i = 0; i < 4; ++i) {
    const double x = cs * kSquare[i][0] - sn * kSquare[i][1], y = sn * kSquare[i][0] + cs * kSquare[i][1];
    offsets[i] = side * (x * u + y * w);
  }
}

}  // namespace lq::relax
