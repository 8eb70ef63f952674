#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "lq/relax/corner_energy.h"
#include "lq/relax/quad_quality.h"

namespace lq::relax {
namespace {

const Eigen::Vector3d kZ(0, 0, 1);

TEST(CornerEnergy, RightCornerWithReferenceLegsIsTheMinimumWithZeroGradient) {
  for (double w : {0.0, 0.05, 0.5})
    for (double a : {0.0, 0.3, 1.0}) {
      CornerEnergyParameters p;
      p.inverse_length2 = 1.0 / (2.0 * 2.0);
      p.size_weight = w;
      p.aspect_weight = a;
      Eigen::Vector3d g1, g2;
      const double f = corner_energy({2, 0, 0}, {0, 2, 0}, kZ, p, &g1, &g2);
      EXPECT_NEAR(f, corner_energy_minimum(p), 1e-14) << "w " << w << " a " << a;
      EXPECT_LT(g1.norm() + g2.norm(), 1e-14) << "w " << w << " a " << a;
    }
}

TEST(CornerEnergy, ShapeTermIsOneOverSineOfTheAngle) {
  CornerEnergyParameters p;
  p.size_weight = 0;
  p.aspect_weight = 0;
  for (double deg : {30.0, 60.0, 90.0, 120.0, 170.0}) {
    const double t = deg * M_PI / 180;
    // Unequal legs: the angle alone decides the shape term.
    EXPECT_NEAR(corner_energy({3, 0, 0}, {0.5 * std::cos(t), 0.5 * std::sin(t), 0}, kZ, p), 1 / std::sin(t), 1e-12)
        << deg << " degrees";
  }
}

TEST(CornerEnergy, BarrierIsInfiniteOnFoldedCornersAndRegularizedEnergyIsFinite) {
  CornerEnergyParameters p;
  EXPECT_TRUE(std::isinf(corner_energy({1, 0, 0}, {0, -1, 0}, kZ, p)));  // clockwise: folded
  EXPECT_TRUE(std::isinf(corner_energy({1, 0, 0}, {2, 0, 0}, kZ, p)));   // degenerate
  p.epsilon = 0.1;
  const double folded = corner_energy({1, 0, 0}, {0, -1, 0}, kZ, p);
  const double valid = corner_energy({1, 0, 0}, {0, 1, 0}, kZ, p);
  EXPECT_TRUE(std::isfinite(folded));
  EXPECT_GT(folded, valid);  // unfolding lowers the energy
}

TEST(CornerEnergy, GradientMatchesFiniteDifferences) {
  const Eigen::Vector3d e1(0.9, 0.2, 0.1), e2(-0.3, 1.2, -0.05), n = Eigen::Vector3d(0.1, -0.05, 1).normalized();
  for (double eps : {0.0, 0.5}) {
    for (const Eigen::Vector3d& b : {Eigen::Vector3d(e2.x(), -e2.y(), e2.z()), e2}) {  // folded and valid
      if (eps == 0 && e1.cross(b).dot(n) <= 0) continue;
      CornerEnergyParameters p;
      p.inverse_length2 = 1 / 1.3;
      p.size_weight = 0.4;
      p.aspect_weight = 0.25;
      p.epsilon = eps;
      Eigen::Vector3d g1, g2;
      corner_energy(e1, b, n, p, &g1, &g2);
      const double h = 1e-6;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d d = Eigen::Vector3d::Unit(k) * h;
        const double n1 = (corner_energy(e1 + d, b, n, p) - corner_energy(e1 - d, b, n, p)) / (2 * h);
        const double n2 = (corner_energy(e1, b + d, n, p) - corner_energy(e1, b - d, n, p)) / (2 * h);
        EXPECT_NEAR(g1[k], n1, 1e-6) << "eps " << eps << " e1 component " << k;
        EXPECT_NEAR(g2[k], n2, 1e-6) << "eps " << eps << " e2 component " << k;
      }
    }
  }
}

TEST(CornerEnergy, TargetAngleShapeTermIsOneExactlyAtTheTarget) {
  CornerEnergyParameters p;
  p.size_weight = 0;
  for (double target : {72.0, 120.0}) {
    p.target_cos = std::cos(target * M_PI / 180);
    const double sphi = std::sin(target * M_PI / 180);
    for (double deg : {50.0, 72.0, 90.0, 120.0, 150.0}) {
      const double t = deg * M_PI / 180;
      const Eigen::Vector3d e1(3, 0, 0), e2(0.5 * std::cos(t), 0.5 * std::sin(t), 0);
      // (1 - cos(phi) cos(angle)) / (sin(phi) sin(angle)), whatever the legs.
      EXPECT_NEAR(corner_energy(e1, e2, kZ, p), (1 - p.target_cos * std::cos(t)) / (sphi * std::sin(t)), 1e-12)
          << "target " << target << " angle " << deg;
    }
    const double t = target * M_PI / 180;
    EXPECT_NEAR(corner_energy({1, 0, 0}, {std::cos(t), std::sin(t), 0}, kZ, p), 1.0, 1e-14);
    Eigen::Vector3d g1, g2;
    // At the target with equal legs and no size term the angle cannot improve: no tangential
    // gradient (the shape term does not depend on the legs' lengths).
    corner_energy({1, 0, 0}, {std::cos(t), std::sin(t), 0}, kZ, p, &g1, &g2);
    EXPECT_LT(g1.norm() + g2.norm(), 1e-12) << "target " << target;
  }
}

TEST(CornerEnergy, RobustShapeTermGrowsLikeTheAngleDeviation) {
  CornerEnergyParameters p;
  p.size_weight = 0;
  p.robust_delta = 0.01;
  for (double dev : {0.0, 5.0, 20.0}) {
    const double t = (90 + dev) * M_PI / 180;
    const double f = corner_energy({2, 0, 0}, {std::cos(t), std::sin(t), 0}, kZ, p);
    EXPECT_NEAR(f, std::sqrt(2 * (1 / std::sin(t) - 1) + 1e-4), 1e-12) << dev;
    // sqrt(2 (1 / cos(x) - 1)) = |x| (1 + 5 x² / 24 + ...): the deviation in radians.
    const double x = dev * M_PI / 180;
    EXPECT_NEAR(f, std::hypot(x, 0.01), 0.25 * x * x * x + 1e-9) << dev;
  }
}

TEST(CornerEnergy, GradientWithTargetAngleAndRobustTermMatchesFiniteDifferences) {
  const Eigen::Vector3d e1(0.9, 0.2, 0.1), e2(-0.3, 1.2, -0.05), n = Eigen::Vector3d(0.1, -0.05, 1).normalized();
  for (double delta : {0.0, 0.05}) {
    CornerEnergyParameters p;
    p.inverse_length2 = 1 / 1.3;
    p.size_weight = 0.3;
    p.aspect_weight = 0.2;
    p.target_cos = std::cos(72 * M_PI / 180);
    p.robust_delta = delta;
    Eigen::Vector3d g1, g2;
    corner_energy(e1, e2, n, p, &g1, &g2);
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = Eigen::Vector3d::Unit(k) * h;
      EXPECT_NEAR(g1[k], (corner_energy(e1 + d, e2, n, p) - corner_energy(e1 - d, e2, n, p)) / (2 * h), 1e-6) << delta;
      EXPECT_NEAR(g2[k], (corner_energy(e1, e2 + d, n, p) - corner_energy(e1, e2 - d, n, p)) / (2 * h), 1e-6) << delta;
    }
  }
}

