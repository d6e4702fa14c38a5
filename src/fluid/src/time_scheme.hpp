#pragma once
// Coefficients of the physical-time derivative,
//   d(Vq)/dt at t(n+1) ~ (a0 (Vq)(n+1) + a1 (Vq)(n) + a2 (Vq)(n-1)) / dt,  dt = t(n+1) - t(n),
// of BDF1 and of BDF2 on a variable step, w = dt / dt_prev (Hairer, Norsett & Wanner, Solving
// Ordinary Differential Equations I, 2nd ed., sec. III.5): a0 = (1 + 2w) / (1 + w),
// a1 = -(1 + w), a2 = w^2 / (1 + w); w = 1 gives 3/2, -2, 1/2. a0 + a1 + a2 = 0 always, which the
// grid fluxes' geometric conservation law relies on.
namespace flexfly::fluid {

struct Bdf {
  double a0 = 0, a1 = 0, a2 = 0;  // all zero: steady
};

// order 0 steady, 1 BDF1, 2 BDF2; dt_prev <= 0 stands for dt (a constant step).
inline Bdf bdf_coefficients(int order, double dt, double dt_prev) {
  if (order == 1) return {1.0, -1.0, 0.0};
  if (order != 2) return {};
  const double w = dt_prev > 0 ? dt / dt_prev : 1.0;
  return {(1 + 2 * w) / (1 + w), -(1 + w), w * w / (1 + w)};
}

// BDF2 is zero-stable for step ratios below 1 + sqrt 2 (Grigorieff 1983; HNW III.5).
constexpr double kMaxBdf2StepRatio = 2.414;

}  // namespace flexfly::fluid
