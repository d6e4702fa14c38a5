// Dynamics verification: energy conservation of undamped free vibration, observed order of
// the time integrators, a free plate seen from an accelerating, spinning frame, and the
// centrifugal stiffening of a spinning cantilever.
#include <cmath>
#include <numbers>

#include "flexfly/shell/dynamics.hpp"
#include "flexfly/shell/loads.hpp"
#include "flexfly/shell/modes.hpp"
#include "flexfly/shell/static_solver.hpp"
#include "flexfly/shell/verify.hpp"
#include "verify_common.hpp"

namespace flexfly::shell {
namespace {


// Steel-like cantilever strip 1 x 0.1 x 0.01 m clamped at x = 0.
ShellModel cantilever(int nx, bool nonlinear, double width = 0.1, double t = 0.01,
                      double e = 2e11, double nu = 0.3) {
  ShellMesh mesh = rectangle_mesh(1.0, width, nx, 1);
  set_uniform(mesh, t, Material::isotropic(e, nu, 7800));
  ModelOptions o;
  o.nonlinear = nonlinear;
  ShellModel m(mesh, o);
  m.clamp(0);
  m.clamp(nx + 1);
  return m;
}

Modes modes_of(ShellModel& m, int count, const FrameMotion* frame = nullptr) {
  VecX f;
  SpMat k;
  m.internal_force(f, &k);
  if (frame) {
    VecX h = VecX::Zero(m.num_dofs());
    m.add_frame_inertia(*frame, nullptr, h, &k, 1.0, 0.0);
  }
  SpMat ks = SpMat(k.transpose());
  ks = 0.5 * (ks + k);
  m.apply_constraints(ks);
  return lowest_modes(ks, m.mass_matrix(), count);
}

// Free vibration from the first mode shape (exact: A cos(omega_1 t)): the largest tip
// deflection error over one period relative to A, for `steps_per_period` steps.
double mode_error(Integrator scheme, double rho_inf, int steps_per_period) {
  ShellModel m = cantilever(10, false);
  const Modes md = modes_of(m, 1);
  const int tip = 11 + 10;
  const double amp = 1e-3;
  VecX q0 = md.shapes[0] * (amp / md.shapes[0](6 * tip + 2));
  m.apply_increment(q0);
  DynamicOptions o;
  o.scheme = scheme;
  o.rho_inf = rho_inf;
  DynamicSolver ds(m, o);
  ds.initialize(0, {}, {});
  const double period = 2 * std::numbers::pi / md.omega[0], dt = period / steps_per_period;
  double err = 0;
  for (int s = 1; s <= steps_per_period; ++s) {
    ds.step(dt, {}, {});
    err = std::max(err, std::abs(m.displacements()[tip].z() - amp * std::cos(md.omega[0] * s * dt)));
  }
  return err / amp;
}

// Damped free vibration from the first mode shape: the measured modal damping ratio from the
// amplitude after `periods` damped periods (generalised-alpha, rho_inf = 1: no numerical
// damping), and the exact Rayleigh value a / (2 w) + b w / 2.
std::pair<double, double> damping_ratio(int periods, int steps_per_period) {
  ShellModel m = cantilever(10, false);
  const Modes md = modes_of(m, 1);
  const double w = md.omega[0];
  const double a = 0.02 * w, b = 0.01 / w;  // zeta = 0.01 + 0.005
  const double zeta = a / (2 * w) + b * w / 2;
  const int tip = 11 + 10;
  const double amp = 1e-3;
  m.apply_increment(md.shapes[0] * (amp / md.shapes[0](6 * tip + 2)));
  DynamicOptions o;
  o.rho_inf = 1.0;
  o.rayleigh_mass = a;
  o.rayleigh_stiffness = b;
  DynamicSolver ds(m, o);
  ds.initialize(0, {}, {});
  const double wd = w * std::sqrt(1 - zeta * zeta), td = 2 * std::numbers::pi / wd;
  const int steps = periods * steps_per_period;
  for (int s = 0; s < steps; ++s) ds.step(periods * td / steps, {}, {});
  // x(k T_d) = A exp(-zeta w k T_d) exactly for the damped mode started at rest.
  const double ratio = m.displacements()[tip].z() / amp;
  return {-std::log(ratio) / (w * periods * td), zeta};
}

// Energy of undamped free vibration over 100 periods.
CheckResult energy_drift_row() {
  ShellModel m = cantilever(10, false);
  const Modes md = modes_of(m, 1);
  const double period = 2 * std::numbers::pi / md.omega[0];
  const int per = 20, periods = 100;
  // Released from the static deflection under a tip load (mostly mode 1, some higher modes).
  ShellLoads tipload;
  tipload.nodal = VecX::Zero(m.num_dofs());
  tipload.nodal(6 * 10 + 2) = tipload.nodal(6 * 21 + 2) = 500;
  solve_static(m, tipload);
  const auto u0 = m.displacements();
  const auto r0 = m.rotations();
  std::string notes;
  double drift_trap = 0;
  for (int variant = 0; variant < 3; ++variant) {
    m.set_state(u0, r0);
    DynamicOptions o;
    if (variant == 0) o.rho_inf = 1.0;
    if (variant == 2) o.scheme = Integrator::wilson_theta;
    DynamicSolver ds(m, o);
    ds.initialize(0, {}, {});
    const double e0 = m.strain_energy();
    double worst = 0;
    for (int s = 0; s < per * periods; ++s) {
      ds.step(period / per, {}, {});
      worst = std::max(worst, std::abs(ds.kinetic_energy() + m.strain_energy() - e0) / e0);
    }
    const double end = (ds.kinetic_energy() + m.strain_energy()) / e0;
    if (variant == 0) drift_trap = worst;
    notes += fmt::format("{}: E(100 T)/E0 = {:.6f}; ",
                         variant == 0   ? "gen-alpha rho_inf=1"
                         : variant == 1 ? "gen-alpha rho_inf=0.8"
                                        : "Wilson theta=1.4",
                         end);
  }
  return check_max("shell.dynamics.energy_drift_100_periods", drift_trap, 1e-3,
                   "exact: undamped free vibration conserves energy; generalised-alpha "
                   "with rho_inf = 1 is the trapezoidal rule (Chung & Hulbert 1993)",
                   fmt::format("max |E(t) - E0| / E0, cantilever strip 10 x 1 cells, "
                               "T1 / {} steps; ", per) + notes);
}

// Observed order of accuracy on the first mode (exact: cos(omega_1 t)).
void add_order_rows(const SuiteOptions& opt, std::vector<CheckResult>& rows) {
  const int base = opt.full ? 40 : 20;
  for (int variant = 0; variant < 2; ++variant) {
    const Integrator sch = variant == 0 ? Integrator::generalized_alpha : Integrator::wilson_theta;
    const double e1 = mode_error(sch, 0.8, base), e2 = mode_error(sch, 0.8, 2 * base);
    rows.push_back(check_min(variant == 0 ? "shell.dynamics.order.generalized_alpha"
                                          : "shell.dynamics.order.wilson_theta",
                             std::log2(e1 / e2), 1.8,
                             variant == 0 ? "Chung & Hulbert 1993, J. Appl. Mech. 60:371 "
                                            "(second order)"
                                          : "Wilson, Farhoomand & Bathe 1973 (second order)",
                             fmt::format("max tip error over one period of mode 1: {:.3e} "
                                         "(T/{}), {:.3e} (T/{})", e1, base, e2, 2 * base)));
  }
}

// A free plate at rest in inertial space, seen from a frame that accelerates and spins up: its
// relative motion is the inverse rigid motion of the frame (tests h of Eq. 2.7). Returns the
// largest node position error relative to the largest relative displacement.
double free_plate_error(int steps, double tend) {
  ShellMesh mesh = rectangle_mesh(0.2, 0.1, 4, 2);
  for (auto& p : mesh.nodes) p += Vec3(0.05, 0.02, 0.0);
  set_uniform(mesh, 0.002, Material::isotropic(1e9, 0.3, 1000));
  const Vec3 a0(1.0, -0.5, 2.0), alpha(3.0, 1.0, -4.0);
  auto motion = [&](double t) {
    Pose p;
    p.rotation = exp_so3(0.5 * alpha * t * t);
    p.position = 0.5 * a0 * t * t;
    p.velocity = a0 * t;
    p.acceleration = a0;
    p.omega = alpha * t;
    p.alpha = alpha;
    return p;
  };
  ShellModel m(mesh);
  DynamicOptions o;
  o.rho_inf = 1.0;
  DynamicSolver ds(m, o);
  ds.initialize(0, {}, frame_motion(motion(0)));
  for (int s = 1; s <= steps; ++s)
    ds.step(tend / steps, {}, frame_motion(motion(tend * s / steps)));
  const Pose pe = motion(tend);
  double err = 0, disp = 0;
  for (int n = 0; n < m.num_nodes(); ++n) {
    const Vec3 exact = pe.rotation.transpose() * (mesh.nodes[n] - pe.position);
    err = std::max(err, (m.position(n) - exact).norm());
    disp = std::max(disp, (exact - mesh.nodes[n]).norm());
  }
  return err / disp;
}

void add_moving_frame_rows(const SuiteOptions& opt, std::vector<CheckResult>& rows) {
  const double tend = 0.3;
  const int steps = opt.full ? 400 : 100;
  const double e1 = free_plate_error(steps, tend), e2 = free_plate_error(2 * steps, tend);
  const char* src = "exact: a free body at rest, seen from the moving frame (frame rotation "
                    "about a fixed axis, 0.45 rad, and origin acceleration)";
  rows.push_back(check_max("shell.moving_frame.free_plate_error", e1, 1e-3, src,
                           fmt::format("max node position error / max relative displacement, "
                                       "{} steps over {} s", steps, tend)));
  rows.push_back(check_min("shell.moving_frame.free_plate_order", std::log2(e1 / e2), 1.8, src,
                           fmt::format("observed order, errors {:.3e} ({} steps), {:.3e} ({})",
                                       e1, steps, e2, 2 * steps)));
}

// Rayleigh damping: measured modal damping ratio against the exact one.
CheckResult damping_row(const SuiteOptions& opt) {
  const auto [measured, exact] = damping_ratio(5, opt.full ? 200 : 100);
  return check_rel("shell.dynamics.rayleigh_damping_ratio", measured, exact, 0.01,
                   "exact: Rayleigh damping gives mode i the ratio a/(2 w_i) + b w_i/2 "
                   "(Clough & Penzien 1993)",
                   fmt::format("decay of mode 1 over 5 damped periods, {} steps per "
                               "period, generalised-alpha rho_inf = 1",
                               opt.full ? 200 : 100));
}

// Spinning cantilever: first flapwise frequency against the rotating-beam solution.
void add_rotating_beam_rows(const SuiteOptions& opt, std::vector<CheckResult>& rows) {
  const double len = 1, width = 0.05, t = 0.005, e = 7e10, rho = 7800;
  const double scale = std::sqrt(12 * rho * std::pow(len, 4) / (e * t * t));  // sqrt(rho A L^4/EI)
  const std::vector<std::pair<double, double>> cases = {
      {0.0, 3.5160}, {2.0, 4.1373}, {4.0, 5.5850}, {8.0, 9.2568}};
  const int nx = opt.full ? 40 : 20;
  for (const auto& [speed, ref] : cases) {
    ShellModel m = cantilever(nx, true, width, t, e, 0.0);
    FrameMotion fr;
    fr.omega = Vec3(0, 0, speed / scale);
    StaticOptions so;
    so.frame = fr;
    solve_static(m, ShellLoads{}, so);
    const Modes md = modes_of(m, 1, &fr);
    rows.push_back(check_rel(fmt::format("shell.rotating_beam.flap1.speed{}", speed),
                             md.omega[0] * scale, ref, 0.01,
                             "Wright, Smith, Thresher & Wang 1982, J. Appl. Mech. 49:197-202 "
                             "(Frobenius series, hub radius 0); Southwell: w^2 = w0^2 + "
                             "1.193 W^2",
                             fmt::format("nondimensional speed W sqrt(rho A L^4 / EI) = {}, "
                                         "{} x 1 cells, prestressed tangent", speed, nx)));
  }
}

}  // namespace

std::vector<CheckResult> verify_dynamics(const SuiteOptions& opt) {
  std::vector<CheckResult> rows;
  rows.push_back(energy_drift_row());
  add_order_rows(opt, rows);
  add_moving_frame_rows(opt, rows);
  rows.push_back(damping_row(opt));
  add_rotating_beam_rows(opt, rows);
  return rows;
}

}  // namespace flexfly::shell