TEST(QuadQuality, CornerJacobianIsTheSignedSine) {
  const Eigen::Vector3d o(0, 0, 0);
  EXPECT_NEAR(corner_jacobian(o, {2, 0, 0}, {0, 3, 0}, kZ), 1.0, 1e-15);
  EXPECT_NEAR(corner_jacobian(o, {1, 0, 0}, {1, 1, 0}, kZ), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(corner_jacobian(o, {1, 0, 0}, {0, -1, 0}, kZ), -1.0, 1e-15);
  EXPECT_EQ(corner_jacobian(o, o, {0, 1, 0}, kZ), 0.0);
  const Eigen::Vector3d sq[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  EXPECT_NEAR(quad_jacobian(sq), 1.0, 1e-15);
  EXPECT_NEAR(quad_normal(sq).normalized().z(), 1.0, 1e-15);
}

TEST(CornerEnergy, HessianMatchesFiniteDifferencesOfTheGradient) {
  const Eigen::Vector3d e1(0.9, 0.2, 0.1), e2(-0.3, 1.2, -0.05), n = Eigen::Vector3d(0.1, -0.05, 1).normalized();
  for (double eps : {0.0, 0.5})
    for (double robust : {0.0, 0.05})
      for (double target_cos : {0.0, std::cos(2 * M_PI / 3)})
        for (const Eigen::Vector3d& b : {Eigen::Vector3d(e2.x(), -e2.y(), e2.z()), e2}) {  // folded and valid
          if (eps == 0 && e1.cross(b).dot(n) <= 0) continue;
          CornerEnergyParameters p;
          p.inverse_length2 = 1 / 1.3;
          p.size_weight = 0.4;
          p.aspect_weight = 0.25;
          p.epsilon = eps;
          p.robust_delta = robust;
          p.target_cos = target_cos;
          Eigen::Matrix<double, 6, 1> g;
          Eigen::Matrix<double, 6, 6> H;
          const double f = corner_energy_hessian(e1, b, n, p, g, H);
          Eigen::Vector3d g1, g2;
          EXPECT_NEAR(f, corner_energy(e1, b, n, p, &g1, &g2), 1e-12);
          EXPECT_LT((g.head<3>() - g1).norm() + (g.tail<3>() - g2).norm(), 1e-12);
          const double h = 1e-6;
          for (int k = 0; k < 6; ++k) {
            const Eigen::Vector3d d = Eigen::Vector3d::Unit(k % 3) * h;
            Eigen::Vector3d p1, p2, m1, m2;
            corner_energy(k < 3 ? Eigen::Vector3d(e1 + d) : e1, k < 3 ? b : Eigen::Vector3d(b + d), n, p, &p1, &p2);
            corner_energy(k < 3 ? Eigen::Vector3d(e1 - d) : e1, k < 3 ? b : Eigen::Vector3d(b - d), n, p, &m1, &m2);
            Eigen::Matrix<double, 6, 1> column;
            column << (p1 - m1) / (2 * h), (p2 - m2) / (2 * h);
            EXPECT_LT((H.col(k) - column).norm(), 1e-5 * (1 + column.norm()))
                << "eps " << eps << " robust " << robust << " cos " << target_cos << " column " << k;
          }
          EXPECT_LT((H - H.transpose()).norm(), 1e-12);
        }
  CornerEnergyParameters p;
  Eigen::Matrix<double, 6, 1> g;
  Eigen::Matrix<double, 6, 6> H;
  EXPECT_TRUE(std::isinf(corner_energy_hessian({1, 0, 0}, {0, -1, 0}, kZ, p, g, H)));  // the barrier
}

}  // namespace
}  // namespace lq::relax
