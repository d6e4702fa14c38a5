// Wall shear of a laminar boundary layer: the steady flow along a flat plate at zero incidence
// against Blasius's similarity solution (Blasius 1908; Schlichting & Gersten, Boundary-Layer
// Theory, 9th ed., ch. 6): local skin friction c_f = 0.664 / sqrt(Re_x), so the friction force
// on the plate between x0 and x1 (per unit span, rho = U = 1, plate from x = 0) is
// 0.664 (sqrt(x1) - sqrt(x0)) / sqrt(Re). The window [0.5, 1] keeps away from the leading edge,
// where the boundary-layer approximation fails and the second-order correction of the drag
// (Imai 1957) comes from; away from it the local friction has no second-order correction.
//
// Four blocks along x, one cell thick in z (periodic): free stream over a symmetry plane
// upstream (-2..0), the plate in three blocks (0..0.5, 0.5..1 measured, 1..1.25 a buffer before
// the outflow), 1:1 interfaces; far field at the inlet, characteristic condition above (y = 4)
// and at the outlet. The inlet and the top are far because the plate's displacement pushes the
// flow out: with the inlet at x = -0.5 and the top at y = 1 the friction read 2.8 % high.
#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "flexfly/fluid/forces.hpp"
#include "flexfly/fluid/grid.hpp"
#include "flexfly/fluid/solver.hpp"
#include "flexfly/fluid/verify.hpp"

namespace flexfly::fluid {
namespace {

// Nodes of one block: x from the map xs(s), y clustered to the wall, one cell in z.
NodeBox plate_block(int ni, int nj, double dz, double height, double y_cluster,
                    const std::function<double(double)>& xs) {
  NodeBox g;
  g.ni = ni;
  g.nj = nj;
  g.nk = 1;
  g.x.resize(std::size_t((ni + 1) * (nj + 1) * 2));
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= nj; ++j)
      for (int i = 0; i <= ni; ++i)
        g.at(i, j, k) = Vec3(xs(double(i) / ni), height * cluster_low(double(j) / nj, y_cluster), k * dz);
  return g;
}

struct PlateResult {
  double friction = 0;  // on the plate between x = 0.5 and 1, per unit span
  double first_spacing = 0;  // wall-normal size of the first cell
  int iterations = 0;
  double residual_drop = 0;
};

PlateResult run_flat_plate(double re, int scale) {
  FluidSettings s;
  s.steady = true;
  s.reynolds = re;
  s.beta = 1;
  s.cfl = 1e3;
  s.residual_drop = 1e-7;
  s.residual_abs = 0;
  s.krylov_dim = 30;
  s.freestream_velocity = Vec3(1, 0, 0);
  FluidSolver solver(s);
  const double dz = 0.02, height = 4.0, upstream = 2.0, y_cluster = 4.5;
  const int nj = 32 * scale;
  // Spacing clustered at the leading edge from both sides; uniform over the measured block.
  const int n_up = 12 * scale, n_a = 32 * scale, n_b = 16 * scale, n_c = 8 * scale;
  const double lead = 2.5;
  const int up = solver.add_block(
      plate_block(n_up, nj, dz, height, y_cluster, [&](double t) { return -upstream * cluster_low(1 - t, lead); }),
      "upstream");
  const int a = solver.add_block(
      plate_block(n_a, nj, dz, height, y_cluster, [&](double t) { return 0.5 * cluster_low(t, lead); }), "plate_a");
  const int b =
      solver.add_block(plate_block(n_b, nj, dz, height, y_cluster, [](double t) { return 0.5 + 0.5 * t; }), "plate_b");
  const int c =
      solver.add_block(plate_block(n_c, nj, dz, height, y_cluster, [](double t) { return 1.0 + 0.25 * t; }), "buffer");
  BoundaryCondition wall, symmetry, outflow;
  wall.type = BcType::wall;
  symmetry.type = BcType::symmetry;
  outflow.type = BcType::characteristic;
  solver.set_bc(up, jmin, symmetry);
  for (int blk : {a, b, c}) solver.set_bc(blk, jmin, wall);
  for (int blk : {up, a, b, c}) {
    solver.set_bc(blk, jmax, outflow);
    solver.set_periodic(blk, 2);
  }
  solver.set_bc(c, imax, outflow);
  solver.connect(up, imax, a);
  solver.connect(a, imax, b);
  solver.connect(b, imax, c);
  solver.initialise([](const Vec3&) { return State{0, 1, 0, 0}; });
  const auto rep = solver.solve_steady(4000 * scale);
  PlateResult r;
  r.iterations = rep.subiterations;
  r.residual_drop = rep.residual / rep.residual0;
  const WallLoads L = wall_loads(solver, Vec3::Zero(), [&](int blk, BlockFace) { return blk == b; });
  r.friction = L.force_viscous.x() / dz;
  r.first_spacing = height * cluster_low(1.0 / nj, y_cluster);
  return r;
}

}  // namespace

std::vector<CheckResult> verify_flat_plate(const SuiteOptions& opt) {
  const double re = 1e4;
  const double blasius = 0.664 * (1 - std::sqrt(0.5)) / std::sqrt(re);
  const std::string src = "exact (boundary-layer limit): Blasius 1908, c_f = 0.664/sqrt(Re_x); Schlichting & Gersten, "
                          "Boundary-Layer Theory, ch. 6";
  std::vector<CheckResult> rows;
  const int scale = opt.full ? 2 : 1;
  const auto t0 = std::chrono::steady_clock::now();
  const PlateResult r = run_flat_plate(re, scale);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string note = fmt::format(
      "{}Re = 1e4, plate friction over x = 0.5..1 per unit span {:.5e} (Blasius {:.5e}); {} x {} cells on the "
      "plate and its buffer, first wall spacing {:.1e}; steady, {} sub-iterations (Newton-Krylov), residual drop "
      "{:.1e}; {:.1f} s",
      opt.full ? "" : "quick: ", r.friction, blasius, 56 * scale, 32 * scale, r.first_spacing,
      r.iterations, r.residual_drop, wall);
  rows.push_back(check_rel("fluid.flat_plate.re1e4.friction_x05_to_1", r.friction, blasius, 0.02, src, note));
  return rows;
}

}  // namespace flexfly::fluid
