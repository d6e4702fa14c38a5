#pragma once
// Newton convergence test shared by the static and dynamic solvers (internal header).
#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "flexfly/core/newton.hpp"

namespace flexfly::beam::detail {

struct Convergence {
  double residual = 0;   // largest residual, scaled (force rows by F, moment rows by F L)
  int worst_dof = 0;
  bool converged = false;
};

// `scale` holds, per DOF, the largest magnitude of the terms that make up the residual (so the
// test is relative to what the equations balance); L is the model's length scale.
inline Convergence test(const Eigen::VectorXd& r, const Eigen::VectorXd& scale,
                        const std::vector<bool>& fixed, double L, double tol) {
  double F = 1e-300;
  for (int k = 0; k < r.size(); ++k)
    if (!fixed[k]) F = std::max(F, (k % 6 < 3) ? scale(k) : scale(k) / L);
  Convergence c;
  for (int k = 0; k < r.size(); ++k) {
    if (fixed[k]) continue;
    const double v = std::abs(r(k)) / ((k % 6 < 3) ? F : F * L);
    if (v > c.residual) {
      c.residual = v;
      c.worst_dof = k;
    }
  }
  c.converged = c.residual <= tol;
  return c;
}

// Largest increment, translations relative to L; below `floor` further iterations change
// nothing but round-off.
inline double increment_size(const Eigen::VectorXd& du, double L) {
  double m = 0;
  for (int k = 0; k < du.size(); ++k)
    m = std::max(m, std::abs(du(k)) / ((k % 6 < 3) ? L : 1.0));
  return m;
}

// Round-off floor: positions stored absolutely make stiff elements' forces noisy at the level
// eps * (EA / l) * |x|. When the residual is already small and stops falling, more iterations
// only stir that noise; accept the iterate.
inline bool stagnated(double residual, double previous) {
  return residual < 1e-7 && residual > 0.5 * previous;
}

// Left Jacobian of SO(3), (exp(K) - I) K^-1 with K = skew(phi): if a Newton step moves a node
// by dx = phi x r (a rigid turn about some point), the exact turn moves it by J_l(phi) dx.
// Applying it to the translation update keeps rigid turns exact to all orders, so that a turning
// body of very stiff elements is not stretched by its own Newton iterations.
inline Eigen::Matrix3d left_jacobian(const Eigen::Vector3d& phi) {
  const double t2 = phi.squaredNorm(), t = std::sqrt(t2);
  Eigen::Matrix3d K;
  K << 0, -phi.z(), phi.y(), phi.z(), 0, -phi.x(), -phi.y(), phi.x(), 0;
  const double a = t < 1e-4 ? 0.5 - t2 / 24 : (1 - std::cos(t)) / t2;
  const double b = t < 1e-4 ? 1.0 / 6 - t2 / 120 : (t - std::sin(t)) / (t2 * t);
  return Eigen::Matrix3d::Identity() + a * K + b * K * K;
}

inline const char* dof_name(int k) {
  static const char* names[6] = {"x", "y", "z", "rot x", "rot y", "rot z"};
  return names[k % 6];
}

// Verdict of a residual test: converged, or at its round-off floor; `previous` keeps the last
// residual of the iterations that go on.
inline newton::Verdict verdict(const Convergence& c, double& previous) {
  if (c.converged || stagnated(c.residual, previous)) return newton::Verdict::converged;
  previous = c.residual;
  return newton::Verdict::iterate;
}

// Verdict after a correction du: below `floor` (increment_size) the iterate is final.
inline newton::Verdict increment_verdict(const Eigen::VectorXd& du, double L, double floor) {
  return increment_size(du, L) < floor ? newton::Verdict::converged : newton::Verdict::iterate;
}

// Where the residual is largest, for the messages of a Newton loop that did not converge.
inline std::string worst_residual(const Convergence& c) {
  return fmt::format("largest residual {:.3g} (relative) at node {} ({})", c.residual,
                     c.worst_dof / 6, dof_name(c.worst_dof));
}

}  // namespace flexfly::beam::detail
