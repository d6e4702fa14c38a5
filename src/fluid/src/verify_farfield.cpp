// Check 7: a vortex leaves through a far-field face without a visible reflection (required:
// below 1%). A compact Gaussian vortex (zero net circulation: stream function
// psi = eps R exp(-r^2 / (2 R^2)), u_theta = (eps r / R) exp(-r^2 / (2 R^2)), peak eps e^-1/2 at
// r = R; pressure p = -(eps^2 / 2) exp(-r^2 / R^2) balances the centripetal acceleration, an
// exact steady Euler vortex, e.g. Yee, Sandham & Djomehri 1999, J. Comput. Phys. 150:199, for
// the compressible analogue) is convected by a uniform stream U = 1 out through the far-field
// face imax of a span-periodic slab. The reflection is the difference between this run and a
// reference run on a domain extended downstream by 8 R (same cells, same spacing) whose
// outflow the vortex does not reach (its velocity at 6 R from the centre is 2e-7 of the peak),
// over the cells both runs share, relative to the peak vortex velocity.
#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "flexfly/fluid/solver.hpp"
#include "flexfly/fluid/verify.hpp"

namespace flexfly::fluid {
namespace {

struct VortexRun {
  // Velocity perturbation (u - 1, v) of the shared cells at the two sampling times.
  std::vector<double> du1, dv1, du2, dv2;
  double subit = 0;
};

VortexRun run_vortex(BcType far, int n_per_r, double extra, double t1, double t2, double eps) {
  const double R = 0.5, half = 6 * R, len = 12 * R;  // domain [0, len] x [-half, half]
  const double h = R / n_per_r;
  const int nx = int(std::lround((len + extra) / h)), ny = int(std::lround(2 * half / h));
  const int nx_shared = int(std::lround(len / h));
  FluidSettings s;
  s.reynolds = 1000;
  s.dt = h;
  s.beta = 1.0;
  s.cfl = 1e3;
  s.krylov_dim = 30;
  s.max_subiterations = 60;
  s.residual_drop = 1e-3;
  s.residual_abs = 1e-10;
  s.freestream_velocity = Vec3(1, 0, 0);
  FluidSolver solver(s);
  solver.add_block(cartesian_grid(nx, ny, 1, Vec3(0, -half, 0), Vec3(len + extra, half, h)), "slab");
  solver.set_periodic(0, 2);
  BoundaryCondition bc;
  bc.type = far;
  for (BlockFace f : {imin, imax, jmin, jmax}) solver.set_bc(0, f, bc);
  const double xc0 = 0.5 * len;
  solver.initialise([&](const Vec3& x) {
    const double dx = x.x() - xc0, dy = x.y(), r2 = (dx * dx + dy * dy) / (R * R);
    const double g = eps * std::exp(-0.5 * r2) / R;  // u_theta / r
    return State{-0.5 * eps * eps * std::exp(-r2), 1.0 - g * dy, g * dx, 0.0};
  });
  VortexRun out;
  auto sample = [&](std::vector<double>& du, std::vector<double>& dv) {
    const Block& b = solver.block(0);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx_shared; ++i) {
        const std::size_t c = b.cell(i, j, 0);
        du.push_back(b.q[kU][c] - 1.0);
        dv.push_back(b.q[kV][c]);
      }
  };
  const int steps1 = int(std::lround(t1 / s.dt)), steps2 = int(std::lround(t2 / s.dt));
  double sub = 0;
  for (int k = 1; k <= steps2; ++k) {
    sub += solver.step().subiterations;
    if (k == steps1) sample(out.du1, out.dv1);
  }
  sample(out.du2, out.dv2);
  out.subit = sub / steps2;
  return out;
}

double max_diff(const std::vector<double>& au, const std::vector<double>& av, const std::vector<double>& bu,
                const std::vector<double>& bv) {
  double m = 0;
  for (std::size_t c = 0; c < au.size(); ++c) m = std::max(m, std::hypot(au[c] - bu[c], av[c] - bv[c]));
  return m;
}

double max_norm(const std::vector<double>& u, const std::vector<double>& v) {
  double m = 0;
  for (std::size_t c = 0; c < u.size(); ++c) m = std::max(m, std::hypot(u[c], v[c]));
  return m;
}

}  // namespace

std::vector<CheckResult> verify_farfield(const SuiteOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n_per_r = opt.full ? 8 : 4;
  const double R = 0.5, eps = 0.2;
  const double peak = eps * std::exp(-0.5);
  // t1: the vortex centre on the outflow face (x = 12 R); t2: the centre 4 R beyond it.
  const double t1 = 6 * R, t2 = 10 * R;
  struct Measured {
    double at_face, after, left, subit;
  };
  auto measure = [&](BcType far) {
    const VortexRun test = run_vortex(far, n_per_r, 0.0, t1, t2, eps);
    const VortexRun ref = run_vortex(far, n_per_r, 8 * R, t1, t2, eps);
    return Measured{max_diff(test.du1, test.dv1, ref.du1, ref.dv1) / peak,
                    max_diff(test.du2, test.dv2, ref.du2, ref.dv2) / peak, max_norm(test.du2, test.dv2) / peak,
                    test.subit};
  };
  const Measured ch = measure(BcType::characteristic);
  std::string old;
  if (opt.full) {
    const Measured fs = measure(BcType::farfield);
    old = fmt::format("; free-stream ghosts (BcType::farfield) instead: {:.2e} at the face, {:.2e} after", fs.at_face,
                      fs.after);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string note = fmt::format(
      "{}Gaussian vortex R = 0.5, peak velocity {:.3f} (U = 1), Re 1000, {} cells per R, dt = h, domain 12 R x 12 R, "
      "characteristic far field on four faces; max |u - u_ref| / peak: {:.2e} with the centre on the outflow face, "
      "{:.2e} with it 4 R beyond (perturbation left in the domain then: {:.2e} of the peak){}; {:.1f} sub-it/step; "
      "{:.1f} s",
      opt.full ? "" : "quick: ", peak, n_per_r, ch.at_face, ch.after, ch.left, old, ch.subit, wall);
  const std::string src =
      "reference run on a domain extended 8 R downstream; bound: 1% of the peak velocity, below the lowest contour "
      "level (5-10% of the peak) of the usual vortex plots";
  return {check_max("fluid.farfield.vortex_exit.reflection_at_face", ch.at_face, 0.01, src, note),
          check_max("fluid.farfield.vortex_exit.reflection_after_exit", ch.after, 0.01, src, note)};
}

}  // namespace flexfly::fluid
