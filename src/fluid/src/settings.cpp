#include "flexfly/fluid/settings.hpp"

#include <cmath>
#include <fmt/format.h>

#include "flexfly/core/error.hpp"

namespace flexfly::fluid {

namespace {
void positive(const char* key, double v) {
  if (!(v > 0) || !std::isfinite(v))
    throw InputError(fmt::format("fluid settings: {}: expected a finite value > 0, found {}", key, v));
}
}  // namespace

void validate(const FluidSettings& s) {
  positive("reynolds", s.reynolds);
  if (!s.steady) positive("dt", s.dt);
  positive("beta", s.beta);
  positive("cfl", s.cfl);
  positive("residual_drop", s.residual_drop);
  if (s.residual_abs < 0 || !std::isfinite(s.residual_abs))
    throw InputError(fmt::format("fluid settings: residual_abs: expected >= 0, found {}", s.residual_abs));
  if (s.max_subiterations < 1)
    throw InputError(fmt::format("fluid settings: max_subiterations: expected >= 1, found {}",
                                 s.max_subiterations));
  if (s.krylov_dim < 0 || s.krylov_dim > 1000)
    throw InputError(fmt::format("fluid settings: krylov_dim: expected 0 (off) .. 1000, found {}", s.krylov_dim));
  if (s.coarse_levels < 0 || s.coarse_levels > 20)
    throw InputError(fmt::format("fluid settings: coarse_levels: expected 0 (off) .. 20, found {}", s.coarse_levels));
  if (s.coarse_levels > 0 && s.krylov_dim == 0)
    throw InputError("fluid settings: coarse_levels: the coarse-grid correction preconditions Newton-Krylov; "
                     "set krylov_dim > 0 or coarse_levels = 0");
  if (!(s.muscl_kappa >= -1 && s.muscl_kappa <= 1))
    throw InputError(fmt::format("fluid settings: muscl_kappa: expected in [-1, 1], found {}", s.muscl_kappa));
  positive("divergence_limit", s.divergence_limit);
  if (!s.freestream_velocity.allFinite() || !std::isfinite(s.freestream_pressure))
    throw InputError("fluid settings: freestream_velocity/freestream_pressure: expected finite values");
}

}  // namespace flexfly::fluid
