#include <gtest/gtest.h>
#include <numbers>

#include <cmath>

#include "flexfly/core/error.hpp"
#include "flexfly/quasisteady/coefficients.hpp"
#include "flexfly/core/units.hpp"

using namespace flexfly;
using namespace flexfly::quasisteady;

TEST(Coefficients, BermanWangHawkmoth) {
  const Coefficients c = translational_coefficients(CoefficientFit::berman_wang2007, std::numbers::pi / 4);
  EXPECT_NEAR(c.lift, 1.678, 1e-15);
  EXPECT_NEAR(c.drag, 0.5 * (0.07 + 3.06), 1e-15);
  EXPECT_NEAR(translational_coefficients(CoefficientFit::berman_wang2007, 0).drag, 0.07, 1e-15);
  EXPECT_NEAR(translational_coefficients(CoefficientFit::berman_wang2007, std::numbers::pi / 2).drag, 3.06,
              1e-15);
}

TEST(Coefficients, DickinsonPeakNearFortyFiveDegrees) {
  // C_L peaks where 2.13 a - 7.2 = 90 deg, i.e. a = 45.6 deg, at 0.225 + 1.58.
  const Coefficients c =
      translational_coefficients(CoefficientFit::dickinson1999, (97.2 / 2.13) * kDeg);
  EXPECT_NEAR(c.lift, 1.805, 1e-12);
  EXPECT_NEAR(translational_coefficients(CoefficientFit::dickinson1999, 0).drag,
              1.92 - 1.55 * std::cos(-9.82 * kDeg), 1e-15);
}

TEST(Coefficients, NamesRoundTrip) {
  for (CoefficientFit f : {CoefficientFit::dickinson1999, CoefficientFit::berman_wang2007})
    EXPECT_EQ(parse_fit(fit_name(f)), f);
  EXPECT_THROW(parse_fit("dickinson"), InputError);
}
