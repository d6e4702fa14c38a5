#pragma once
// External loads on the shell, structure-frame components, SI units.
#include <vector>

#include "flexfly/shell/model.hpp"

namespace flexfly::shell {

struct ShellLoads {
  VecX nodal;                    // 6 per node: forces (N) and moments (N m); empty = none
  std::vector<double> pressure;  // per element, Pa, follower: along the current element normal
                                 // (x2 - x1) x (x3 - x1); empty = none
  std::vector<Vec3> traction;    // per element, N/m^2, fixed direction (dead load); empty = none
};

// f += scale * F_ext in the current configuration (the reference one for a linear model); with
// K: K -= scale * dF_ext/dq (the load stiffness of the follower pressure, nonlinear models).
// Throws InputError on wrong sizes.
void add_external_force(const ShellModel& model, const ShellLoads& loads, double scale, VecX& f,
                        SpMat* K);

// Coupling helper: a force per node in global components (N) turned into loads in the
// structure frame whose rotation relative to the global frame is `frame_rotation`.
ShellLoads loads_from_global_forces(const ShellModel& model, const std::vector<Vec3>& forces,
                                    const Mat3& frame_rotation);

}  // namespace flexfly::shell
