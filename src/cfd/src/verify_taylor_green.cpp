// Taylor-Green vortex (Taylor & Green 1937) on overset grids: the periodic box [0, 2 pi]^2 as a
// Cartesian background, with an overlapping block at its centre, against the same background
// alone.
//  - Coincident block (same cells, nodes on the background's nodes): trilinear interpolation is
//    exact injection there, so the overset solution must reproduce the single grid's error (the
//    check of the coupling machinery: hole cutting, fringe, fortified forcing).
//  - Block of 0.8 h cells turned by 30 deg: it must match the single grid "within the
//    discretisation error": its L2 error against the exact solution at most twice the single
//    grid's (the difference of the two no larger than the single grid's own error), and its own
//    convergence at second order. The rows use tri-quadratic donor stencils: with trilinear ones
//    (reported in the note) the interpolation error on the fringe, O(h^2), exceeds the error of
//    the MUSCL scheme, which is third order on this uniform grid, and both rows fail
//    (docs/cfd.md).
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "flexfly/cfd/overset_flow.hpp"
#include "flexfly/cfd/verify.hpp"
#include "flexfly/fluid/grid.hpp"

namespace flexfly::cfd {
namespace {

fluid::State tg_exact(const Vec3& x, double t, double re) {
  const double F = std::exp(-2 * t / re);
  return {-0.25 * (std::cos(2 * x.x()) + std::cos(2 * x.y())) * F * F, -std::cos(x.x()) * std::sin(x.y()) * F,
          std::sin(x.x()) * std::cos(x.y()) * F, 0.0};
}

struct TgRun {
  double err = 0;       // volume-weighted L2 velocity error over computed cells, all blocks
  double subit = 0;     // mean sub-iterations per step
  double defect = 0;    // max |q - q_f| on fringe cells at the end
  double interp = 0;    // RMS trilinear interpolation error of the exact field on the fringe
  std::size_t fringe = 0, holes = 0;
};

enum class Overlap { none, coincident, rotated };

TgRun run(int n, Overlap overlap, double re, double t_end, const overset::OversetSettings& os = {}) {
  using overset::FaceKind;
  const double L = 2 * std::numbers::pi, h = L / n;
  fluid::FluidSettings fs;
  fs.reynolds = re;
  fs.dt = t_end / std::ceil(t_end / (0.5 * h));
  fs.cfl = 1e3;
  fs.beta = 10;
  fs.max_subiterations = 80;
  fs.residual_drop = 1e-4;
  fs.residual_abs = 0;
  OversetFlowSettings ofs;
  ofs.assembly = os;
  OversetFlow flow(fs, ofs);
  // Two cell layers across the span: the donor search works among cell centres, which needs two.
  const std::array<FaceKind, 6> physical{FaceKind::farfield, FaceKind::farfield, FaceKind::farfield,
                                         FaceKind::farfield, FaceKind::farfield, FaceKind::farfield};
  flow.add_block(fluid::cartesian_grid(n, n, 2, Vec3::Zero(), Vec3(L, L, 2 * h)), "background", physical);
  for (int d = 0; d < 3; ++d) flow.solver().set_periodic(0, d);
  if (overlap != Overlap::none) {
    // Rotated: a square of side 0.4 L about the centre, cells 0.8 h, turned 30 deg about z.
    // Coincident: the middle half of the background (n even), the same nodes.
    const bool rot = overlap == Overlap::rotated;
    const int m = rot ? int(std::lround(0.4 * L / (0.8 * h))) : n / 2;
    const double a = rot ? 0.2 * L : 0.25 * L;
    const Mat3 R = rot_z(rot ? std::numbers::pi / 6 : 0.0);
    const Vec3 c(std::numbers::pi, std::numbers::pi, 0);
    fluid::NodeBox g = fluid::cartesian_grid(m, m, 2, Vec3(-a, -a, 0), Vec3(a, a, 2 * h));
    for (Vec3& x : g.x) x = c + R * Vec3(x.x(), x.y(), 0) + Vec3(0, 0, x.z());
    const int b = flow.add_block(g, "rotated", {FaceKind::overset, FaceKind::overset, FaceKind::overset,
                                                FaceKind::overset, FaceKind::farfield, FaceKind::farfield});
    flow.solver().set_periodic(b, 2);
  }
  flow.initialise([&](const Vec3& x) { return tg_exact(x, 0, re); });
  const int steps = int(std::lround(t_end / fs.dt));
  TgRun r;
  for (int s = 0; s < steps; ++s) r.subit += flow.step().subiterations;
  r.subit /= steps;
  double err = 0, vol = 0;
  for (const fluid::Block& b : flow.solver().blocks())
    for (int k = 0; k < b.nk; ++k)
      for (int j = 0; j < b.nj; ++j)
        for (int i = 0; i < b.ni; ++i) {
          const std::size_t c = b.cell(i, j, k);
          if (b.iblank[c] == -1) ++r.fringe;
          if (b.iblank[c] == 0) ++r.holes;
          if (b.iblank[c] != 1) continue;
          const fluid::State e = tg_exact(b.cell_centre(i, j, k), flow.solver().time(), re);
          err += b.vol[c] * (std::pow(b.q[fluid::kU][c] - e[1], 2) + std::pow(b.q[fluid::kV][c] - e[2], 2));
          vol += b.vol[c];
        }
  r.err = std::sqrt(err / vol);
  r.defect = flow.max_fringe_defect();
  r.interp = flow.interpolation_error([&](const Vec3& x) { return tg_exact(x, flow.solver().time(), re); }).first;
  return r;
}

}  // namespace

std::vector<CheckResult> verify_overset_taylor_green(const SuiteOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const double re = 10, t_end = 1.0;
  const int n1 = opt.full ? 32 : 16, n2 = 2 * n1;
  const TgRun s1 = run(n1, Overlap::none, re, t_end), s2 = run(n2, Overlap::none, re, t_end);
  const TgRun c1 = run(n1, Overlap::coincident, re, t_end);
  overset::OversetSettings quad;
  quad.interpolation = overset::Interpolation::triquadratic;
  const TgRun o1 = run(n1, Overlap::rotated, re, t_end, quad), o2 = run(n2, Overlap::rotated, re, t_end, quad);
  const TgRun l2 = run(n2, Overlap::rotated, re, t_end);
  const double ratio = o2.err / s2.err;
  const double order = std::log(o1.err / o2.err) / std::log(2.0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string note = fmt::format(
      "{}Re {}, t = 0..{}, dt = h/2; background {}^2 and {}^2, overlapping block cells 0.8 h turned 30 deg; "
      "L2 velocity errors single {:.3e} / {:.3e}, coincident block {:.3e}, rotated block (tri-quadratic donors) {:.3e} / {:.3e}; rotated: fringe {} / holes {} "
      "(fine), |q - q_f| on fringe {:.1e}, RMS interpolation error of the exact field on the fringe {:.2e} / {:.2e}; with trilinear donors on the fine level: L2 error {:.3e} "
      "(ratio {:.2f}), RMS interpolation error {:.2e}; sub-iterations per step single {:.1f}, overset {:.1f}; {:.1f} s",
      opt.full ? "" : "quick: ", re, t_end, n1, n2, s1.err, s2.err, c1.err, o1.err, o2.err, o2.fringe, o2.holes, o2.defect, o1.interp, o2.interp,
      l2.err, l2.err / s2.err, l2.interp, s2.subit, o2.subit, wall);
  const std::string src = "exact solution, Taylor & Green 1937; overset against the single grid";
  return {check_rel("overset.flow.taylor_green.coincident_block_error_vs_single_grid", c1.err / s1.err, 1.0, 0.01,
                    src + " (exact injection on coincident nodes)", note),
          check_max("overset.flow.taylor_green.rotated_block_error_ratio_to_single_grid", ratio, 2.0, src, note),
          check_min("overset.flow.taylor_green.rotated_block_order_velocity_L2", order, 1.8, src, note)};
}

}  // namespace flexfly::cfd
