// Check 3: 2-D lid-driven square cavity (a span-periodic slab one cell thick) against the
// centreline profiles of Ghia, Ghia & Shin (1982), J. Comput. Phys. 48:387-411, Tables I-II
// (data/verification/ghia1982_cavity2d*.csv).
#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "flexfly/core/paths.hpp"
#include "flexfly/fluid/solver.hpp"
#include "flexfly/fluid/verify.hpp"
#include "flexfly/io/csv.hpp"
#include "verify_cases.hpp"

namespace flexfly::fluid {

CavityResult run_cavity(double re, int n, double stretch, double beta, double drop) {
  FluidSettings s;
  s.steady = true;
  s.reynolds = re;
  s.beta = beta;
  s.cfl = 1e3;
  s.residual_drop = drop;
  s.residual_abs = 0;
  s.krylov_dim = 30;  // Newton-Krylov with pseudo-transient continuation (docs/fluid.md)
  FluidSolver solver(s);
  const double dz = 1.0 / n;
  solver.add_block(stretched_grid(n, n, 1, Vec3::Zero(), Vec3(1, 1, dz), Vec3(stretch, stretch, 0)), "cavity");
  BoundaryCondition wall;
  wall.type = BcType::wall;
  for (auto f : {imin, imax, jmin}) solver.set_bc(0, f, wall);
  BoundaryCondition lid = wall;
  lid.wall_velocity = [](const Vec3&, double) { return Vec3(1, 0, 0); };
  solver.set_bc(0, jmax, lid);
  solver.set_periodic(0, 2);
  solver.initialise([](const Vec3&) { return State{0, 0, 0, 0}; });
  CavityResult r;
  const auto rep = solver.solve_steady(n * 400);
  r.iterations = rep.subiterations;
  r.residual_drop = rep.residual / rep.residual0;
  const Block& b = solver.block(0);
  // Profiles on the centrelines: mean of the two cell columns (rows) beside x = 0.5 (y = 0.5),
  // with the wall values at the ends.
  const int h = n / 2;
  r.y.push_back(0);
  r.u.push_back(0);
  for (int j = 0; j < n; ++j) {
    const std::size_t c0 = b.cell(h - 1, j, 0), c1 = b.cell(h, j, 0);
    r.y.push_back(0.5 * (b.yc[c0] + b.yc[c1]));
    r.u.push_back(0.5 * (b.q[kU][c0] + b.q[kU][c1]));
  }
  r.y.push_back(1);
  r.u.push_back(1);
  r.x.push_back(0);
  r.v.push_back(0);
  for (int i = 0; i < n; ++i) {
    const std::size_t c0 = b.cell(i, h - 1, 0), c1 = b.cell(i, h, 0);
    r.x.push_back(0.5 * (b.xc[c0] + b.xc[c1]));
    r.v.push_back(0.5 * (b.q[kV][c0] + b.q[kV][c1]));
  }
  r.x.push_back(1);
  r.v.push_back(0);
  return r;
}

namespace {
double interp(const std::vector<double>& x, const std::vector<double>& f, double at) {
  for (std::size_t m = 1; m < x.size(); ++m)
    if (at <= x[m]) {
      const double t = (at - x[m - 1]) / (x[m] - x[m - 1]);
      return (1 - t) * f[m - 1] + t * f[m];
    }
  return f.back();
}

// max |computed - Ghia| over the tabulated points of one column.
double deviation(const io::CsvTable& t, const std::string& col, const std::vector<double>& x,
                 const std::vector<double>& f) {
  const std::size_t cx = 0, cf = t.column(col);
  double dev = 0;
  for (const auto& row : t.rows) dev = std::max(dev, std::abs(interp(x, f, row[cx]) - row[cf]));
  return dev;
}
}  // namespace

std::vector<CheckResult> verify_cavity(const SuiteOptions& opt) {
  const std::string dir = source_path("data/verification/");
  const auto tu = io::read_csv(dir + "ghia1982_cavity2d.csv");
  const auto tv = io::read_csv(dir + "ghia1982_cavity2d_v.csv");
  const std::string src = "Ghia, Ghia & Shin 1982, J. Comput. Phys. 48:387, Tables I-II";
  std::vector<CheckResult> rows;
  struct Case {
    double re;
    int n;
    double stretch, tol;
  };
  std::vector<Case> cases;
  if (opt.full) {
    cases = {{100, 128, 0.0, 0.01}, {1000, 128, 0.0, 0.02}};
  } else {
    cases = {{100, 40, 2.0, 0.01}};
  }
  for (const auto& c : cases) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run_cavity(c.re, c.n, c.stretch);
    const std::string tag = fmt::format("re{}", int(c.re));
    const double du = deviation(tu, fmt::format("u_Re{}", int(c.re)), r.y, r.u);
    const double dv = deviation(tv, fmt::format("v_Re{}", int(c.re)), r.x, r.v);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string note =
        fmt::format("{}{} x {} grid{}, steady, {} sub-iterations (Newton-Krylov, GMRES(30); residual drop {:.1e}); u dev {:.4f}, "
                    "v dev {:.4f}; {:.1f} s",
                    opt.full ? "" : "quick: ", c.n, c.n,
                    c.stretch > 0 ? fmt::format(" (tanh clustering {} to the walls)", c.stretch) : " (uniform)",
                    r.iterations, r.residual_drop, du, dv, wall);
    rows.push_back(check_max("fluid.cavity." + tag + ".max_centreline_deviation", std::max(du, dv), c.tol, src, note));
  }
  return rows;
}

}  // namespace flexfly::fluid
