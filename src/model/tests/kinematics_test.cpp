#include <gtest/gtest.h>
#include <numbers>

#include <cmath>

#include "flexfly/core/error.hpp"
#include "flexfly/model/derivative_check.hpp"
#include "flexfly/model/kinematics.hpp"
#include "flexfly/core/units.hpp"

using namespace flexfly;
using namespace flexfly::model;

TEST(Revolving, SweepAndRateAtTAccel) {
  RevolvingParams p;
  p.t_accel = 1.64 * 0.0183 / (104.41 * 0.0505);
  const auto k = make_kinematics(p);
  EXPECT_NEAR(k->revolution_angle(p.t_accel) / kDeg, 21.7, 0.05);
  EXPECT_NEAR(k->revolution_angle(p.t_accel), 2 * p.omega * p.t_accel / std::numbers::pi, 1e-14);
  EXPECT_NEAR(k->pose(p.t_accel).omega.z(), p.omega, 1e-12);
  EXPECT_NEAR(k->pose(0.5 * p.t_accel).omega.z(), p.omega * std::sin(std::numbers::pi / 4), 1e-12);
  EXPECT_NEAR(k->pose(0).alpha.z(), p.omega * std::numbers::pi / (2 * p.t_accel), 1e-9);
  EXPECT_EQ(k->pose(2 * p.t_accel).alpha.norm(), 0.0);
  EXPECT_NEAR(k->end_time(), p.t_accel + 3 * 2 * std::numbers::pi / p.omega, 1e-15);
}

TEST(Revolving, TimeAtAngleInvertsEq21) {
  RevolvingParams p;
  p.t_accel = 1.64 * 0.0183 / (104.41 * 0.0505);
  for (double t : {0.0, 0.1 * p.t_accel, 0.7 * p.t_accel, p.t_accel, 3 * p.t_accel, 0.1})
    EXPECT_NEAR(revolving_time_at_angle(p, revolving_angle(p, t)), t, 1e-12) << t;
  p.t_accel = 0;  // impulsive start
  EXPECT_NEAR(revolving_time_at_angle(p, std::numbers::pi), std::numbers::pi / p.omega, 1e-15);
}

TEST(Revolving, FrameAtStartAndAoA) {
  RevolvingParams p;
  p.aoa = 0.3;
  const auto k = make_kinematics(p);
  const Pose q = k->pose(0);
  EXPECT_NEAR((q.rotation * Vec3::UnitX() - Vec3::UnitX()).norm(), 0, 1e-15);  // span +X
  // Leading edge (+y') raised by the AoA.
  const Vec3 le = q.rotation * Vec3::UnitY();
  EXPECT_NEAR(std::atan2(le.z(), le.y()), 0.3, 1e-15);
  // Moving toward +Y at psi = 0.
  const Pose q1 = k->pose(0.02);
  EXPECT_GT(q1.point_velocity(Vec3(0.05, 0, 0)).dot(q1.rotation * Vec3::UnitY()), 0);
}

TEST(Stroke, ZeroAnglesFrameAndPositiveSenses) {
  StrokeAngles a;
  const Pose p = stroke_pose(a, 0, Vec3::Zero(), WingSide::right);
  EXPECT_NEAR((p.rotation * Vec3::UnitX() + Vec3::UnitY()).norm(), 0, 1e-15);  // span -Y
  EXPECT_NEAR((p.rotation * Vec3::UnitY() - Vec3::UnitX()).norm(), 0, 1e-15);  // LE +X
  a.phi.q = 0.2;  // forward
  EXPECT_GT((stroke_pose(a, 0, Vec3::Zero(), WingSide::right).rotation * Vec3::UnitX()).x(), 0);
  a = {};
  a.theta.q = 0.2;  // tip up
  EXPECT_GT((stroke_pose(a, 0, Vec3::Zero(), WingSide::right).rotation * Vec3::UnitX()).z(), 0);
  a = {};
  a.alpha.q = 0.2;  // leading edge up
  EXPECT_GT((stroke_pose(a, 0, Vec3::Zero(), WingSide::right).rotation * Vec3::UnitY()).z(), 0);
  a = {};
  // Stroke plane tilted forward by beta: its normal leans toward +X.
  const Pose t = stroke_pose(a, 0.4, Vec3::Zero(), WingSide::right);
  EXPECT_NEAR((t.rotation * Vec3::UnitZ() - Vec3(std::sin(0.4), 0, std::cos(0.4))).norm(), 0,
              1e-15);
}

