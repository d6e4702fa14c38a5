// Check 2: method of manufactured solutions (Roache 2002, J. Fluids Eng. 124:4; Salari & Knupp
// 2000, SAND2000-1444) on a curved, non-orthogonal 3-D grid: a smooth steady field with the
// source terms that make it exact, Dirichlet ghosts, three grid levels, observed L2 order.
#include <array>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "dual2.hpp"
#include "flexfly/fluid/solver.hpp"
#include "flexfly/fluid/verify.hpp"

namespace flexfly::fluid {
namespace {

std::array<Dual2, 4> exact(const Vec3& X) {
  const Dual2 x = Dual2::coordinate(0, X.x()), y = Dual2::coordinate(1, X.y()), z = Dual2::coordinate(2, X.z());
  const Dual2 u = 0.6 + 0.4 * sin(2.1 * x + 0.5) * cos(1.7 * y + 0.2) * cos(1.3 * z);
  const Dual2 v = 0.3 + 0.4 * cos(1.9 * x) * sin(2.2 * y + 0.4) * cos(1.1 * z + 0.3);
  const Dual2 w = -0.2 + 0.3 * sin(1.5 * x + 0.7) * sin(1.2 * y) * sin(2.0 * z + 0.1);
  const Dual2 p = 0.3 * sin(1.6 * x + 0.2) * cos(1.4 * y + 0.3) * sin(1.8 * z + 0.6);
  return {p, u, v, w};
}

State exact_state(const Vec3& X) {
  const auto q = exact(X);
  return {q[0].v, q[1].v, q[2].v, q[3].v};
}

// Steady residual form: beta div u = s_p; div(u u) + grad p - (1/Re) div(grad u + grad u^T) = s_u.
State source(const Vec3& X, double beta, double re) {
  const auto q = exact(X);
  const Dual2* vel[3] = {&q[1], &q[2], &q[3]};
  double div = 0;
  Eigen::Vector3d grad_div = Eigen::Vector3d::Zero();
  for (int b = 0; b < 3; ++b) {
    div += vel[b]->g[b];
    grad_div += vel[b]->h.col(b);
  }
  State s{beta * div, 0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    double conv = 0;
    for (int b = 0; b < 3; ++b) conv += vel[a]->g[b] * vel[b]->v + vel[a]->v * vel[b]->g[b];
    const double lap = vel[a]->h.trace();
    s[std::size_t(a + 1)] = conv + q[0].g[a] - (lap + grad_div[a]) / re;
  }
  return s;
}

Vec3 curved_map(const Vec3& e) {
  const double pi = std::numbers::pi;
  return {e.x() + 0.1 * std::sin(pi * e.y()) * std::sin(pi * e.z()) + 0.15 * e.y(),
          e.y() + 0.1 * std::sin(pi * e.z()) * std::sin(pi * e.x()) + 0.1 * e.z(),
          e.z() + 0.1 * std::sin(pi * e.x()) * std::sin(pi * e.y()) + 0.12 * e.x()};
}

struct Level {
  int n;
  double h, err_u, err_p;
  int iterations;
  double residual;
};

Level run_level(int n, double re, double beta) {
  FluidSettings s;
  s.steady = true;
  s.reynolds = re;
  s.beta = beta;
  s.cfl = 1e3;
  s.residual_drop = 1e-7;
  s.residual_abs = 0;
  s.krylov_dim = 30;  // Newton-Krylov with pseudo-transient continuation (docs/fluid.md)
  s.source = [=](const Vec3& x, double) { return source(x, beta, re); };
  FluidSolver solver(s);
  solver.add_block(mapped_grid(cartesian_grid(n, n, n, Vec3::Zero(), Vec3::Ones()), curved_map), "mms");
  BoundaryCondition bc;
  bc.type = BcType::dirichlet;
  bc.state = [](const Vec3& x, double) { return exact_state(x); };
  for (int f = 0; f < 6; ++f) solver.set_bc(0, BlockFace(f), bc);
  solver.initialise([](const Vec3& x) {
    State q = exact_state(x);
    q[0] = 0;
    return State{0.0, 0.6, 0.3, -0.2};
  });
  const auto rep = solver.solve_steady(4000);
  const Block& b = solver.block(0);
  double eu = 0, ep = 0, vt = 0, pm = 0, pme = 0;
  // Pressure is determined by the Dirichlet ghosts here (no free constant).
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const std::size_t c = b.cell(i, j, k);
        const State e = exact_state(Vec3(b.xc[c], b.yc[c], b.zc[c]));
        const double V = b.vol[c];
        eu += V * (std::pow(b.q[kU][c] - e[1], 2) + std::pow(b.q[kV][c] - e[2], 2) + std::pow(b.q[kW][c] - e[3], 2));
        ep += V * std::pow(b.q[kP][c] - e[0], 2);
        pm += V * b.q[kP][c];
        pme += V * e[0];
        vt += V;
      }
  (void)pm;
  (void)pme;
  return {n, 1.0 / n, std::sqrt(eu / vt), std::sqrt(ep / vt), rep.subiterations, rep.residual / rep.residual0};
}

}  // namespace

std::vector<CheckResult> verify_mms(const SuiteOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<int> ns = opt.full ? std::vector<int>{12, 24, 48} : std::vector<int>{8, 16, 32};
  const double re = 100, beta = 4;
  std::vector<Level> lv;
  for (int n : ns) lv.push_back(run_level(n, re, beta));
  const double ou = std::log(lv[1].err_u / lv[2].err_u) / std::log(lv[1].h / lv[2].h);
  const double op = std::log(lv[1].err_p / lv[2].err_p) / std::log(lv[1].h / lv[2].h);
  const double ou0 = std::log(lv[0].err_u / lv[1].err_u) / std::log(lv[0].h / lv[1].h);
  const double op0 = std::log(lv[0].err_p / lv[1].err_p) / std::log(lv[0].h / lv[1].h);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string levels;
  for (const auto& l : lv)
    levels += fmt::format("{}^3: L2 err u {:.3e}, p {:.3e} ({} it, drop {:.1e}); ", l.n, l.err_u, l.err_p,
                          l.iterations, l.residual);
  const std::string note = fmt::format("{}curved non-orthogonal grid, Re = {}, MUSCL kappa = 1/3; {}orders of the "
                                       "coarse pair: u {:.2f}, p {:.2f}; {:.1f} s",
                                       opt.full ? "" : "quick: ", re, levels, ou0, op0, wall);
  const std::string src = "manufactured solution (Roache 2002); second-order scheme";
  return {check_min("fluid.mms.order_velocity_L2", ou, 1.8, src, note),
          check_min("fluid.mms.order_pressure_L2", op, 1.5, src, note)};
}

}  // namespace flexfly::fluid
