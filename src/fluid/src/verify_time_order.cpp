// Observed temporal order of the dual-time scheme's BDF2, with a constant step and with a
// variable one (steps alternating h and 2 h: ratios 2 and 1/2, the variable-step coefficients of
// time_scheme.hpp). Stokes' second problem on a fixed grid (verify_stokes.cpp), started from its
// exact periodic state; three step sizes, each half the last; the order from the differences of
// the velocity profiles at the end time (self-convergence: the spatial error, the same in all
// three runs, cancels; the sub-iterations are converged far below the differences).
#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "flexfly/fluid/solver.hpp"
#include "flexfly/fluid/verify.hpp"
#include "verify_cases.hpp"

namespace flexfly::fluid {
namespace {

// u at the cell centres at t_end; steps of h (constant) or alternating h, 2 h.
std::vector<double> stokes_profile(double h, int pairs, bool variable, double& subit) {
  const double re = 200, omega = 1.0, k = std::sqrt(omega * re / 2);
  const int nj = 32;
  FluidSettings s;
  s.reynolds = re;
  s.dt = h;
  s.beta = 1.0;
  s.cfl = 1e3;
  s.max_subiterations = 200;
  s.krylov_dim = 30;
  s.residual_drop = 1e-10;
  s.residual_abs = 1e-12;
  FluidSolver solver = stokes_layer(s, nj, 10 / k, omega);
  solver.initialise([&](const Vec3& x) { return State{0, std::exp(-k * x.y()) * std::cos(-k * x.y()), 0, 0}; });
  subit = 0;
  for (int n = 0; n < 2 * pairs; ++n) {
    // Constant: 3 h / 2 per step, the same end time 3 h pairs.
    solver.set_time_step(variable ? (n % 2 == 0 ? h : 2 * h) : 1.5 * h);
    subit += solver.step().subiterations;
  }
  subit /= 2 * pairs;
  const Block& b = solver.block(0);
  std::vector<double> u(static_cast<std::size_t>(nj));
  for (int j = 0; j < nj; ++j) u[std::size_t(j)] = b.q[kU][b.cell(0, j, 0)];
  return u;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t n = 0; n < a.size(); ++n) m = std::max(m, std::abs(a[n] - b[n]));
  return m;
}

}  // namespace

std::vector<CheckResult> verify_time_order(const SuiteOptions& opt) {
  const double t_end = 3.0;  // about half a wall period (2 pi)
  const int pairs0 = 12;     // pairs of steps on the coarsest level: h = t_end / (3 pairs)
  std::vector<CheckResult> rows;
  for (const bool variable : {false, true}) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::vector<double>> u;
    double subit = 0, last = 0;
    for (int level = 0; level < 3; ++level) {
      const int pairs = pairs0 << level;
      u.push_back(stokes_profile(t_end / (3 * pairs), pairs, variable, last));
      subit = std::max(subit, last);
    }
    const double e1 = max_difference(u[0], u[1]), e2 = max_difference(u[1], u[2]);
    const double order = std::log2(e1 / e2);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string note = fmt::format(
        "{}Stokes' second problem (Re 200, 32 cells), exact periodic start, t = 0..{}; {} on three levels "
        "({}, {}, {} steps); max |u_h - u_h/2| = {:.3e}, |u_h/2 - u_h/4| = {:.3e}; up to {:.1f} sub-it/step; {:.1f} s",
        opt.full ? "" : "quick: ", t_end, variable ? "steps alternating h, 2 h" : "constant steps", 2 * pairs0,
        4 * pairs0, 8 * pairs0, e1, e2, subit, wall);
    rows.push_back(check_min(variable ? "fluid.time.bdf2_variable_step.observed_order" : "fluid.time.bdf2.observed_order",
                             order, 1.9, "BDF2 is second order on variable steps (Hairer, Norsett & Wanner I, III.5)",
                             note));
  }
  return rows;
}

}  // namespace flexfly::fluid
