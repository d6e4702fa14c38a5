#include <gtest/gtest.h>

#include <cmath>

#include "../src/block4.hpp"
#include "../src/line_relaxation.hpp"
#include "../src/stencil.hpp"
#include "flexfly/fluid/grid.hpp"
#include "flexfly/fluid/solver.hpp"

using namespace flexfly;
using namespace flexfly::fluid;

namespace {

// A channel of height 1 stretched towards its wall at y = 0 (first cell 1.5e-3 of the height,
// aspect ratio ~40 there), periodic in x and z, the wall moving at u = 1, far field at y = 1.
FluidSolver wall_channel(int ni, int nj, bool lines) {
  FluidSettings s;
  s.reynolds = 500;
  s.dt = 0.05;
  s.beta = 5;
  s.cfl = 1e3;
  s.krylov_dim = 20;
  s.line_implicit = lines;
  s.max_subiterations = 2000;
  s.residual_drop = 1e-12;
  s.residual_abs = 0;
  FluidSolver solver(s);
  const NodeBox g = mapped_grid(cartesian_grid(ni, nj, 1, Vec3::Zero(), Vec3(1, 1, 0.1)), [](const Vec3& x) {
    return Vec3(x.x() + 0.05 * std::sin(2 * std::numbers::pi * x.x()) * x.y(), cluster_low(x.y(), 4.0), x.z());
  });
  solver.add_block(g, "channel");
  solver.set_periodic(0, 0);
  solver.set_periodic(0, 2);
  BoundaryCondition wall;
  wall.type = BcType::wall;
  wall.wall_velocity = [](const Vec3&, double) { return Vec3(1, 0, 0); };
  solver.set_bc(0, jmin, wall);
  solver.initialise([](const Vec3& x) { return State{0, 0.1 * std::sin(2 * std::numbers::pi * x.x()), 0, 0}; });
  return solver;
}

}  // namespace

// On a block one cell wide across its lines the sweep has no transverse couplings, so it is
// the exact solve of the block-tridiagonal line system: D dq_c + O_lo dq_lo + O_up dq_up = -R_c
// on every cell, with the blocks of the LU-SGS operator.
TEST(LineRelaxation, SolvesTheLineSystemExactly) {
  FluidSolver solver = wall_channel(1, 24, true);
  solver.step();  // a state with flow, radii and residual of the last sub-iteration
  Block& b = solver.block(0);
  ASSERT_EQ(wall_normal_direction(b), 1);
  const FluidSettings& s = solver.settings();
  const TimeContext tc{2, s.dt, bdf_coefficients(2, s.dt, s.dt)};
  compute_residual(b, s, tc);
  LineFactors lf;
  build_line_factors(b, s, tc, 1, lf);
  line_sgs_solve(b, s, lf);
  const double tau_fac = 1 + 1 / s.cfl, time_fac = tc.bdf.a0 / tc.dt;
  double worst = 0, scale = 0;
  for (int j = 0; j < b.nj; ++j) {
    const std::size_t c = b.cell(0, j, 0);
    double y[4];
    const double dp = lusgs_diagonal(b, c, tau_fac), du = dp + time_fac * b.vol[c];
    for (int a = 0; a < kVars; ++a) y[a] = (a == kP ? dp : du) * b.dq[a][c] + b.res[a][c];
    // y += O dq_nb for the neighbour nb across face f with outward area vector sg S_f.
    auto add_neighbour = [&](std::size_t nb, std::size_t f, double sg) {
      const M4 o = neighbour_block(load(b.q, nb), sg * b.sx[1][f], sg * b.sy[1][f], sg * b.sz[1][f], sg * b.wf[1][f],
                                   b.rad[1][f], s.beta);
      for (int r = 0; r < 4; ++r)
        for (int a = 0; a < kVars; ++a) y[r] += o[std::size_t(4 * r + a)] * b.dq[a][nb];
    };
    const std::size_t st = std::size_t(b.stride(1));
    if (j > 0) add_neighbour(c - st, c, -1.0);
    if (j < b.nj - 1) add_neighbour(c + st, c + st, 1.0);
    for (int a = 0; a < kVars; ++a) {
      worst = std::max(worst, std::abs(y[a]));
      scale = std::max(scale, std::abs(b.res[a][c]));
    }
  }
  ASSERT_GT(scale, 0);
  EXPECT_LT(worst, 1e-12 * scale);
}

// On the stretched wall grid the line sweep converges a step to the same solution as the point
// sweep, in fewer GMRES iterations.
TEST(LineRelaxation, ConvergesAStretchedWallStepInFewerUnits) {
  FluidSolver point = wall_channel(16, 32, false), line = wall_channel(16, 32, true);
  const StepReport rp = point.step(), rl = line.step();
  ASSERT_TRUE(rp.converged);
  ASSERT_TRUE(rl.converged);
  const Block &a = point.block(0), &b = line.block(0);
  double du = 0, umax = 0;
  for (int j = 0; j < a.nj; ++j)
    for (int i = 0; i < a.ni; ++i) {
      const std::size_t c = a.cell(i, j, 0);
      du = std::max({du, std::abs(a.q[kU][c] - b.q[kU][c]), std::abs(a.q[kV][c] - b.q[kV][c])});
      umax = std::max(umax, std::abs(a.q[kU][c]));
    }
  EXPECT_LT(du, 1e-7 * umax);
  EXPECT_LT(rl.subiterations, rp.subiterations) << "line " << rl.subiterations << ", point " << rp.subiterations;
}
