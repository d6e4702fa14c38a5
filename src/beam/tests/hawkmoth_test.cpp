#include <gtest/gtest.h>

#include <cmath>

#include "flexfly/beam/hawkmoth.hpp"
#include "flexfly/beam/measures.hpp"
#include "flexfly/beam/pd_controller.hpp"
#include "flexfly/beam/wing_loads.hpp"
#include "flexfly/core/error.hpp"

using namespace flexfly;
using namespace flexfly::beam;

TEST(Hawkmoth, HasTheThesisNodeCountAndMasses) {
  const HawkmothBody b = build_hawkmoth_body({});
  EXPECT_EQ(b.model.nodes.size(), 43u);  // thesis 4.2.3
  EXPECT_NEAR(total_mass(b.model), 1591e-6, 1e-12);  // Table 4.1
  // Each part's mass is spread uniformly over its elements, half of each to either end.
  const double he = 107e-6 / b.params.head_elements, te = 596e-6 / b.params.thorax_elements;
  EXPECT_NEAR(b.model.nodes[0].mass, 0.5 * he, 1e-15);
  EXPECT_NEAR(b.model.nodes[b.thorax_front].mass, 0.5 * (he + te), 1e-15);
  EXPECT_NEAR(b.model.nodes[b.thorax_front + 1].mass, te, 1e-15);
  EXPECT_NEAR(b.model.nodes[b.wing_base[0]].mass, 35e-6, 1e-15);
}

TEST(Hawkmoth, JointElementsCarryEj0AndTwiceEj0) {
  HawkmothBodyParams p;
  p.E_j0 = 0.03e6;
  const HawkmothBody b = build_hawkmoth_body(p);
  EXPECT_DOUBLE_EQ(b.model.elements[b.joint_elements[1]].section.E, 0.03e6);
  EXPECT_DOUBLE_EQ(b.model.elements[b.joint_elements[0]].section.E, 0.06e6);
  EXPECT_DOUBLE_EQ(b.model.elements[b.joint_elements[2]].section.E, 0.06e6);
  EXPECT_DOUBLE_EQ(b.model.elements[0].section.E, 1e11);
}

TEST(Hawkmoth, OutputsMatchThePose) {
  for (double flex : {-15.0, 0.0, 15.0}) {
    HawkmothBodyParams p;
    p.abdominal_flexion = flex * kDeg;
    p.com_position = Vec3(0.01, -0.02, 0.3);
    const HawkmothBody b = build_hawkmoth_body(p);
    const State s = initial_state(b.model);
    EXPECT_NEAR(thoracic_angle(b, s), 40 * kDeg, 1e-12);
    EXPECT_NEAR(abdominal_angle(b, s), flex * kDeg, 1e-12);
    EXPECT_LT((body_com(b, s) - p.com_position).norm(), 1e-15);
    // Wing bases mirror each other about the body's sagittal plane.
    const Mat3 F = body_frame(b, s);
    const Vec3 l = F.transpose() * (s.nodes[b.wing_base[0]].x - p.com_position);
    const Vec3 r = F.transpose() * (s.nodes[b.wing_base[1]].x - p.com_position);
    EXPECT_NEAR(l.y(), -r.y(), 1e-15);
    EXPECT_NEAR(l.x(), r.x(), 1e-15);
    const Mat3 I = inertia_about_com(b.model, s);
    EXPECT_LT((I - I.transpose()).norm(), 1e-12 * I.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat3>(I).eigenvalues().minCoeff(), 0);
  }
}

TEST(Hawkmoth, BadInputNamesTheParameter) {
  HawkmothBodyParams p;
  p.E_j0 = 0;
  try {
    build_hawkmoth_body(p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("E_j0"), std::string::npos) << e.what();
  }
  p = {};
  p.thorax_mass = -1;
  EXPECT_THROW(build_hawkmoth_body(p), InputError);
}

TEST(WingLoads, ReactionOfAWingAtRestOnAnAcceleratingNode) {
  // Offset fixed, no rotation: the wing's weight and inertia act through the lever r.
  WingMotion w;
  w.com_offset = Vec3(0, 0.02, 0);
  const Vec3 g(0, 0, -9.81), a(1.0, 0, 2.0);
  const WingBaseLoad r = wing_inertial_reaction(w, a, g);
  EXPECT_LT(r.force.norm(), 1e-18);
  EXPECT_LT((r.moment - w.com_offset.cross(w.mass * (g - a))).norm(), 1e-15);
  // A wing spinning about a principal axis at constant rate adds no moment of its own.
  w.inertia = Vec3(1e-9, 2e-9, 3e-9).asDiagonal();
  w.omega = Vec3(0, 0, 50);
  EXPECT_LT((wing_inertial_reaction(w, a, g).moment - r.moment).norm(), 1e-15);
}

TEST(PdController, AveragesAndGainsFollowEq45) {
  PeriodAverager avg;
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.1 * k;
    avg.add(FlightSample{t, Vec3(2 * t, 0, 1 - t), 0.5 + 0.1 * t});
  }
  const PeriodAverage a = avg.average();
  EXPECT_NEAR(a.com.x(), 1.0, 1e-14);   // mean of 2t over [0, 1]
  EXPECT_NEAR(a.com_rate.z(), -1.0, 1e-14);
  EXPECT_NEAR(a.pitch, 0.55, 1e-14);
  EXPECT_NEAR(a.pitch_rate, 0.1, 1e-14);
  PdGains g;
  g.kp(0, 2) = 0.5;   // pitch error -> positional angle
  g.kd(0, 2) = 0.01;
  g.kp(3, 1) = 10.0;  // altitude error -> frequency
  PdController c(g, PdTarget{0, 1.0, 0.6}, Eigen::Vector4d(1, 1, 1, 3.0));
  const KinematicsChange d = c.update(a);
  EXPECT_NEAR(d.positional_angle, 0.5 * (0.6 - 0.55) + 0.01 * (-0.1), 1e-14);
  EXPECT_NEAR(d.frequency, 3.0, 1e-14);  // 10 * 0.5 = 5 Hz, saturated at 3
  EXPECT_EQ(d.feathering_angle, 0);
  PeriodAverager one;
  one.add(FlightSample{});
  EXPECT_THROW(one.average(), InputError);
}

TEST(PdController, OptionalIntegralTermAccumulatesErrorTimesPeriod) {
  // Extension of Eq. 4.5 (PID): K_I * sum(e * T); held while an output is saturated.
  PeriodAverager avg;
  avg.add(FlightSample{0.0, Vec3::Zero(), 0.5});
  avg.add(FlightSample{0.5, Vec3::Zero(), 0.5});
  const PeriodAverage a = avg.average();  // pitch 0.5, no rate, period 0.5 s
  PdGains g;
  g.ki(0, 2) = 2.0;
  PdController c(g, PdTarget{0, 0, 0.6}, Eigen::Vector4d(0.15, 1, 1, 1));
  EXPECT_NEAR(c.update(a).positional_angle, 2.0 * 0.1 * 0.5, 1e-14);
  EXPECT_NEAR(c.update(a).positional_angle, 0.15, 1e-14);  // 2 * 0.1 * 1.0 saturated at 0.15
  EXPECT_NEAR(c.integral()(2), 0.05, 1e-14);  // second step not integrated (saturated)
}
