#pragma once
// Residual R(q) = sum of face fluxes (convective + viscous) + physical-time term - source
// + sigma V (q - q_f), for the pseudo-time system V dq/dtau = -R; and the implicit LU-SGS
// relaxation of that system.
#include "flexfly/fluid/block.hpp"
#include "time_scheme.hpp"

namespace flexfly::fluid {

struct TimeContext {
  int order = 0;  // 0 steady, 1 BDF1, 2 BDF2
  double dt = 1;
  Bdf bdf;        // coefficients of the step (time_scheme.hpp)
};

struct ResidualNorms {
  double sum_p = 0, sum_u = 0;  // sums of (R/V)^2 over computed interior cells (iblank 1): continuity, momentum
  std::size_t cells = 0;
  bool finite = true;
};

// Face fluxes and spectral radii, then the cell terms. Ghost cells must be filled.
ResidualNorms compute_residual(Block& b, const FluidSettings& s, const TimeContext& tc);

// The LU-SGS approximate solve dq = -M^{-1} R with M = (D + L) D^{-1} (D + U) (scalar diagonal
// D from the spectral radii of the last residual evaluation, BDF term on the momentum rows):
// reads the residual `res` and the state, writes the correction `dq`.
void lusgs_solve(Block& b, const FluidSettings& s, const TimeContext& tc);

// One LU-SGS relaxation (Yoon & Jameson 1988, scalar diagonal): forward and backward sweeps
// over the j+k hyperplanes of i-lines, then q += dq on the interior cells.
void lusgs_update(Block& b, const FluidSettings& s, const TimeContext& tc);

// First interior cell whose residual or state is not finite.
bool find_nonfinite(const Block& b, int& i, int& j, int& k);

}  // namespace flexfly::fluid
