// Natural frequencies of a cantilever.
#include <fmt/format.h>

#include <cmath>

#include "flexfly/beam/modal.hpp"
#include "flexfly/beam/verify.hpp"

namespace flexfly::beam {

std::vector<CheckResult> verify_frequencies(bool full) {
  // Euler-Bernoulli cantilever: omega_k = (beta_k L)^2 sqrt(EI / (rho A L^4)) with
  // beta L = 1.8751, 4.6941, 7.8548 (roots of cos bL cosh bL = -1; Blevins, Formulas for Natural
  // Frequency and Mode Shape, 1979, Table 8-1). Motion is kept in the X-Z plane by supports on
  // u_y, rot_x, rot_z at every node; slenderness L/r = 3464 makes rotary inertia negligible.
  const int n = full ? 80 : 40;
  const double L = 1.0, b = 0.001, E = 2e11, rho = 7800;
  Model m;
  const Section s = rectangular_section(E, E / 2.6, b, b);
  add_line(m, Vec3::Zero(), Vec3(L, 0, 0), n, s, Vec3::UnitZ());
  lump_element_masses(m, rho);
  m.supports.push_back(Support{0});
  for (int k = 1; k <= n; ++k)
    m.supports.push_back(Support{k, {false, true, false, true, false, true}});
  const std::vector<double> w = natural_frequencies(m, 3);
  const double scale = std::sqrt(E * s.Iy / (rho * s.A * std::pow(L, 4)));
  const double bl[3] = {1.87510407, 4.69409113, 7.85475744};
  std::vector<CheckResult> out;
  for (int k = 0; k < 3; ++k)
    out.push_back(check_rel(fmt::format("beam.cantilever.omega{}", k + 1), w[k],
                            bl[k] * bl[k] * scale, 0.01,
                            "Euler-Bernoulli cantilever, beta L = 1.875, 4.694, 7.855 (Blevins "
                            "1979, Table 8-1)",
                            fmt::format("{} elements, lumped masses with rotary inertia", n)));
  return out;
}

}  // namespace flexfly::beam
