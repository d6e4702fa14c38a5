#pragma once
// Helpers shared by the verification cases (private to the shell library).
#include <fmt/format.h>

#include <filesystem>
#include <string>

#include "flexfly/core/check.hpp"
#include "flexfly/shell/model.hpp"
#include "flexfly/shell/output.hpp"

namespace flexfly::shell::detail {

// Index of the node closest to p.
inline int node_near(const ShellMesh& m, const Vec3& p) {
  int best = 0;
  for (int n = 1; n < static_cast<int>(m.nodes.size()); ++n)
    if ((m.nodes[n] - p).norm() < (m.nodes[best] - p).norm()) best = n;
  return best;
}

// Writes a VTK file of the model into options.output_dir (if set) as shell_<name>.vtp.
inline void maybe_write(const SuiteOptions& o, const std::string& name, const ShellModel& model) {
  if (o.output_dir.empty()) return;
  std::filesystem::create_directories(o.output_dir);
  write_vtp((std::filesystem::path(o.output_dir) / ("shell_" + name + ".vtp")).string(), model);
}

}  // namespace flexfly::shell::detail
