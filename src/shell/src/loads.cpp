#include "flexfly/shell/loads.hpp"

#include <fmt/format.h>

#include "flexfly/core/error.hpp"

namespace flexfly::shell {

void add_external_force(const ShellModel& model, const ShellLoads& loads, double scale, VecX& f,
                        SpMat* K) {
  const auto ne = static_cast<std::size_t>(model.num_elements());
  if (loads.nodal.size() != 0) {
    if (loads.nodal.size() != model.num_dofs())
      throw InputError(fmt::format("shell loads: nodal: expected {} values (6 per node), found {}",
                                   model.num_dofs(), loads.nodal.size()));
    f += scale * loads.nodal;
  }
  if (!loads.traction.empty() && loads.traction.size() != ne)
    throw InputError(fmt::format("shell loads: traction: expected one per element ({}), found {}",
                                 ne, loads.traction.size()));
  if (!loads.pressure.empty() && loads.pressure.size() != ne)
    throw InputError(fmt::format("shell loads: pressure: expected one per element ({}), found {}",
                                 ne, loads.pressure.size()));
  const auto& tris = model.mesh().triangles;
  // Small-displacement (linear) analysis: loads act on the reference configuration.
  const bool current = model.options().nonlinear;
  auto pos = [&](int n) { return current ? model.position(n) : model.mesh().nodes[n]; };
  for (std::size_t e = 0; e < ne; ++e) {
    const auto& t = tris[e];
    const Vec3 x1 = pos(t[0]), x21 = pos(t[1]) - x1, x31 = pos(t[2]) - x1;
    if (!loads.traction.empty()) {
      const double a = 0.5 * x21.cross(x31).norm();
      for (int n : t) f.segment<3>(6 * n) += scale * a / 3 * loads.traction[e];
    }
    if (!loads.pressure.empty() && loads.pressure[e] != 0) {
      // p A n / 3 per node, A n = (x21 x x31) / 2.
      const double c = scale * loads.pressure[e] / 6;
      for (int n : t) f.segment<3>(6 * n) += c * x21.cross(x31);
      if (K && current) {
        Mat18 ke = Mat18::Zero();
        const Mat3 d1 = c * (skew(x31) - skew(x21)), d2 = -c * skew(x31), d3 = c * skew(x21);
        for (int i = 0; i < 3; ++i) {
          ke.block<3, 3>(6 * i, 0) = -d1;
          ke.block<3, 3>(6 * i, 6) = -d2;
          ke.block<3, 3>(6 * i, 12) = -d3;
        }
        model.add_element_block(*K, static_cast<int>(e), ke);
      }
    }
  }
  model.zero_fixed(f);
}

ShellLoads loads_from_global_forces(const ShellModel& model, const std::vector<Vec3>& forces,
                                    const Mat3& frame_rotation) {
  if (forces.size() != static_cast<std::size_t>(model.num_nodes()))
    throw InputError(fmt::format("shell coupling: expected one force per node ({}), found {}",
                                 model.num_nodes(), forces.size()));
  ShellLoads l;
  l.nodal = VecX::Zero(model.num_dofs());
  for (int n = 0; n < model.num_nodes(); ++n)
    l.nodal.segment<3>(6 * n) = frame_rotation.transpose() * forces[n];
  return l;
}

}  // namespace flexfly::shell
