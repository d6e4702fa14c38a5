#pragma once
// The circular cylinder (diameter 1 about the z-axis, free stream U = 1 along x, density 1)
// shared by the fluid checks at Re = 40 and Re = 100 and by the overset cylinder check: the
// solver settings, the wall that triggers the shedding, the single O-grid block, and the
// statistics of a lift and drag history.
#include <vector>

#include "flexfly/fluid/grid.hpp"
#include "flexfly/fluid/solver.hpp"

namespace flexfly::fluid {

// Steady flow at Re = 40: pseudo-time iterations at CFL 1e3 to a residual drop of 1e-7.
FluidSettings cylinder_steady_settings();
// Vortex shedding at Re = 100: BDF2 steps of 0.1, Newton-Krylov (30 vectors), residual drop
// 1e-3 or 40 sub-iterations.
FluidSettings cylinder_shedding_settings();

// The no-slip cylinder wall; with `spin_trigger` the cylinder turns (surface speed 0.5) for
// t < 3 and then stops, which starts the asymmetry of the wake.
BoundaryCondition cylinder_wall(bool spin_trigger);

// A solver on one O-grid block (cylinder_ogrid): i and the span periodic, the cylinder wall at
// j = 0, far field at the outer face; initialised to the free stream.
FluidSolver cylinder_solver(const FluidSettings& s, const NodeBox& ogrid, bool spin_trigger);

// Upward zero crossings of C_l - mean(C_l) in a history (t, cl, cd), linearly interpolated;
// with three crossings or more, mean C_d and the C_l amplitude over the samples in
// (first, last crossing].
struct SheddingHistory {
  double cl_mean = 0;
  std::vector<double> up;
  double cd_mean = 0, cl_amplitude = 0;
};
SheddingHistory shedding_history(const std::vector<double>& t, const std::vector<double>& cl,
                                 const std::vector<double>& cd);

}  // namespace flexfly::fluid
