#pragma once
// Case drivers shared by the verification rows, the tests and the benchmark.
#include <vector>

#include "flexfly/fluid/solver.hpp"
#include "flexfly/fluid/verify.hpp"

namespace flexfly::fluid {

struct CavityResult {
  std::vector<double> y, u, x, v;  // centreline profiles u(y) at x = 0.5, v(x) at y = 0.5
  int iterations = 0;
  double residual_drop = 0;
};
CavityResult run_cavity(double re, int n, double stretch, double beta = 1.0, double drop = 1e-7);

// Stokes' second problem: nj cells over [0, ly] clustered to a wall oscillating in its plane,
// u_w = cos(omega t); one periodic cell across x and z, symmetry on top. Not initialised.
FluidSolver stokes_layer(const FluidSettings& s, int nj, double ly, double omega);

}  // namespace flexfly::fluid
