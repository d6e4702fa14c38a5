#include <gtest/gtest.h>

#include "flexfly/core/error.hpp"
#include "flexfly/core/scales.hpp"

using namespace flexfly;

TEST(Scales, ThesisChapter2Reynolds) {
  // R = 5.05 cm, Omega = 104.41 rad/s, c_m = 1.83 cm, nu = 1.5e-5 (design notes 3): Re ~ 6,433.
  Scales s{0.0183, 104.41 * 0.0505, 1.225, 1.5e-5};
  EXPECT_NEAR(s.reynolds(), 6433, 1.0);
  EXPECT_NEAR(s.time(), 0.0183 / (104.41 * 0.0505), 1e-15);
}

TEST(Scales, RejectsNonPositive) {
  EXPECT_THROW(validate(Scales{0.0, 1, 1, 1}), InputError);
  EXPECT_THROW(validate(Scales{1, 1, 1, -1}), InputError);
}
