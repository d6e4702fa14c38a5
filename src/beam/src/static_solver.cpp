#include "flexfly/beam/static_solver.hpp"

#include <fmt/format.h>

#include <cmath>

#include "convergence.hpp"
#include "flexfly/core/error.hpp"
#include "flexfly/core/log.hpp"

namespace flexfly::beam {

StaticReport solve_static(const Structure& s, State& state, const Loads& loads,
                          const StaticOptions& o) {
  if (o.load_steps < 1 || o.max_iterations < 1 || !(o.tolerance > 0))
    throw InputError(fmt::format("beam static solve: load_steps, max_iterations and tolerance must "
                                 "be > 0, found {}, {}, {}", o.load_steps, o.max_iterations,
                                 o.tolerance));
  const Eigen::VectorXd fext = s.external_forces(loads);
  const double L = s.length_scale();
  StaticReport rep;
  rep.load_steps = o.load_steps;
  std::vector<Vec3> x = positions(state);
  std::vector<Mat3> R = rotations(state);
  for (int step = 1; step <= o.load_steps; ++step) {
    const double lambda = static_cast<double>(step) / o.load_steps;
    detail::Convergence c;
    double previous = HUGE_VAL;
    Triplets K;
    Eigen::VectorXd r, scale;
    const newton::Result result = newton::iterate(
        {1, o.max_iterations, true},
        [&](int) {
          K.clear();
          const Eigen::VectorXd fint = s.internal_forces_and_tangent(x, R, o.tangent, 1.0, K);
          r = fint - lambda * fext;
          scale = fint.cwiseAbs().cwiseMax(lambda * fext.cwiseAbs());
        },
        [&](int) {
          c = detail::test(r, scale, s.fixed(), L, o.tolerance);
          return detail::verdict(c, previous);
        },
        [&](int) { return s.solve(K, -r, fmt::format("beam static solve, load step {}", step)); },
        [&](int, const Eigen::VectorXd& du) {
          for (int n = 0; n < s.nodes(); ++n) {
            x[n] += du.segment<3>(6 * n);
            R[n] = exp_so3(du.segment<3>(6 * n + 3)) * R[n];
          }
          return detail::increment_verdict(du, L, 1e-14);
        });
    rep.iterations += result.iterations;
    rep.residual = c.residual;
    if (!result.converged)
      throw SolverError(fmt::format(
          "beam static solve: Newton did not converge in load step {} of {} after {} iterations; "
          "{}; use more load steps", step, o.load_steps, o.max_iterations,
          detail::worst_residual(c)));
  }
  for (int n = 0; n < s.nodes(); ++n) {
    state.nodes[n].x = x[n];
    state.nodes[n].R = R[n];
  }
  log::debug("beam static solve: {} load steps, {} Newton iterations", rep.load_steps,
             rep.iterations);
  return rep;
}

}  // namespace flexfly::beam
