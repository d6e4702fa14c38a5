#include <gtest/gtest.h>
#include <numbers>

#include <cmath>
#include <memory>

#include "flexfly/core/error.hpp"
#include "flexfly/model/planform_builders.hpp"
#include "flexfly/quasisteady/simulate.hpp"

using namespace flexfly;
using namespace flexfly::quasisteady;

TEST(Simulate, RevolvingRunPhaseAverages) {
  const model::Planform p = model::make_fourier_planform(
      model::read_fourier_outline("data/hawkmoth_wing.toml", "hawkmoth2"), {0.0505, 0.0183});
  const BladeElementModel be(p, {});
  model::RevolvingParams rp;
  const auto k = model::make_kinematics(rp);
  const TimeSeries ts = simulate(*k, be, time_grid(0, k->end_time(), 2000), {rp.omega});
  ASSERT_EQ(ts.samples.size(), 2001u);
  EXPECT_NEAR(ts.samples.back().revolution_angle,
              2 * rp.omega * rp.t_accel / std::numbers::pi + 6 * std::numbers::pi, 1e-9);
  const Coefficients c = translational_coefficients(CoefficientFit::berman_wang2007, rp.aoa);
  const PhaseAverage steady = phase_average(ts, 4 * std::numbers::pi, 6 * std::numbers::pi);
  // hawkmoth2 reaches 0.2 mm inboard of the pivot, where the span-axis velocity reverses.
  const model::StripMoments in = p.strip(p.x_min(), 0.0);
  EXPECT_NEAR(steady.cv, c.lift * (p.S2() - 2 * in.m[2]) / p.S2(), 1e-9);
  EXPECT_NEAR(steady.ch, c.drag * (p.S3() - 2 * in.m[3]) / p.S3(), 1e-9);
  const PhaseAverage early = phase_average(ts, 0, std::numbers::pi);
  EXPECT_LT(early.cv, steady.cv * 1.5);  // finite and comparable during acceleration
  EXPECT_GT(early.duration, 0);
  EXPECT_THROW(phase_average(ts, 0, 8 * std::numbers::pi), InputError);
  EXPECT_EQ(csv_columns().size(), csv_row(ts.samples[0]).size());
}

namespace {
// Revolving kinematics whose angular velocity is not finite from t = 0.01 s on.
class NanAfter : public model::Kinematics {
public:
  explicit NanAfter(std::unique_ptr<model::Kinematics> k) : k_(std::move(k)) {}
  Pose pose(double t) const override {
    Pose p = k_->pose(t);
    if (t >= 0.01) p.omega.x() = std::nan("");
    return p;
  }
  model::StrokeAngles angles(double t) const override { return k_->angles(t); }
  double end_time() const override { return k_->end_time(); }
  std::string kind() const override { return "nan-after"; }

private:
  std::unique_ptr<model::Kinematics> k_;
};
}  // namespace

// A non-finite pose stops the run at its sample, with the time named, instead of filling the
// outputs with NaN.
TEST(Simulate, NonFiniteLoadsStopTheRun) {
  const model::Planform p = model::make_fourier_planform(
      model::read_fourier_outline("data/hawkmoth_wing.toml", "hawkmoth2"), {0.0505, 0.0183});
  const BladeElementModel be(p, {});
  model::RevolvingParams rp;
  const NanAfter k(model::make_kinematics(rp));
  try {
    simulate(k, be, time_grid(0, 0.02, 20), {rp.omega});
    FAIL() << "accepted";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("t = 0.01"), std::string::npos) << e.what();
  }
}
