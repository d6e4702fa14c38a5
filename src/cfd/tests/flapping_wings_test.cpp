// Flapping wings in the CFD: the mirrored grid, the wingbeat means, the checks of the settings,
// and a short run that restarts from its checkpoint to the same state.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <unistd.h>

#include "flexfly/cfd/flapping_output.hpp"
#include "flexfly/cfd/flapping_wings.hpp"
#include "flexfly/core/error.hpp"
#include "flexfly/core/units.hpp"
#include "flexfly/model/planform_builders.hpp"

namespace {
using namespace flexfly;

const model::Planform& planform() {
  static const model::Planform p = model::make_ellipse_planform({0.036, 0.0124}, 256);
  return p;
}

cfd::FlappingWing wing(model::WingSide side) {
  model::FlappingParams p = model::harmonic_flapping(39, 101 * kDeg, 23 * kDeg, std::numbers::pi / 2, -50 * kDeg);
  p.side = side;
  p.hinge = Vec3(0, -0.015, 0);
  cfd::FlappingWing w;
  w.name = side == model::WingSide::right ? "right" : "left";
  w.kinematics = model::make_kinematics(p);
  w.mirrored = side == model::WingSide::left;
  w.mass = 35e-6;
  return w;
}

cfd::FlappingCfdSettings small() {
  cfd::FlappingCfdSettings s;
  s.grid = cfd::flapping_check_grid();
  s.steps_per_wingbeat = 20;
  s.wingbeats = 4.0 / 20;
  s.max_subiterations = 6;
  return s;
}

TEST(MirrorWingGrid, KeepsPositiveVolumesAndMirrorsTheNormal) {
  overset::WingGridSettings g = small().grid.wing;
  const overset::Block right = overset::WingGridGenerator(planform(), g).generate();
  const overset::Block left = cfd::mirror_wing_grid(right);
  for (double v : overset::cell_volumes(left)) EXPECT_GT(v, 0);
  for (int k = 0; k < right.nk; ++k)
    for (int i = 0; i < right.ni; ++i) {
      const Vec3 a = right.x[right.point(right.ni - 1 - i, 2, k)], b = left.x[left.point(i, 2, k)];
      EXPECT_EQ(b, Vec3(a.x(), a.y(), -a.z()));
    }
}

TEST(WingbeatMeans, AveragesWholeWingbeatsOnly) {
  const double T = 0.02;
  std::vector<cfd::FlappingSample> h;
  for (int n = 0; n <= 50; ++n) {  // two and a half wingbeats, 20 samples each
    cfd::FlappingSample s;
    s.t = n * T / 20;
    s.phase = s.t / T;
    cfd::WingLoads l;
    l.force = Vec3(0.5 * std::cos(2 * std::numbers::pi * s.phase), 0, 1 + std::sin(2 * std::numbers::pi * s.phase));
    l.power_aero = 2 + std::cos(4 * std::numbers::pi * s.phase);
    s.wings = {l};
    h.push_back(s);
  }
  const auto m = cfd::wingbeat_means(h, T);
  ASSERT_EQ(m.size(), 2u);
  for (const auto& w : m) {
    EXPECT_NEAR(w.vertical_force, 1, 1e-12);
    EXPECT_NEAR(w.horizontal_force, 0, 1e-12);
    EXPECT_NEAR(w.power_aero, 2, 1e-12);
    EXPECT_NEAR(w.efficiency, 0.5, 1e-12);
  }
  EXPECT_EQ(m[1].wingbeat, 2);
}

TEST(FlappingWingsCfd, RefusesBadSettings) {
  auto s = small();
  s.steps_per_wingbeat = 4;
  std::vector<cfd::FlappingWing> one{wing(model::WingSide::right)};
  EXPECT_THROW(cfd::FlappingWingsCfd(planform(), one, std::nullopt, 1.225, 1.5e-5, s), InputError);
  cfd::FlappingWing none = wing(model::WingSide::right);
  none.kinematics = nullptr;
  EXPECT_THROW(cfd::FlappingWingsCfd(planform(), {none}, std::nullopt, 1.225, 1.5e-5, small()), InputError);
  cfd::FlappingWing revolving = wing(model::WingSide::right);
  revolving.kinematics = model::make_kinematics(model::RevolvingParams{});
  EXPECT_THROW(cfd::FlappingWingsCfd(planform(), {revolving}, std::nullopt, 1.225, 1.5e-5, small()), InputError);
  cfd::FlappingWing half = wing(model::WingSide::right);
  half.deformation.displacement = [](double, double, double) { return Vec3::Zero(); };
  EXPECT_THROW(cfd::FlappingWingsCfd(planform(), {half}, std::nullopt, 1.225, 1.5e-5, small()), InputError);
}

TEST(FlappingWingsCfd, RunsAndRestartsToTheSameState) {
  const auto dir = std::filesystem::temp_directory_path() / ("flexfly_flapping_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string chk = (dir / "checkpoint.chk").string();
  std::vector<cfd::FlappingWing> two{wing(model::WingSide::right), wing(model::WingSide::left)};
  cfd::FlappingWingsCfd straight(planform(), two, std::nullopt, 1.225, 1.5e-5, small());
  for (int n = 0; n < 2; ++n) straight.step();
  straight.solver().write_checkpoint(chk);
  while (!straight.finished()) straight.step();
  const cfd::FlappingSample& a = straight.latest();
  for (const auto& w : a.wings) {
    EXPECT_TRUE(std::isfinite(w.force.norm()));
    EXPECT_GT(w.force.norm(), 0);
    EXPECT_TRUE(std::isfinite(w.power_aero));
    EXPECT_NE(w.power_inertial, 0);
  }
  auto s = small();
  s.restart = chk;
  cfd::FlappingWingsCfd resumed(planform(), two, std::nullopt, 1.225, 1.5e-5, s, straight.history());
  while (!resumed.finished()) resumed.step();
  const cfd::FlappingSample& b = resumed.latest();
  ASSERT_EQ(resumed.history().size(), straight.history().size());
  for (std::size_t w = 0; w < a.wings.size(); ++w) {
    EXPECT_EQ(a.wings[w].force, b.wings[w].force);
    EXPECT_EQ(a.wings[w].power_aero, b.wings[w].power_aero);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
