#include <gtest/gtest.h>
#include <numbers>

#include <random>

#include "flexfly/core/rotation.hpp"

using namespace flexfly;

TEST(Rotation, AxisRotationsAreRightHanded) {
  EXPECT_NEAR((rot_z(std::numbers::pi / 2) * Vec3::UnitX() - Vec3::UnitY()).norm(), 0, 1e-15);
  EXPECT_NEAR((rot_x(std::numbers::pi / 2) * Vec3::UnitY() - Vec3::UnitZ()).norm(), 0, 1e-15);
  EXPECT_NEAR((rot_y(std::numbers::pi / 2) * Vec3::UnitZ() - Vec3::UnitX()).norm(), 0, 1e-15);
}

TEST(Rotation, ExpMatchesAxisRotation) {
  EXPECT_NEAR((exp_so3(Vec3(0, 0, 0.7)) - rot_z(0.7)).norm(), 0, 1e-15);
  EXPECT_NEAR((exp_so3(Vec3(0.3, 0, 0)) - rot_x(0.3)).norm(), 0, 1e-15);
}

TEST(Rotation, LogInvertsExpIncludingSmallAndNearPi) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (double scale : {1e-9, 1e-5, 0.1, 1.0, 3.0, std::numbers::pi - 1e-8}) {
    for (int k = 0; k < 20; ++k) {
      Vec3 axis(u(rng), u(rng), u(rng));
      axis.normalize();
      const Vec3 theta = scale * axis;
      EXPECT_NEAR((log_so3(exp_so3(theta)) - theta).norm(), 0, 1e-7 * std::max(1.0, scale))
          << "scale " << scale;
    }
  }
}

TEST(Rotation, SkewIsCrossProduct) {
  const Vec3 a(1, -2, 3), b(0.5, 4, -1);
  EXPECT_NEAR((skew(a) * b - a.cross(b)).norm(), 0, 1e-15);
  EXPECT_NEAR((unskew(skew(a)) - a).norm(), 0, 1e-15);
}

TEST(Pose, PointKinematicsOfASpinningFrame) {
  Pose p;
  p.omega = Vec3(0, 0, 2);
  const Vec3 v = p.point_velocity(Vec3(1, 0, 0));
  const Vec3 a = p.point_acceleration(Vec3(1, 0, 0));
  EXPECT_NEAR((v - Vec3(0, 2, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((a - Vec3(-4, 0, 0)).norm(), 0, 1e-15);  // centripetal omega^2 r
}
