#pragma once
// Ghost-cell values from the boundary conditions, direction by direction so that edge and
// corner ghosts take consistent values (each pass runs over the ghosts the earlier passes set).
#include <functional>
#include <vector>

#include "flexfly/fluid/block.hpp"
#include "time_scheme.hpp"

namespace flexfly::fluid {

struct GhostContext {
  double time = 0;    // t(n+1)
  int order = 0;      // time-scheme order (0 steady, 1 BDF1, 2 BDF2): wall grid velocity
  double dt = 1;
  Bdf bdf;            // coefficients of the step (time_scheme.hpp)
  State freestream{0, 0, 0, 0};
  // Run after the ghost cells are filled, before the residual that needs them: an overset
  // layer sets the fortified targets q_f from the current state here (empty: nothing).
  std::function<void()> receivers;
};

void fill_ghost_cells(std::vector<Block>& blocks, const GhostContext& ctx);

// Velocity of a wall face centre (the prescribed one, or the grid's by the time scheme).
Vec3 wall_velocity(const Block& b, const BoundaryCondition& bc, int d, int i, int j, int k,
                   const GhostContext& ctx);

}  // namespace flexfly::fluid
