// Check 5: Stokes' second problem (Stokes 1851; e.g. Schlichting, Boundary-Layer Theory,
// ch. 5): a plane wall oscillating in its plane, u_w = U cos(omega t), drives
// u(y, t) = U exp(-k y) cos(omega t - k y), k = sqrt(omega Re / 2) (non-dimensional nu = 1/Re).
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include <Eigen/Dense>

#include "flexfly/fluid/solver.hpp"
#include "flexfly/fluid/verify.hpp"
#include "verify_cases.hpp"

namespace flexfly::fluid {

FluidSolver stokes_layer(const FluidSettings& s, int nj, double ly, double omega) {
  FluidSolver solver(s);
  // One cell across x and z (periodic), clustered to the wall in y.
  const double dx = 0.05 * ly;
  NodeBox g{1, nj, 1, {}};
  g.x.resize(std::size_t(2 * (nj + 1) * 2));
  for (int kk = 0; kk <= 1; ++kk)
    for (int j = 0; j <= nj; ++j)
      for (int i = 0; i <= 1; ++i) g.at(i, j, kk) = Vec3(i * dx, ly * cluster_low(double(j) / nj, 1.5), kk * dx);
  solver.add_block(g, "stokes");
  solver.set_periodic(0, 0);
  solver.set_periodic(0, 2);
  BoundaryCondition wall;
  wall.type = BcType::wall;
  wall.wall_velocity = [=](const Vec3&, double t) { return Vec3(std::cos(omega * t), 0, 0); };
  solver.set_bc(0, jmin, wall);
  BoundaryCondition top;
  top.type = BcType::symmetry;
  solver.set_bc(0, jmax, top);
  return solver;
}

std::vector<CheckResult> verify_stokes(const SuiteOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const double re = 200, omega = 1.0, k = std::sqrt(omega * re / 2), delta = 1 / k;
  const double period = 2 * std::numbers::pi / omega;
  const int nj = opt.full ? 96 : 48, steps_per_period = opt.full ? 200 : 100;
  const double ly = 10 * delta;
  FluidSettings s;
  s.reynolds = re;
  s.dt = period / steps_per_period;
  s.beta = 1.0;
  s.cfl = 1e3;
  s.max_subiterations = 100;
  s.krylov_dim = 30;
  s.residual_drop = 1e-5;
  s.residual_abs = 1e-9;
  FluidSolver solver = stokes_layer(s, nj, ly, omega);
  auto exact = [=](double y, double t) { return std::exp(-k * y) * std::cos(omega * t - k * y); };
  // Start on the periodic state, so that no start-up transient has to decay.
  solver.initialise([&](const Vec3& x) { return State{0, exact(x.y(), 0), 0, 0}; });
  const std::vector<double> depths = {0.5 * delta, delta, 2 * delta};
  // Least-squares fit u = a cos(omega t) + b sin(omega t) over the second period.
  std::vector<Eigen::Matrix2d> A(depths.size(), Eigen::Matrix2d::Zero());
  std::vector<Eigen::Vector2d> rhs(depths.size(), Eigen::Vector2d::Zero());
  const Block& b = solver.block(0);
  const int total = 2 * steps_per_period;
  double subit = 0;
  for (int st = 1; st <= total; ++st) {
    subit += solver.step().subiterations;
    if (st <= steps_per_period) continue;
    const double t = solver.time();
    const Eigen::Vector2d basis(std::cos(omega * t), std::sin(omega * t));
    for (std::size_t m = 0; m < depths.size(); ++m) {
      // Linear interpolation between cell centres.
      int j = 0;
      while (j + 1 < nj && b.yc[b.cell(0, j + 1, 0)] < depths[m]) ++j;
      const double y0 = b.yc[b.cell(0, j, 0)], y1 = b.yc[b.cell(0, j + 1, 0)];
      const double th = (depths[m] - y0) / (y1 - y0);
      const double uu = (1 - th) * b.q[kU][b.cell(0, j, 0)] + th * b.q[kU][b.cell(0, j + 1, 0)];
      A[m] += basis * basis.transpose();
      rhs[m] += basis * uu;
    }
  }
  const double wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<CheckResult> rows;
  const std::string src = "exact solution, Stokes 1851 (Schlichting, Boundary-Layer Theory, ch. 5)";
  const char* names[3] = {"half_delta", "delta", "two_delta"};
  for (std::size_t m = 0; m < depths.size(); ++m) {
    const Eigen::Vector2d ab = A[m].ldlt().solve(rhs[m]);
    const double amp = ab.norm(), phase = std::atan2(ab[1], ab[0]);  // u = amp cos(omega t - phase)
    const double ye = depths[m];
    const std::string note = fmt::format(
        "{}Re = {}, omega = 1, delta = {:.3f}, {} cells over 10 delta (clustered), {} steps/period ({:.1f} sub-it/step), fit "
        "over the second period; y = {:.3f}: amplitude {:.5f} (exact {:.5f}), phase lag {:.5f} (exact {:.5f}); {:.1f} s",
        opt.full ? "" : "quick: ", re, delta, nj, steps_per_period, subit / total, ye, amp, std::exp(-k * ye), phase, k * ye,
        wall_time);
    rows.push_back(check_rel(fmt::format("fluid.stokes2.{}.amplitude", names[m]), amp, std::exp(-k * ye), 0.02,
                             src, note));
    rows.push_back(check_rel(fmt::format("fluid.stokes2.{}.phase_lag", names[m]), phase, k * ye, 0.02, src, note));
  }
  return rows;
}

}  // namespace flexfly::fluid
