// Check 4: 2-D Taylor-Green vortex (Taylor & Green 1937, Proc. R. Soc. A 158:499), an exact
// unsteady solution on the periodic box [0, 2 pi]^2: u = -cos x sin y F, v = sin x cos y F,
// p = -(cos 2x + cos 2y) F^2 / 4, F = exp(-2 t / Re); the kinetic energy decays at 4/Re.
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "flexfly/fluid/solver.hpp"
#include "flexfly/fluid/verify.hpp"

namespace flexfly::fluid {
namespace {

struct TgLevel {
  int n;
  double rate, err_u;
  double subit;
};

State tg_exact(const Vec3& x, double t, double re) {
  const double F = std::exp(-2 * t / re);
  return {-0.25 * (std::cos(2 * x.x()) + std::cos(2 * x.y())) * F * F, -std::cos(x.x()) * std::sin(x.y()) * F,
          std::sin(x.x()) * std::cos(x.y()) * F, 0.0};
}

TgLevel run_tg(int n, double re, double t_end, double dt, int cap, double drop) {
  FluidSettings s;
  s.reynolds = re;
  s.dt = dt;
  s.cfl = 1e3;
  // Larger beta speeds up the pseudo-time pressure relaxation across the periodic box.
  s.beta = 10.0;
  s.max_subiterations = cap;
  // Newton-Krylov (GMRES(30), LU-SGS preconditioned): plain LU-SGS hit the cap on 32^2 and finer.
  s.krylov_dim = 30;
  s.residual_drop = drop;
  s.residual_abs = 0;
  FluidSolver solver(s);
  const double L = 2 * std::numbers::pi, h = L / n;
  solver.add_block(cartesian_grid(n, n, 1, Vec3::Zero(), Vec3(L, L, h)), "tg");
  for (int d = 0; d < 3; ++d) solver.set_periodic(0, d);
  solver.initialise([&](const Vec3& x) { return tg_exact(x, 0, re); });
  auto ke = [&]() {
    const Block& b = solver.block(0);
    double e = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const std::size_t c = b.cell(i, j, 0);
        e += 0.5 * b.vol[c] * (b.q[kU][c] * b.q[kU][c] + b.q[kV][c] * b.q[kV][c]);
      }
    return e;
  };
  const double e0 = ke();
  const int steps = int(std::lround(t_end / dt));
  double sub = 0;
  for (int k = 0; k < steps; ++k) sub += solver.step().subiterations;
  const double e1 = ke();
  const Block& b = solver.block(0);
  double err = 0, vt = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t c = b.cell(i, j, 0);
      const State e = tg_exact(Vec3(b.xc[c], b.yc[c], b.zc[c]), solver.time(), re);
      err += b.vol[c] * (std::pow(b.q[kU][c] - e[1], 2) + std::pow(b.q[kV][c] - e[2], 2));
      vt += b.vol[c];
    }
  return {n, std::log(e0 / e1) / solver.time(), std::sqrt(err / vt), sub / steps};
}

}  // namespace

std::vector<CheckResult> verify_taylor_green(const SuiteOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const double re = 10, t_end = 1.0;
  const std::vector<int> ns = opt.full ? std::vector<int>{32, 64, 128} : std::vector<int>{16, 32, 64};
  std::vector<TgLevel> lv;
  for (int n : ns) {
    const double h = 2 * std::numbers::pi / n;
    // Sub-iterations: drop 1e-3 or 60 relaxations (quick). The full variant's 128^2 grid needs
    // more: with 60 the iteration error exceeded the discretisation error there (L2 error 6.5e-4
    // on 128^2 against 2.75e-4 on 64^2).
    const int cap = opt.full ? 400 : 60;
    const double drop = opt.full ? 1e-4 : 1e-3;
    lv.push_back(run_tg(n, re, t_end, t_end / std::ceil(t_end / (0.5 * h)), cap, drop));
  }
  const double exact = 4 / re;
  std::vector<double> e;
  for (const auto& l : lv) e.push_back(std::abs(l.rate - exact));
  // The decay-rate error is not monotone in h (numerical dissipation and the time error have
  // opposite signs and partly cancel), so its "order" between two levels means little; the
  // row for the order uses the velocity L2 error, the rate errors are in the note.
  const double order_rate = std::log(e[1] / e[2]) / std::log(2.0);
  const double order_u = std::log(lv[1].err_u / lv[2].err_u) / std::log(2.0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string levels;
  for (const auto& l : lv)
    levels += fmt::format("{}^2: rate {:.6f} (err {:.2e}), L2 err u {:.2e}, {:.1f} sub-it/step; ", l.n, l.rate,
                          std::abs(l.rate - exact), l.err_u, l.subit);
  const std::string note = fmt::format("{}Re = {}, t = 0..{}, dt = h/2 (BDF2); {}decay-rate error ratio of the two finest levels as an order {:.2f} (not monotone: see source); {:.1f} s",
                                       opt.full ? "" : "quick: ", re, t_end, levels, order_rate, wall);
  const std::string src = "exact solution, Taylor & Green 1937; kinetic energy decay rate 4/Re";
  return {check_rel("fluid.taylor_green.decay_rate_finest", lv[2].rate, exact, 0.01, src, note),
          check_min("fluid.taylor_green.order_velocity_L2", order_u, 1.8, src, note)};
}

}  // namespace flexfly::fluid
