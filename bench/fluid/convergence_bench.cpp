// Convergence of the dual-time steps: work units per step, residual drop reached and wall time
// per step on the cylinder O-grid of the CylinderRe100 check (96 x 64, far field at 25 D,
// dt 0.1, drop 1e-3 or 40 units), for each preconditioner sweep: point LU-SGS or the lines
// normal to the wall, with and without the coarse-grid correction. The statistics are over the
// steps after `t_skip` (the start-up transient of the impulsive start), and so are the Strouhal
// number, mean C_d and C_l amplitude where that window holds three shedding periods or more
// (the CylinderRe100 check measures t = 150..210). Prints a table.
//   flexfly_fluid_convergence_bench [t_end=40] [t_skip=20] [cap=40] [rows=0123]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "flexfly/fluid/cylinder_case.hpp"
#include "flexfly/fluid/forces.hpp"

using namespace flexfly;
using namespace flexfly::fluid;

namespace {

struct Row {
  const char* name;
  bool lines;
  int levels;
};

void run(const Row& row, double t_end, double t_skip, int cap) {
  FluidSettings s = cylinder_shedding_settings();
  s.line_implicit = row.lines;
  s.coarse_levels = row.levels;
  s.max_subiterations = cap;
  FluidSolver solver = cylinder_solver(s, cylinder_ogrid(96, 64, 1, 25, 0.008, 0.1), true);
  int steps = 0, units = 0, converged = 0;
  double log_drop = 0, worst = 0, seconds = 0;
  std::vector<double> ts, cl, cd;
  while (solver.time() < t_end - 1e-9) {
    const auto t0 = std::chrono::steady_clock::now();
    const StepReport r = solver.step();
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (solver.time() <= t_skip + 1e-9) continue;
    ++steps;
    units += r.subiterations;
    converged += r.converged;
    const double drop = r.residual / r.residual0;
    log_drop += std::log10(drop);
    worst = std::max(worst, drop);
    seconds += dt;
    const Vec3 f = wall_loads(solver, Vec3::Zero()).force() / (0.5 * 0.1);
    ts.push_back(solver.time());
    cd.push_back(f.x());
    cl.push_back(f.y());
  }
  const SheddingHistory sh = shedding_history(ts, cl, cd);
  const double st = sh.up.size() >= 3 ? double(sh.up.size() - 1) / (sh.up.back() - sh.up.front()) : 0;
  std::printf("| %s | %.1f | %.1e | %.1e | %d / %d | %.1f | %.3f | %.4f | %.4f | %.3f |\n", row.name,
              double(units) / steps, std::pow(10.0, log_drop / steps), worst, converged, steps,
              1e3 * seconds / steps, 1e6 * seconds / units / 6144.0, st, sh.cd_mean, sh.cl_amplitude);
}

}  // namespace

int main(int argc, char** argv) {
  const double t_end = argc > 1 ? std::atof(argv[1]) : 40;
  const double t_skip = argc > 2 ? std::atof(argv[2]) : 20;
  const int cap = argc > 3 ? std::atoi(argv[3]) : 40;
  const std::string rows = argc > 4 ? argv[4] : "0123";
  std::printf("cylinder O-grid 96 x 64, Re 100, dt 0.1, drop 1e-3 or %d units; steps with t in (%g, %g]\n\n", cap,
              t_skip, t_end);
  std::printf("| sweep | units per step | mean drop | worst drop | converged | ms per step | us per cell per unit "
              "| St | mean C_d | C_l amplitude |\n|---|---|---|---|---|---|---|---|---|---|\n");
  const Row all[] = {{"point LU-SGS", false, 0},
                     {"lines normal to the wall", true, 0},
                     {"point LU-SGS + 3 coarse levels", false, 3},
                     {"lines + 3 coarse levels", true, 3}};
  for (char r : rows)
    if (r >= '0' && r <= '3') run(all[r - '0'], t_end, t_skip, cap);
  return 0;
}
