// `flexfly verify freeflight`: the free flight's coupling, whichever aerodynamics flies it.
//
// 1. No air, wings held still on the body: the body falls freely, the centre of mass by g t^2/2
//    (Newmark integrates a constant acceleration exactly) and without turning.
// 2. The body's momentum balance: over the free wingbeats the change of the beam's linear
//    momentum sum(m v) equals the Newmark impulse of the loads put on its nodes,
//    h sum((1 - gamma) F(n) + gamma F(n+1)), F the sum of the aerodynamic loads of wings and
//    body, the wings' inertial reactions and gravity on every mass (internal forces cancel):
//    nothing the coupling hands over is lost, the body's loads spread on its nodes included.
//    With quasi-steady and with CFD loads (coarse grids).
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "flexfly/beam/measures.hpp"
#include "flexfly/core/units.hpp"
#include "flexfly/coupling/flight_cfd.hpp"
#include "flexfly/coupling/free_flight.hpp"
#include "flexfly/coupling/verify.hpp"

namespace flexfly::coupling {
namespace {

FreeFlightParams check_flight() {
  FreeFlightParams p;
  p.steps_per_wingbeat = 40;
  p.wingbeats = 3;
  p.tethered_wingbeats = 1;
  p.free_trim = false;
  p.periodic_release = false;  // released at rest: the momentum starts at zero
  p.controller = false;
  return p;
}

CheckResult free_fall() {
  FreeFlightParams p = check_flight();
  p.kinematics = model::harmonic_flapping(26.0, 0.0, 24.0 * kDeg, std::numbers::pi / 2, 0.0);
  p.tethered_wingbeats = 0;
  p.trim = false;
  FreeFlight sim(p, table41_planform(), std::make_unique<NoAerodynamics>());
  const Vec3 c0 = beam::centre_of_mass(sim.body().model, sim.state());
  const double pitch0 = beam::thoracic_angle(sim.body(), sim.state());
  double err = 0;
  while (!sim.finished()) {
    sim.step();
    const double t = sim.state().time;
    const Vec3 fall = 0.5 * p.gravity * t * t;
    const Vec3 d = beam::centre_of_mass(sim.body().model, sim.state()) - c0;
    err = std::max({err, (d - fall).norm() / fall.norm(), std::abs(beam::thoracic_angle(sim.body(), sim.state()) - pitch0)});
  }
  return check_max("freeflight.no_air.free_fall_error", err, 1e-9,
                   "exact: a rigid body in uniform gravity (Newmark exact for constant acceleration)",
                   fmt::format("wings held still (no stroke, no feathering), aero = none, free from t = 0, "
                               "{} wingbeats of {} steps; the larger of the CoM's relative error against "
                               "g t^2/2 and the thoracic angle's change (rad)",
                               p.wingbeats, p.steps_per_wingbeat));
}

Vec3 total_force(const beam::Model& m, const beam::Loads& l) {
  Vec3 f = beam::total_mass(m) * l.gravity;
  for (const Vec3& x : l.force) f += x;
  return f;
}

// The largest |change of sum(m v) - Newmark impulse| over the free steps, relative to the
// impulse of the loads' magnitude h sum |F|.
double momentum_balance_error(FreeFlight& sim) {
  const beam::Model& m = sim.body().model;
  const double M = beam::total_mass(m), gamma = sim.params().dynamics.gamma;
  Vec3 impulse = Vec3::Zero(), F_prev = Vec3::Zero();
  double scale = 0, err = 0;
  bool free = false;
  while (!sim.finished()) {
    const double t0 = sim.state().time;
    sim.step();
    const double h = sim.state().time - t0;
    if (sim.tethered()) continue;
    const Vec3 F = total_force(m, sim.applied_loads());
    // The release starts from the rigid accelerations of its own loads (initialize_rigid).
    impulse += free ? Vec3(h * ((1 - gamma) * F_prev + gamma * F)) : Vec3(h * F);
    scale += h * F.norm();
    F_prev = F;
    free = true;
    const Vec3 P = M * beam::centre_of_mass_velocity(m, sim.state());
    err = std::max(err, (P - impulse).norm() / scale);
  }
  return err;
}

// Aerodynamic evaluations per free step and the end state, for the notes on the strong coupling.
struct Coupling {
  double evaluations = 0;
  double pitch = 0;  // the last step's thoracic angle, rad
  Vec3 com = Vec3::Zero();
};
Coupling coupling_of(const FreeFlight& sim) {
  Coupling c;
  int n = 0;
  for (std::size_t k = std::size_t(sim.params().tethered_wingbeats * sim.params().steps_per_wingbeat);
       k < sim.result().steps.size(); ++k, ++n)
    c.evaluations += sim.result().steps[k].coupling_iterations;
  c.evaluations /= std::max(n, 1);
  c.pitch = sim.result().steps.back().thoracic_angle;
  c.com = sim.result().steps.back().com;
  return c;
}

CheckResult momentum_balance(const std::string& name, FreeFlight& sim, const std::string& what) {
  const double err = momentum_balance_error(sim);
  const FreeFlightParams& p = sim.params();
  return check_max(name, err, 1e-8, "exact: Newmark's velocity update summed over the body's nodes",
                   fmt::format("{}; rigid body, 1 tethered + {} free wingbeats of {} steps, released at rest, "
                               "controller off, {}; |change of sum(m v) - impulse| / (h sum |F|), the largest over "
                               "the free steps",
                               what, p.wingbeats - p.tethered_wingbeats, p.steps_per_wingbeat,
                               p.coupling_iterations > 1
                                   ? fmt::format("strong coupling to {:.0e}: {:.2f} aerodynamic evaluations per "
                                                 "free step",
                                                 p.coupling_tolerance, coupling_of(sim).evaluations)
                                   : std::string("staggered")));
}

// The strong coupling's effect: its end state against the staggered run's (reported).
std::string strong_against_staggered(const FreeFlight& strong, const FreeFlight& staggered) {
  const Coupling a = coupling_of(strong), b = coupling_of(staggered);
  return fmt::format("; against the staggered run: thoracic angle at the end {:.4f} vs {:.4f} deg, CoM {:.3f} mm apart",
                     a.pitch / kDeg, b.pitch / kDeg, (a.com - b.com).norm() * 1e3);
}

}  // namespace

FlightCfdSettings flight_cfd_check_grid() {
  FlightCfdSettings s;
  s.cfd.grid = cfd::flapping_check_grid();
  s.cfd.grid.background_margin = 0.6;  // c_m: room for the free wingbeat's drift
  s.cfd.max_subiterations = 6;
  s.body_grid.points_around = 17;
  s.body_grid.points_normal = 9;
  s.body_grid.points_axial = 17;
  s.body_grid.first_spacing = 0.02;
  return s;
}

std::vector<CheckResult> verify_freeflight(const SuiteOptions&) {
  std::vector<CheckResult> rows;
  add_rows(rows, "freeflight.no_air.free_fall_error", free_fall);
  add_rows(rows, "freeflight.momentum_balance.quasi_steady", [] {
    FreeFlight sim(check_flight(), table41_planform());
    return momentum_balance("freeflight.momentum_balance.quasi_steady", sim, "quasi-steady wings");
  });
  add_rows(rows, "freeflight.momentum_balance.quasi_steady_strong", [] {
    FreeFlightParams p = check_flight();
    p.coupling_iterations = 30;
    p.coupling_tolerance = 1e-8;
    FreeFlight sim(p, table41_planform());
    CheckResult r = momentum_balance("freeflight.momentum_balance.quasi_steady_strong", sim, "quasi-steady wings");
    FreeFlight staggered(check_flight(), table41_planform());
    while (!staggered.finished()) staggered.step();
    r.note += strong_against_staggered(sim, staggered);
    return r;
  });
  const model::Planform wing = table41_planform();
  FreeFlightParams cfd = check_flight();
  cfd.wingbeats = 2;
  add_rows(rows, "freeflight.momentum_balance.cfd_coarse", [&] {
    FreeFlight sim(cfd, wing, std::make_unique<FlightCfd>(wing, cfd.wing_mass, flight_cfd_check_grid()));
    return momentum_balance("freeflight.momentum_balance.cfd_coarse", sim,
                            "CFD wings and body on coarse grids (flight_cfd_check_grid)");
  });
  add_rows(rows, "freeflight.momentum_balance.cfd_coarse_strong", [&] {
    FreeFlightParams p = cfd;
    p.coupling_iterations = 20;
    p.coupling_tolerance = 1e-4;
    FreeFlight sim(p, wing, std::make_unique<FlightCfd>(wing, p.wing_mass, flight_cfd_check_grid()));
    CheckResult r = momentum_balance("freeflight.momentum_balance.cfd_coarse_strong", sim,
                                     "CFD wings and body on coarse grids (flight_cfd_check_grid)");
    FreeFlight staggered(cfd, wing, std::make_unique<FlightCfd>(wing, cfd.wing_mass, flight_cfd_check_grid()));
    while (!staggered.finished()) staggered.step();
    r.note += strong_against_staggered(sim, staggered);
    return r;
  });
  return rows;
}

}  // namespace flexfly::coupling
