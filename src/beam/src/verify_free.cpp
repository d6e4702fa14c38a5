// A free beam thrown with spin keeps its momenta and energy; under gravity its centre
// of mass falls at g.
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "flexfly/beam/dynamics.hpp"
#include "flexfly/beam/measures.hpp"
#include "flexfly/beam/verify.hpp"

namespace flexfly::beam {

namespace {

Model free_beam(int n) {
  Model m;
  const Section s = rectangular_section(1e8, 4e7, 0.02, 0.01);
  add_line(m, Vec3::Zero(), Vec3(1.0, 0.2, -0.1), n, s, Vec3::UnitZ());
  lump_element_masses(m, 1000);
  return m;
}

struct Drift {
  double p = 0, L = 0, energy = 0, max_strain_fraction = 0;
};

Drift run(const Model& m, Scheme scheme, int steps, double h) {
  DynamicsOptions o;
  o.scheme = scheme;
  o.tolerance = 1e-12;
  const Dynamics dyn(m, o);
  State s = initial_state(dyn.model());
  set_rigid_velocity(s, Vec3(1.0, -0.5, 2.0), Vec3(1.5, -4.0, 9.0), centre_of_mass(m, s));
  // Plus a bending velocity, so that the throw also carries a vibration of a few per cent of the
  // energy.
  const int n = static_cast<int>(s.nodes.size()) - 1;
  for (int k = 0; k <= n; ++k) s.nodes[k].v.z() += std::cos(2 * std::numbers::pi * k / n);
  const Loads none = Loads::none(m.nodes.size());
  dyn.initialize(s, none);
  const Vec3 p0 = linear_momentum(m, s), L0 = angular_momentum(m, s);
  const double e0 = kinetic_energy(m, s) + dyn.strain_energy(s);
  Drift d;
  for (int k = 0; k < steps; ++k) {
    dyn.step(s, h, none);
    const double u = dyn.strain_energy(s);
    d.p = std::max(d.p, (linear_momentum(m, s) - p0).norm() / p0.norm());
    d.L = std::max(d.L, (angular_momentum(m, s) - L0).norm() / L0.norm());
    d.energy = std::max(d.energy, std::abs(kinetic_energy(m, s) + u - e0) / e0);
    d.max_strain_fraction = std::max(d.max_strain_fraction, u / e0);
  }
  return d;
}

}  // namespace

std::vector<CheckResult> verify_free_flight(bool full) {
  const int n = full ? 20 : 10;
  const int steps = 1000;
  const double h = full ? 5e-4 : 1e-3;
  const Model m = free_beam(n);
  const Drift d = run(m, Scheme::midpoint, steps, h);
  const std::string note =
      fmt::format("{} elements, {} steps of {} s, midpoint scheme; strain energy reached {:.2g} of "
                  "the total", n, steps, h, d.max_strain_fraction);
  const std::string src = "exact: no external load (Simo & Wong 1991, IJNME 31:19)";
  std::vector<CheckResult> out = {
      check_max("beam.free.linear_momentum_drift", d.p, 1e-8, src, note),
      check_max("beam.free.angular_momentum_drift", d.L, 1e-8, src, note),
      check_max("beam.free.energy_drift", d.energy, 5e-3, src, note)};
  // The thesis's Newmark scheme on the same throw: linear momentum and energy are asserted the
  // same way; its angular momentum is not conserved (forces at t(n+1)) and is only reported.
  const Drift dn = run(m, Scheme::newmark, steps, h);
  const std::string note_n = fmt::format("{} elements, {} steps of {} s, Newmark beta=1/4 "
                                         "gamma=1/2 (thesis scheme); its angular momentum drifts "
                                         "by {:.2g} (not asserted)", n, steps, h, dn.L);
  out.push_back(check_max("beam.free.newmark.linear_momentum_drift", dn.p, 1e-8, src, note_n));
  out.push_back(check_max("beam.free.newmark.energy_drift", dn.energy, 5e-3, src, note_n));

  // Free fall: the centre of mass of the spinning, vibrating beam accelerates at g.
  for (Scheme scheme : {Scheme::newmark, Scheme::midpoint}) {
    DynamicsOptions o;
    o.scheme = scheme;
    o.tolerance = 1e-12;
    const Dynamics dyn(m, o);
    State s = initial_state(dyn.model());
    set_rigid_velocity(s, Vec3(0.3, 0, 1.0), Vec3(0, 2.0, 5.0), centre_of_mass(m, s));
    Loads g = Loads::none(m.nodes.size());
    g.gravity = Vec3(0, 0, -9.81);
    dyn.initialize(s, g);
    const Vec3 c0 = centre_of_mass(m, s), v0 = centre_of_mass_velocity(m, s);
    const int k = 200;
    for (int i = 0; i < k; ++i) dyn.step(s, h, g);
    const double t = s.time;
    const double g_num = -2 * (centre_of_mass(m, s).z() - c0.z() - v0.z() * t) / (t * t);
    const char* name = scheme == Scheme::newmark ? "newmark" : "midpoint";
    out.push_back(check_rel(fmt::format("beam.free.fall_acceleration.{}", name), g_num, 9.81, 1e-9,
                            "exact: uniform gravity, no other load",
                            fmt::format("{} steps of {} s, spinning beam", k, h)));
  }
  return out;
}

}  // namespace flexfly::beam
