// Slow check: the circular cylinder at Re = 100 on an O-grid embedded in a Cartesian background
// (overset, fortified coupling) against the same O-grid resolution as one large single block
// reaching the far field (docs/fluid.md check 6b). Accepted: St and mean Cd within 3% of the
// single-block result. Both runs: same time step, solver, trigger of the asymmetry (the
// cylinder spins for t < 3) and measurement window; St from the upward zero crossings of
// C_l - mean, Cd averaged over whole periods.
#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "flexfly/cfd/overset_flow.hpp"
#include "flexfly/cfd/verify.hpp"
#include "flexfly/core/log.hpp"
#include "flexfly/fluid/cylinder_case.hpp"
#include "flexfly/fluid/forces.hpp"
#include "flexfly/fluid/grid.hpp"
#include "flexfly/overset/background_grid.hpp"

namespace flexfly::cfd {
namespace {

struct Shedding {
  double st = 0, cd = 0, cl_amp = 0;
  int periods = 0;
  double subit = 0, wall = 0;
  std::size_t cells = 0;
};

// Steps `solver` to t_end, measuring on the wall faces of `block` after t_meas.
Shedding shed(fluid::FluidSolver& solver, const std::function<fluid::StepReport()>& step, int block, double span,
              double t_meas, double t_end) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> ts, cl, cd;
  Shedding r;
  int steps = 0;
  while (solver.time() < t_end - 1e-9) {
    r.subit += step().subiterations;
    ++steps;
    if (solver.time() >= t_meas) {
      const auto l = fluid::wall_loads(solver, Vec3::Zero(), [&](int b, fluid::BlockFace) { return b == block; });
      ts.push_back(solver.time());
      cd.push_back(l.force().x() / (0.5 * span));
      cl.push_back(l.force().y() / (0.5 * span));
    }
    if (steps % 200 == 0) log::info("overset cylinder: t = {:.1f}", solver.time());
  }
  r.subit /= steps;
  const fluid::SheddingHistory h = fluid::shedding_history(ts, cl, cd);
  if (h.up.size() >= 3) {
    r.periods = int(h.up.size()) - 1;
    r.st = r.periods / (h.up.back() - h.up.front());
    r.cd = h.cd_mean;
    r.cl_amp = h.cl_amplitude;
  }
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& b : solver.blocks()) r.cells += b.interior_cells();
  return r;
}

}  // namespace

std::vector<CheckResult> verify_overset_cylinder(const SuiteOptions& opt) {
  using overset::FaceKind;
  const int ni = 96, nj_single = 64, nj_inner = 40;
  const double dr_wall = 0.008, t_meas = 100, t_end = opt.full ? 250 : 160;
  // Single block reaching the far field (r = 25 D), one cell across the span.
  const double span1 = 0.1;
  fluid::FluidSolver single = fluid::cylinder_solver(
      fluid::cylinder_shedding_settings(), fluid::cylinder_ogrid(ni, nj_single, 1, 25, dr_wall, span1), true);
  const Shedding s1 = shed(single, [&] { return single.step(); }, 0, span1, t_meas, t_end);

  // O-grid to r = 4 D inside a Cartesian background (uniform 0.25 D core around the cylinder and
  // its near wake, about the O-grid's outer cell size; stretched by 1.2 to 25 D), two cells
  // across the span in both (the donor search works among cell centres).
  const double h = 0.25, span = 2 * h;
  OversetFlow flow(fluid::cylinder_shedding_settings());
  const int cyl = flow.add_block(fluid::cylinder_ogrid(ni, nj_inner, 2, 4.0, dr_wall, span), "cylinder",
                                 {FaceKind::periodic, FaceKind::periodic, FaceKind::wall, FaceKind::overset,
                                  FaceKind::farfield, FaceKind::farfield});
  flow.solver().set_periodic(cyl, 0);
  flow.solver().set_periodic(cyl, 2);
  flow.solver().set_bc(cyl, fluid::jmin, fluid::cylinder_wall(true));
  const std::vector<double> xs = overset::stretched_axis(-5, 12, h, 1.2, 25),
                            ys = overset::stretched_axis(-5, 5, h, 1.2, 25);
  fluid::NodeBox bg;
  bg.ni = int(xs.size()) - 1;
  bg.nj = int(ys.size()) - 1;
  bg.nk = 2;
  for (int k = 0; k <= 2; ++k)
    for (double y : ys)
      for (double x : xs) bg.x.emplace_back(x, y, k * h);
  const int b = flow.add_block(bg, "background", {FaceKind::farfield, FaceKind::farfield, FaceKind::farfield,
                                                  FaceKind::farfield, FaceKind::farfield, FaceKind::farfield});
  flow.solver().set_periodic(b, 2);
  flow.initialise([](const Vec3&) { return fluid::State{0, 1, 0, 0}; });
  log::info("overset cylinder: {}", flow.assembly().report.summary());
  const Shedding s2 = shed(flow.solver(), [&] { return flow.step(); }, cyl, span, t_meas, t_end);

  const std::string note = fmt::format(
      "{}Re 100, dt 0.1, Newton-Krylov, drop 1e-3 or 40 sub-iterations, t = {}..{}; single O-grid {} x {} to 25 D "
      "({} cells): St {:.4f}, Cd {:.4f}, Cl amplitude {:.3f}, {} periods, {:.1f} sub-it/step, {:.0f} s; overset "
      "O-grid {} x {} to 4 D in a {} x {} background ({} cells, orphans {}): St {:.4f}, Cd {:.4f}, Cl amplitude "
      "{:.3f}, {} periods, {:.1f} sub-it/step, {:.0f} s",
      opt.full ? "" : "quick: ", t_meas, t_end, ni, nj_single, s1.cells, s1.st, s1.cd, s1.cl_amp, s1.periods, s1.subit,
      s1.wall, ni, nj_inner, bg.ni, bg.nj, s2.cells, flow.assembly().report.total_orphans, s2.st, s2.cd, s2.cl_amp,
      s2.periods, s2.subit, s2.wall);
  const std::string src = "the same case on a single O-grid to the far field (same resolution at the wall)";
  return {check_rel("overset.flow.cylinder_re100.strouhal_vs_single_block", s2.st, s1.st, 0.03, src, note),
          check_rel("overset.flow.cylinder_re100.mean_cd_vs_single_block", s2.cd, s1.cd, 0.03, src, note)};
}

}  // namespace flexfly::cfd
