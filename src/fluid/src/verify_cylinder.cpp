// Check 6 (slow): steady flow past a circular cylinder at Re = 40 on an O-grid (span-periodic
// slab): drag coefficient and length of the recirculation bubble behind the cylinder.
// References: Dennis & Chang 1970, J. Fluid Mech. 42:471 (Cd 1.522, L/D 2.345);
// Fornberg 1980, J. Fluid Mech. 98:819 (Cd 1.498, L/D 2.24); Tritton 1959 (experiment).
// Accepted: Cd within 3% of the band 1.52-1.55, L/D in 2.1-2.35 (the spread of the references).
#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "flexfly/fluid/cylinder_case.hpp"
#include "flexfly/fluid/forces.hpp"
#include "flexfly/fluid/solver.hpp"
#include "flexfly/fluid/verify.hpp"

namespace flexfly::fluid {

std::vector<CheckResult> verify_cylinder(const SuiteOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const int ni = opt.full ? 128 : 96, nj = opt.full ? 96 : 64;
  const double span = 0.1, r_far = 25, dr_wall = opt.full ? 0.005 : 0.008;
  FluidSolver solver = cylinder_solver(cylinder_steady_settings(),
                                       cylinder_ogrid(ni, nj, 1, r_far, dr_wall, span), false);
  const auto rep = solver.solve_steady(60000);
  const WallLoads l = wall_loads(solver, Vec3::Zero());
  const double q_area = 0.5 * 1.0 * span;  // (1/2) rho U^2 D span
  const double cd = l.force().x() / q_area, cdp = l.force_pressure.x() / q_area;
  // Wake centreline theta = 0: the cells i = ni-1 and i = 0 straddle it.
  const Block& b = solver.block(0);
  double len = 0;
  for (int j = 0; j + 1 < nj; ++j) {
    const std::size_t a0 = b.cell(ni - 1, j, 0), a1 = b.cell(0, j, 0);
    const std::size_t c0 = b.cell(ni - 1, j + 1, 0), c1 = b.cell(0, j + 1, 0);
    const double u0 = 0.5 * (b.q[kU][a0] + b.q[kU][a1]), u1 = 0.5 * (b.q[kU][c0] + b.q[kU][c1]);
    const double x0 = 0.5 * (b.xc[a0] + b.xc[a1]), x1 = 0.5 * (b.xc[c0] + b.xc[c1]);
    if (u0 < 0 && u1 >= 0) {
      len = x0 + (x1 - x0) * (-u0) / (u1 - u0) - 0.5;
      break;
    }
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string note =
      fmt::format("{}O-grid {} x {} (r_far = {} D, first cell {} D), Re = 40 steady, {} LU-SGS iterations "
                  "(residual drop {:.1e}); Cd = {:.4f} (pressure {:.4f}, viscous {:.4f}), L/D = {:.3f}; {:.0f} s",
                  opt.full ? "" : "coarse: ", ni, nj, r_far, dr_wall, rep.subiterations,
                  rep.residual / rep.residual0, cd, cdp, cd - cdp, len, wall_s);
  const std::string src = "Dennis & Chang 1970 (JFM 42:471); Fornberg 1980 (JFM 98:819)";
  return {check_abs("fluid.cylinder.re40.cd", cd, 1.535, 0.015 + 0.03 * 1.535, src, note),
          check_abs("fluid.cylinder.re40.recirculation_length", len, 2.225, 0.125, src, note)};
}

}  // namespace flexfly::fluid
