#include "flexfly/coupling/verify.hpp"

#include <fmt/format.h>
#include <numbers>

#include <cmath>

#include "flexfly/coupling/free_flight.hpp"
#include "flexfly/coupling/pitch_stability.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly {

namespace {

struct Summary {
  double pitch_dev = 0;   // largest |cycle-averaged thoracic angle - initial| over free beats
  double com_dev = 0;     // largest |CoM - start| over all steps, in body lengths
  double last_pitch = 0;  // last free wingbeat's mean thoracic angle
};

Summary summarise(const coupling::FreeFlightResult& r) {
  Summary s;
  for (const auto& b : r.beats)
    if (!b.tethered) {
      s.pitch_dev = std::max(s.pitch_dev, std::abs(b.mean_thoracic_angle - r.thoracic0));
      s.last_pitch = b.mean_thoracic_angle;
    }
  for (const auto& st : r.steps)
    s.com_dev = std::max(s.com_dev, (st.com - r.com0).norm() / r.body_length);
  return s;
}

std::string describe(const coupling::FreeFlightParams& p, const model::Planform& wing) {
  try {
    const Summary b = summarise(coupling::run_free_flight(p, wing));
    return fmt::format("largest pitch deviation {:.2f} deg, last wingbeat's mean pitch {:.2f} "
                       "deg, largest CoM excursion {:.3f} body lengths",
                       b.pitch_dev / kDeg, b.last_pitch / kDeg, b.com_dev);
  } catch (const std::exception& e) {
    return std::string("the run stopped: ") + e.what();
  }
}

}  // namespace

std::vector<CheckResult> verify_coupling(const SuiteOptions& options) {
  coupling::FreeFlightParams p;
  p.steps_per_wingbeat = options.full ? 100 : 40;
  p.wingbeats = 20;
  const model::Planform wing = coupling::table41_planform();
  const std::string src = "thesis 4.2.4, 4.3.1 (Eq. 4.5): PD control holds the body at 40 deg";

  // Controller on: thesis's PD once per wingbeat, default (model-derived) gains.
  coupling::FreeFlightParams on = p;
  const std::string dir = options.full && !options.output_dir.empty() ? options.output_dir + "/free_flight" : "";
  const Summary a = summarise(coupling::run_free_flight(on, wing, dir));
  // Reported, not asserted: controller off; released from rest (the thesis's tether).
  coupling::FreeFlightParams off = p;
  off.controller = false;
  coupling::FreeFlightParams rest = p;
  rest.periodic_release = false;
  const std::string note = fmt::format(
      "rigid body (E = 1e5 MPa), tethered + free trim, released with the periodic velocity, "
      "{} steps per wingbeat, 20 wingbeats (first tethered), PD gains from the linearised "
      "model. Reported, not asserted: controller OFF: {}; controller on but released from rest: "
      "{}", p.steps_per_wingbeat, describe(off, wing), describe(rest, wing));

  // The linearised, wingbeat-sampled model behind the gains.
  const coupling::LongitudinalModel lin = coupling::linearise_hover(p, wing);
  const coupling::SampledModel sm = coupling::sample(lin, lin.period);
  const double rho = coupling::spectral_radius(coupling::closed_loop_map(sm, p.gains));
  const double rho_open = coupling::spectral_radius(coupling::closed_loop_map(sm, beam::PdGains{}));
  // Its check against the nonlinear free flight: response of the beat-mean pitch, three
  // wingbeats after a 0.5 deg positional-offset pulse in the first free wingbeat (open loop,
  // difference of two runs).
  coupling::FreeFlightParams q = p;
  q.controller = false;
  q.free_trim = false;
  q.wingbeats = 5;
  const auto r0 = coupling::run_free_flight(q, wing);
  q.open_loop_changes.assign(5, Eigen::Vector4d::Zero());
  const double pulse = 0.5 * kDeg;
  q.open_loop_changes[1](0) = pulse;
  const auto r1 = coupling::run_free_flight(q, wing);
  Eigen::Matrix<double, 6, 1> x = sm.Gam.col(0) * pulse;  // state after the pulsed beat 1
  for (int b = 2; b < 4; ++b) x = sm.Phi * x;              // after beats 2, 3
  const double linear = (sm.Mbar * x)(2);                  // mean pitch over beat 4
  const double nonlinear = r1.beats[4].mean_thoracic_angle - r0.beats[4].mean_thoracic_angle;
  const std::string lsrc = "sampled-data analysis of the linearised hover (pitch_stability.hpp)";
  return {check_max("coupling.free_flight.pd.pitch_deviation_deg", a.pitch_dev / kDeg, 2.0,
                    src, note),
          check_max("coupling.free_flight.pd.com_excursion_body_lengths", a.com_dev, 0.2, src,
                    note),
          check_max("coupling.free_flight.linear.closed_loop_spectral_radius", rho, 1.0, lsrc,
                    fmt::format("default gains, once per wingbeat; open loop (no control) {:.3f}",
                                rho_open)),
          check_rel("coupling.free_flight.linear.pulse_response_pitch_deg", linear / kDeg,
                    nonlinear / kDeg, 0.1, lsrc,
                    "value: linear model; reference: nonlinear free flight (difference of two "
                    "open-loop runs); mean pitch in the 3rd wingbeat after a 0.5 deg "
                    "positional-offset pulse")};
}

}  // namespace flexfly
