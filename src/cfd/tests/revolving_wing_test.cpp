#include "flexfly/cfd/revolving_wing.hpp"

#include <gtest/gtest.h>
#include <numbers>

#include "flexfly/core/error.hpp"
#include "flexfly/model/planform_builders.hpp"
#include "flexfly/overset/hawkmoth.hpp"
#include "flexfly/core/units.hpp"

namespace {
using namespace flexfly;

TEST(RevolvingCfd, GridLevelsRefineInEveryDirection) {
  const auto c = cfd::revolving_grid_level("coarse"), m = cfd::revolving_grid_level("medium"),
             f = cfd::revolving_grid_level("fine");
  EXPECT_LT(c.wing.points_around, m.wing.points_around);
  EXPECT_LT(m.wing.points_around, f.wing.points_around);
  EXPECT_LT(c.wing.points_normal, m.wing.points_normal);
  EXPECT_LT(m.wing.points_span, f.wing.points_span);
  EXPECT_GT(c.background_spacing, m.background_spacing);
  EXPECT_GT(m.background_spacing, f.background_spacing);
  EXPECT_THROW(cfd::revolving_grid_level("finest"), InputError);
}

TEST(RevolvingCfd, ScalesOfChapterTwo) {
  // Thesis ch. 2: R = 5.05 cm, c_m = 1.83 cm, Omega = 104.41 rad/s, nu = 1.5e-5: Re = 6,433.
  model::PlanformScale sc;
  sc.R = 0.0505;
  sc.c_m = 0.0183;
  const model::Planform wing = model::make_ellipse_planform(sc);
  model::RevolvingParams k;
  const Scales s = cfd::revolving_scales(wing, k, 1.225, 1.5e-5);
  // The sampled ellipse's area differs from the smooth curve's by ~1e-7 (planform_builders.hpp).
  EXPECT_NEAR(s.length, 0.0183, 0.0183 * 1e-6);
  EXPECT_NEAR(s.velocity, 104.41 * 0.0505, 1e-9);
  EXPECT_NEAR(s.reynolds(), 6433, 1);
}

// The swept core lies behind the wing when the background turns with it (the wake of earlier
// positions stays there) and ahead of it when the background stands still.
TEST(RevolvingCfd, SweptCoreHoldsTheWingsEarlierOrLaterPositions) {
  const double R = 0.0505, c = 0.0183;
  const model::Planform wing = model::make_ellipse_planform({R, c}, 512);
  cfd::RevolvingCfdSettings s;
  s.grid = cfd::revolving_grid_level("coarse");
  overset::Block wb = overset::WingGridGenerator(wing, s.grid.wing).generate();
  const Vec3 pivot = Vec3::Zero();
  overset::transform(wb, overset::revolving_wing_rotation(40 * kDeg, 0), pivot);
  s.end_angle = std::numbers::pi / 2;  // a quarter turn: the wing (along +x at angle 0) goes to +y
  const auto own = cfd::revolving_background(wb, pivot, s, c, R);
  s.swept_core = true;
  const auto behind = cfd::revolving_background(wb, pivot, s, c, R);
  s.rotating_background = false;
  const auto ahead = cfd::revolving_background(wb, pivot, s, c, R);
  EXPECT_GT(own.core_hi.x(), 0.9 * R);  // the wing grid along +x, its tip inside
  // The tip, at about (R, 0, 0), a quarter turn back is near (0, -R, 0), a quarter turn on (0, R, 0).
  EXPECT_GT(own.core_lo.y(), -R);
  EXPECT_LT(own.core_hi.y(), R);
  EXPECT_LT(behind.core_lo.y(), -R);
  EXPECT_NEAR(behind.core_hi.y(), own.core_hi.y(), 1e-12);
  EXPECT_GT(ahead.core_hi.y(), R);
  EXPECT_NEAR(ahead.core_lo.y(), own.core_lo.y(), 1e-12);
  EXPECT_NEAR(behind.core_hi.z() - behind.core_lo.z(), own.core_hi.z() - own.core_lo.z(), 1e-12);
  s.grid.core_depth = 0.5;  // half a wing length further down, the rest unchanged
  const auto deeper = cfd::revolving_background(wb, pivot, s, c, R);
  EXPECT_NEAR(deeper.core_lo.z(), ahead.core_lo.z() - 0.5 * R, 1e-12);
  EXPECT_NEAR(deeper.core_hi.z(), ahead.core_hi.z(), 1e-12);
  EXPECT_NEAR(deeper.core_lo.y(), ahead.core_lo.y(), 1e-12);
  s.swept_core = false;
  EXPECT_THROW(cfd::revolving_background(wb, pivot, s, c, R), InputError);
}

}  // namespace
