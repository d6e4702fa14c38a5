#pragma once
// Settings of the artificial-compressibility solver (thesis section 2.2.3, Eq. 2.2-2.3), all
// non-dimensional (length c_m, velocity U_ref, time c_m/U_ref, pressure rho U_ref^2; see
// flexfly/core/scales.hpp). The integrator maps case-file keys onto this plain struct.
#include <array>
#include <functional>
#include <string>

#include "flexfly/core/rotation.hpp"

namespace flexfly::fluid {

// Primitive state q = (p, u, v, w).
using State = std::array<double, 4>;

struct FluidSettings {
  double reynolds = 100;         // Re = U_ref c_m / nu, > 0
  double dt = 0.01;              // physical time step, > 0 (ignored when steady)
  bool steady = false;           // true: no physical-time term, iterate in pseudo-time only
  double beta = 1.0;             // artificial compressibility (lambda of Eq. 2.2), > 0
  double cfl = 50.0;             // pseudo-time CFL of the local pseudo-time step, > 0
  int max_subiterations = 50;    // cap on pseudo-time sub-iterations per physical step
  double residual_drop = 1e-3;   // stop when the residual fell by this factor ...
  double residual_abs = 1e-12;   // ... or below this absolute level (RMS of R/V)
  // > 0: accelerate the pseudo-time iteration by Jacobian-free Newton-Krylov, GMRES with this
  // many iterations per Newton step, right-preconditioned by one LU-SGS sweep (docs/fluid.md);
  // 0: plain LU-SGS. Either way max_subiterations caps the LU-SGS sweeps (+ residuals) per step.
  int krylov_dim = 0;
  // With krylov_dim > 0: agglomerated coarse levels (2x2x2 per level) of the GMRES
  // preconditioner's coarse-grid correction before the LU-SGS sweep (docs/fluid.md,
  // "Coarse-grid correction"); 0: the LU-SGS sweep alone.
  int coarse_levels = 0;
  // With krylov_dim > 0: the preconditioner's sweep solves the lines normal to the wall of every
  // block that has a wall (block-tridiagonal, docs/fluid.md "Line-implicit relaxation"), the
  // point LU-SGS sweep elsewhere; false: the point sweep everywhere.
  bool line_implicit = false;
  // Start the sub-iterations of a step from the linear extrapolation 2 q(n) - q(n-1) of the
  // computed cells (iblank 1) instead of q(n): the Newton step then only has to correct an
  // O(dt^2) error instead of the O(dt) change of the step.
  bool extrapolate = false;
  double muscl_kappa = 1.0 / 3;  // MUSCL kappa: 1/3 third-order upwind-biased, -1 fully upwind
  bool limiter = false;          // van Albada limiter on the MUSCL slopes
  bool first_order = false;      // piecewise-constant reconstruction (for debugging/robust start)
  Vec3 freestream_velocity = Vec3::Zero();  // far-field state (quiescent by default)
  double freestream_pressure = 0;
  double divergence_limit = 1e8;  // residual growth over the first one that counts as runaway
  std::string failure_dir;        // where the last good state is written on divergence ("" = none)
  // Optional volume source s(x, t) = (continuity, x-, y-, z-momentum) per unit volume, added to
  // the right-hand side (used by the manufactured-solution check).
  std::function<State(const Vec3& x, double t)> source;
};

// Throws InputError naming the key when a setting is impossible (Re <= 0, dt <= 0, ...).
void validate(const FluidSettings& s);

}  // namespace flexfly::fluid