TEST(Stroke, LeftWingIsTheMirrorImage) {
  FlappingParams p = harmonic_flapping(26, 1.71, 0.4, std::numbers::pi / 2, -0.8);
  p.hinge = Vec3(0.001, -0.003, 0.002);
  const auto r = make_kinematics(p);
  p.side = WingSide::left;
  const auto l = make_kinematics(p);
  const Mat3 m = Vec3(1, -1, 1).asDiagonal();
  for (double t : {0.003, 0.011, 0.029}) {
    const Pose pr = r->pose(t), pl = l->pose(t);
    EXPECT_NEAR(pl.rotation.determinant(), 1, 1e-14);
    for (const Vec3& x : {Vec3(0.03, 0.004, 0), Vec3(0.01, -0.006, 0)}) {
      EXPECT_NEAR((pl.to_global(x) - m * pr.to_global(x)).norm(), 0, 1e-15);
      EXPECT_NEAR((pl.point_velocity(x) - m * pr.point_velocity(x)).norm(), 0, 1e-12);
      EXPECT_NEAR((pl.point_acceleration(x) - m * pr.point_acceleration(x)).norm(), 0, 1e-9);
    }
  }
}

TEST(Flapping, DerivativesMatchCentralDifferences) {
  FlappingParams p = harmonic_flapping(26, 1.71, 0.4, std::numbers::pi / 2, -0.8);
  p.theta = FourierSeries{0.1, {0.05, 0.02}, {-0.03, 0.01}};
  const auto k = make_kinematics(p);
  const double T = 1 / 26.0;
  std::vector<double> ts;
  for (int i = 0; i < 10; ++i) ts.push_back(T * (i + 0.3) / 10);
  const DerivativeErrors e = derivative_errors(*k, ts, 1e-5 * T, 1, 100);
  EXPECT_LT(e.omega, 1e-6);
  EXPECT_LT(e.alpha, 1e-6);
  EXPECT_LT(e.velocity, 1e-6);
}

TEST(Tabulated, SplineInterpolatesSamplesAndIsPeriodic) {
  TabulatedParams p;
  p.frequency = 10;
  for (int i = 0; i < 10; ++i) {
    const double tau = 0.05 + 0.09 * i + 0.004 * (i % 3);  // uneven, span < 1
    p.phase.push_back(tau);
    p.phi.push_back(std::sin(2 * std::numbers::pi * tau));
    p.theta.push_back(0.1 * std::cos(4 * std::numbers::pi * tau));
    p.alpha.push_back(1 + 0.5 * std::sin(2 * std::numbers::pi * tau + 0.3));
  }
  const auto k = make_kinematics(p);
  for (std::size_t i = 0; i < p.phase.size(); ++i)
    EXPECT_NEAR(k->angles(p.phase[i] / p.frequency).phi.q, p.phi[i], 1e-13);
  const StrokeAngles a = k->angles(0.0123), b = k->angles(0.0123 + 1 / p.frequency);
  EXPECT_NEAR(a.phi.q, b.phi.q, 1e-12);
  EXPECT_NEAR(a.phi.dq, b.phi.dq, 1e-9);
  // C2 across the closing interval: second derivative continuous at the first knot.
  const double t0 = p.phase[0] / p.frequency;
  EXPECT_NEAR(k->angles(t0 - 1e-9).phi.ddq, k->angles(t0 + 1e-9).phi.ddq, 1e-3);
}

TEST(Kinematics, BadParametersThrow) {
  RevolvingParams r;
  r.omega = 0;
  EXPECT_THROW(make_kinematics(r), InputError);
  r = {};
  r.t_accel = -1;
  EXPECT_THROW(make_kinematics(r), InputError);
  FlappingParams f;
  f.frequency = -2;
  EXPECT_THROW(make_kinematics(f), InputError);
  TabulatedParams t;
  t.phase = {0, 0.5, 0.4};
  t.phi = t.theta = t.alpha = {0, 0, 0};
  EXPECT_THROW(make_kinematics(t), InputError);
}
