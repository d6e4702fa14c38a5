#include "flexfly/fluid/cylinder_case.hpp"

#include <algorithm>
#include <cmath>

namespace flexfly::fluid {
namespace {
FluidSettings cylinder_base_settings() {
  FluidSettings s;
  s.cfl = 1e3;
  s.residual_abs = 0;
  s.freestream_velocity = Vec3(1, 0, 0);
  return s;
}
}  // namespace

FluidSettings cylinder_steady_settings() {
  FluidSettings s = cylinder_base_settings();
  s.steady = true;
  s.reynolds = 40;
  s.beta = 1.0;
  s.residual_drop = 1e-7;
  return s;
}

FluidSettings cylinder_shedding_settings() {
  FluidSettings s = cylinder_base_settings();
  s.reynolds = 100;
  s.dt = 0.1;
  s.beta = 5.0;
  s.max_subiterations = 40;
  s.krylov_dim = 30;
  s.residual_drop = 1e-3;
  return s;
}

BoundaryCondition cylinder_wall(bool spin_trigger) {
  BoundaryCondition wall;
  wall.type = BcType::wall;
  if (spin_trigger)
    wall.wall_velocity = [](const Vec3& x, double t) {
      if (t >= 3) return Vec3(0, 0, 0);
      return Vec3(Vec3(0, 0, 1).cross(Vec3(x.x(), x.y(), 0)));  // radius 0.5: surface speed 0.5
    };
  return wall;
}

FluidSolver cylinder_solver(const FluidSettings& s, const NodeBox& ogrid, bool spin_trigger) {
  FluidSolver solver(s);
  solver.add_block(ogrid, "cylinder");
  solver.set_periodic(0, 0);
  solver.set_periodic(0, 2);
  solver.set_bc(0, jmin, cylinder_wall(spin_trigger));
  solver.initialise([](const Vec3&) { return State{0, 1, 0, 0}; });
  return solver;
}

SheddingHistory shedding_history(const std::vector<double>& t, const std::vector<double>& cl,
                                 const std::vector<double>& cd) {
  SheddingHistory h;
  for (double c : cl) h.cl_mean += c / double(cl.size());
  const double clm = h.cl_mean;
  for (std::size_t m = 1; m < cl.size(); ++m)
    if (cl[m - 1] - clm < 0 && cl[m] - clm >= 0)
      h.up.push_back(t[m - 1] + (t[m] - t[m - 1]) * (clm - cl[m - 1]) / (cl[m] - cl[m - 1]));
  if (h.up.size() < 3) return h;
  int n = 0;
  for (std::size_t m = 0; m < t.size(); ++m)
    if (t[m] > h.up.front() && t[m] <= h.up.back()) {
      h.cd_mean += cd[m];
      h.cl_amplitude = std::max(h.cl_amplitude, std::abs(cl[m] - clm));
      ++n;
    }
  h.cd_mean /= n;
  return h;
}

}  // namespace flexfly::fluid
