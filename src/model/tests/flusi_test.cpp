#include <gtest/gtest.h>
#include <numbers>

#include <cmath>

#include "flexfly/core/error.hpp"
#include "flexfly/model/flusi_kinematics.hpp"
#include "flexfly/core/units.hpp"

using namespace flexfly;
using namespace flexfly::model;

namespace {
const char* kFile = R"(; a FLUSI-style file
[kinematics]
format=2015-10-09; currently unused
convention=flusi;
units=degree;
type=fourier;
nfft_phi=2;
nfft_alpha=1;
nfft_theta=1;
a0_phi=10.0;
ai_phi=60.0 5.0;
bi_phi=1.0
  -2.0;
a0_alpha=90.0;
ai_alpha=0.0;
bi_alpha=-50.0;
a0_theta=0;
ai_theta=3;
bi_theta=0;
)";
}

TEST(Flusi, ParsesFourierFileInDegrees) {
  const FlusiKinematics k = parse_flusi_kinematics(kFile, "test.ini");
  const double d = kDeg;
  EXPECT_NEAR(k.phi.a0, 10 * d, 1e-15);
  ASSERT_EQ(k.phi.a.size(), 2u);
  EXPECT_NEAR(k.phi.b[1], -2 * d, 1e-15);  // value continued on the next line
  // Q = a0/2 + sum ai cos + bi sin at tau = 0.25.
  const double q = 5 + 60 * std::cos(std::numbers::pi / 2) + 1 * std::sin(std::numbers::pi / 2) + 5 * std::cos(std::numbers::pi) -
                   2 * std::sin(std::numbers::pi);
  EXPECT_NEAR(k.phi.value(0.25), q * d, 1e-14);
  EXPECT_NEAR(k.alpha.value(0.25), (45 - 50) * d, 1e-14);
}

TEST(Flusi, RejectsBadFiles) {
  std::string s = kFile;
  EXPECT_THROW(parse_flusi_kinematics(s.replace(s.find("ai_phi=60.0 5.0;"), 16, "ai_phi=60.0;"),
                                      "x.ini"),
               InputError);
  s = kFile;
  EXPECT_THROW(parse_flusi_kinematics(s.replace(s.find("type=fourier"), 12, "type=hermite"),
                                      "x.ini"),
               InputError);
  s = kFile;
  EXPECT_THROW(parse_flusi_kinematics(s.replace(s.find("a0_alpha=90.0"), 13, "a0_alpha=abc"),
                                      "x.ini"),
               InputError);
  EXPECT_THROW(read_flusi_kinematics("no/such/file.ini"), InputError);
}
