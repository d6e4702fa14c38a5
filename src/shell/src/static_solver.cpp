#include "flexfly/shell/static_solver.hpp"

#include <fmt/format.h>

#include <cmath>

#include "flexfly/core/error.hpp"
#include "flexfly/core/log.hpp"
#include "flexfly/core/newton.hpp"
#include "flexfly/shell/sparse_solver.hpp"

namespace flexfly::shell {

namespace {

// Newton iteration to equilibrium at load factor lambda; false when it did not converge (the
// caller then cuts the increment back).
bool solve_increment(ShellModel& model, const ShellLoads& loads, const StaticOptions& opt,
                     double lambda, bool has_frame, SparseSolver& solver, StaticResult& res) {
  VecX fint, fext, h, r;
  SpMat k;
  double ref = 0, energy0 = 0;
  const newton::Result result = newton::iterate(
      {0, opt.max_iterations, false},
      [&](int it) {
        model.internal_force(fint, &k);
        fext = VecX::Zero(model.num_dofs());
        add_external_force(model, loads, lambda, fext, &k);
        h = VecX::Zero(model.num_dofs());
        if (has_frame) model.add_frame_inertia(opt.frame, nullptr, h, &k, lambda, 0.0);
        h *= lambda;
        r = fext - fint - h;
        // Reference: the largest of the applied, inertial and internal forces, reactions included.
        ref = std::max({fext.norm(), h.norm(), fint.norm(), 1e-300});
        model.zero_fixed(r);
        log::debug("shell static: load factor {:.6g}, iteration {}, relative residual {:.3e}",
                   lambda, it, r.norm() / ref);
      },
      [&](int) {
        res.residual = r.norm() / ref;
        if (!std::isfinite(res.residual)) return newton::Verdict::failed;
        if (r.norm() <= opt.tolerance * ref || r.norm() == 0) return newton::Verdict::converged;
        return newton::Verdict::iterate;
      },
      [&](int) {
        if (opt.symmetric_tangent) k = 0.5 * (k + SpMat(k.transpose()));
        model.apply_constraints(k);
        solver.factorize(k, "shell static Newton");
        return solver.solve(r);
      },
      [&](int it, const VecX& dq) {
        if (!dq.allFinite()) return newton::Verdict::failed;
        model.apply_increment(dq);
        ++res.iterations;
        // Energy criterion (Bathe 1996, 8.4.4): the work of the correction against the residual
        // has fallen by opt.energy_tolerance; it ends the iteration where the force residual
        // has reached its round-off floor (stiff membranes, tiny strains).
        const double energy = std::abs(dq.dot(r));
        if (it == 0) energy0 = energy;
        if (it > 0 && energy <= opt.energy_tolerance * energy0) return newton::Verdict::converged;
        return newton::Verdict::iterate;
      });
  return result.converged;
}

}  // namespace

StaticResult solve_static(ShellModel& model, const ShellLoads& loads,
                          const StaticOptions& opt, const IncrementCallback& callback) {
  StaticResult res;
  const bool has_frame = opt.frame.omega.norm() > 0 || opt.frame.alpha.norm() > 0 ||
                         opt.frame.acceleration.norm() > 0 || opt.frame.gravity.norm() > 0;
  const bool symmetric = opt.symmetric_tangent || (!model.options().nonlinear &&
                                                   loads.pressure.empty() &&
                                                   opt.frame.alpha.norm() == 0);
  SparseSolver solver(symmetric);
  double lambda0 = 0, dlambda = 1.0 / std::max(1, opt.increments);
  int cutbacks = 0;
  while (lambda0 < 1 - 1e-14) {
    const double lambda = std::min(1.0, lambda0 + dlambda);
    const auto u_saved = model.displacements();
    const auto r_saved = model.rotations();
    if (solve_increment(model, loads, opt, lambda, has_frame, solver, res)) {
      lambda0 = lambda;
      ++res.increments;
      if (callback) callback(lambda);
      continue;
    }
    model.set_state(u_saved, r_saved);
    if (++cutbacks > opt.max_cutbacks)
      throw SolverError(fmt::format("shell static Newton: no convergence at load factor {:.6g} "
                                    "after {} cutbacks (relative residual {:.3g})",
                                    lambda, opt.max_cutbacks, res.residual));
    dlambda /= 2;
    log::info("shell static: increment to load factor {:.6g} did not converge; halving to {:.3g}",
              lambda, dlambda);
  }
  return res;
}

}  // namespace flexfly::shell
