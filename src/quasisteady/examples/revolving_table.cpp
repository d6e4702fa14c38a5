// Quasi-steady C_v and C_h of the thesis's revolving hawkmoth wing (ch. 2 parameters), phase
// averaged over 0-180 deg and 720-1080 deg, for both coefficient fits: the table of
// docs/quasisteady.md. Run from the repository root: build-*/src/quasisteady/quasisteady_revolving_table
#include <fmt/format.h>
#include <numbers>

#include <cmath>

#include "flexfly/model/planform_builders.hpp"
#include "flexfly/quasisteady/simulate.hpp"
#include "flexfly/core/units.hpp"

using namespace flexfly;
using namespace flexfly::quasisteady;

int main() {
  const model::Planform p = model::make_fourier_planform(
      model::read_fourier_outline("data/hawkmoth_wing.toml", "hawkmoth2"), {0.0505, 0.0183});
  fmt::print("fit              AoA  Cv(0-180) Ch(0-180) Cv(720-1080) Ch(720-1080)\n");
  for (CoefficientFit fit : {CoefficientFit::berman_wang2007, CoefficientFit::dickinson1999}) {
    QuasiSteadyParams qp;
    qp.fit = fit;
    const BladeElementModel be(p, qp);
    for (double deg : {10.0, 20.0, 40.0, 60.0}) {
      model::RevolvingParams rp;
      rp.aoa = deg * kDeg;
      const auto k = model::make_kinematics(rp);
      const TimeSeries ts = simulate(*k, be, time_grid(0, k->end_time(), 20000), {rp.omega});
      const PhaseAverage u = phase_average(ts, 0, std::numbers::pi), s = phase_average(ts, 4 * std::numbers::pi, 6 * std::numbers::pi);
      fmt::print("{:16s} {:3.0f}  {:9.3f} {:9.3f} {:12.3f} {:12.3f}\n", fit_name(fit), deg, u.cv,
                 u.ch, s.cv, s.ch);
    }
  }
}
