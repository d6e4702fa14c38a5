#include <gtest/gtest.h>
#include <numbers>

#include <cmath>

#include "flexfly/core/error.hpp"
#include "flexfly/model/kinematics.hpp"
#include "flexfly/model/planform_builders.hpp"
#include "flexfly/quasisteady/blade_element.hpp"
#include "flexfly/quasisteady/wing_inertia.hpp"

using namespace flexfly;
using namespace flexfly::quasisteady;

namespace {
model::Planform hawkmoth() {
  return model::make_fourier_planform(
      model::read_fourier_outline("data/hawkmoth_wing.toml", "hawkmoth2"), {0.0505, 0.0183});
}
}  // namespace

TEST(BladeElement, StripsReproduceTheAreaMoments) {
  const model::Planform p = hawkmoth();
  const BladeElementModel be(p, {});
  double m[4] = {0, 0, 0, 0};
  for (const Strip& s : be.strips())
    for (int k = 0; k < 4; ++k) m[k] += s.m[k];
  EXPECT_NEAR(m[0], p.area(), 1e-14 * p.area());
  EXPECT_NEAR(m[2], p.S2(), 1e-14 * p.S2());
  EXPECT_NEAR(m[3], p.S3(), 1e-14 * p.S3());
}

TEST(BladeElement, SteadyRevolutionLiftUpDragBack) {
  const BladeElementModel be(hawkmoth(), {});
  Pose p;
  p.rotation = rot_x(0.7);
  p.omega = Vec3(0, 0, 100);
  const WingLoads l = be.loads(p);
  EXPECT_GT(l.force.z(), 0);                  // lift up
  EXPECT_LT(l.force.y(), 0);                  // drag against the motion (+Y)
  EXPECT_NEAR(l.force.x(), 0, 1e-12 * l.force.norm());
  EXPECT_LT(l.torque_base.z(), 0);            // resists the rotation
  EXPECT_NEAR(l.rotational.norm(), 0, 1e-30);
  EXPECT_NEAR(l.added_mass.norm(), 0, 1e-12 * l.force.norm());
  EXPECT_GT(l.power, 0);
  // Mirror: rotating the other way with the leading edge first again gives the same lift.
  Pose m;
  m.rotation = rot_z(std::numbers::pi) * rot_x(0.7);
  m.omega = Vec3(0, 0, 100);
  EXPECT_NEAR(be.loads(m).force.z(), l.force.z(), 1e-12 * l.force.z());
}

TEST(BladeElement, TorqueAboutAnyPoint) {
  const BladeElementModel be(hawkmoth(), {});
  Pose p;
  p.rotation = rot_x(0.5);
  p.position = Vec3(0.01, 0.02, 0);
  p.omega = Vec3(0, 0, 80);
  p.alpha = Vec3(0, 0, 3000);
  const WingLoads l = be.loads(p);
  const Vec3 o(0.1, -0.2, 0.3);
  EXPECT_NEAR((l.torque_about(o, p.position) -
               (l.torque_base + (p.position - o).cross(l.force))).norm(), 0, 1e-18);
}

TEST(BladeElement, BadParamsThrow) {
  QuasiSteadyParams q;
  q.strips = 0;
  EXPECT_THROW(BladeElementModel(hawkmoth(), q), InputError);
  q = {};
  q.density = -1;
  EXPECT_THROW(BladeElementModel(hawkmoth(), q), InputError);
}

TEST(WingInertia, RectangularPlate) {
  const double R = 0.05, c = 0.02, m = 35e-6;
  const model::Planform p = model::make_polygon_planform(
      {{0, 0.5}, {1, 0.5}, {1, -0.5}, {0, -0.5}}, {R, c}, "rect");
  const WingInertia w = plate_inertia_for_mass(p, m);
  EXPECT_NEAR(w.mass, m, 1e-18);
  EXPECT_NEAR(w.com.x(), R / 2, 1e-15);
  EXPECT_NEAR(w.inertia_com(0, 0), m * c * c / 12, 1e-20);
  EXPECT_NEAR(w.inertia_com(1, 1), m * R * R / 12, 1e-20);
  EXPECT_NEAR(w.inertia_com(2, 2), m * (R * R + c * c) / 12, 1e-20);
  // Steady spin about z through the base: no inertial power.
  Pose s;
  s.omega = Vec3(0, 0, 100);
  EXPECT_NEAR(inertial_power(w, s), 0, 1e-15);
}

TEST(BladeElement, LeftWingLoadsAreTheMirrorImage) {
  // Flapping with all three angles and every term on: the left wing's force is the mirror of
  // the right wing's, its torque the mirror of a pseudo-vector, its power the same.
  const BladeElementModel be(hawkmoth(), {});
  model::FlappingParams fp = model::harmonic_flapping(26, 1.71, 0.4, std::numbers::pi / 2, -0.8);
  fp.theta = model::FourierSeries{0.05, {0.1}, {0.04}};
  fp.hinge = Vec3(0.002, -0.004, 0.001);
  const auto right = model::make_kinematics(fp);
  fp.side = model::WingSide::left;
  const auto left = model::make_kinematics(fp);
  const Mat3 m = Vec3(1, -1, 1).asDiagonal();
  for (double t : {0.002, 0.009, 0.017, 0.031}) {
    const WingLoads r = be.loads(right->pose(t)), l = be.loads(left->pose(t));
    const double f = r.force.norm(), q = r.torque_base.norm();
    EXPECT_NEAR((l.force - m * r.force).norm(), 0, 1e-12 * f) << t;
    EXPECT_NEAR((l.rotational - m * r.rotational).norm(), 0, 1e-12 * f) << t;
    EXPECT_NEAR((l.added_mass - m * r.added_mass).norm(), 0, 1e-12 * f) << t;
    EXPECT_NEAR((l.torque_base + m * r.torque_base).norm(), 0, 1e-12 * q) << t;
    EXPECT_NEAR(l.power, r.power, 1e-12 * std::abs(r.power)) << t;
  }
}
