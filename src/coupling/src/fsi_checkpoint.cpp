#include "flexfly/coupling/fsi_checkpoint.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <cstring>
#include <filesystem>

#include "flexfly/cfd/revolving_output.hpp"
#include "flexfly/core/error.hpp"
#include "flexfly/core/units.hpp"
#include "flexfly/coupling/revolving_fsi_output.hpp"
#include "flexfly/io/binary_record.hpp"
#include "flexfly/io/csv.hpp"
#include "flexfly/io/input_file.hpp"
#include "flexfly/io/output_file.hpp"

namespace flexfly::coupling {
namespace {

constexpr std::uint64_t kMagic = 0x314c485358454c46ull;  // "FLEXSHL1"

}  // namespace

std::string shell_checkpoint_path(const std::string& fluid_checkpoint) {
  return std::filesystem::path(fluid_checkpoint).replace_extension(".shell").string();
}

void write_shell_checkpoint(const std::string& path, const shell::DynamicSolver::Snapshot& s) {
  io::BinaryWriter w;
  w.put(kMagic);
  w.put(std::uint64_t(s.u.size()));
  w.put(s.t);
  w.put(std::int64_t(s.steps));
  w.put(s.v);
  w.put(s.a);
  w.put(s.g);
  w.put(s.loads.nodal);
  w.put_doubles(s.loads.pressure.data(), s.loads.pressure.size());
  w.put_doubles(s.loads.traction.empty() ? nullptr : s.loads.traction.front().data(), 3 * s.loads.traction.size());
  for (const Vec3* v : {&s.frame.acceleration, &s.frame.omega, &s.frame.alpha, &s.frame.gravity}) w.put(*v);
  w.put(s.last_energy);
  w.put_doubles(s.u.front().data(), 3 * s.u.size());
  w.put_doubles(s.rot.front().data(), 9 * s.rot.size());
  io::write_file_atomically(path, w.finish());
}

shell::DynamicSolver::Snapshot read_shell_checkpoint(const std::string& path, int nodes) {
  io::BinaryReader r(io::read_input_file(path, std::size_t(1) << 34, "a shell checkpoint (checkpoint.shell)"), path,
                     "shell checkpoint");
  if (r.get<std::uint64_t>() != kMagic) r.fail("not a flexfly shell checkpoint");
  const auto n = r.get<std::uint64_t>();
  if (n != std::uint64_t(nodes))
    r.fail(fmt::format("made for a shell of {} nodes, this case's has {} (another [wing.structure])", n, nodes));
  shell::DynamicSolver::Snapshot s;
  s.t = r.get<double>();
  s.steps = long(r.get<std::int64_t>());
  s.v = r.vector();
  s.a = r.vector();
  s.g = r.vector();
  s.loads.nodal = r.vector();
  const Eigen::VectorXd p = r.vector();
  s.loads.pressure.assign(p.data(), p.data() + p.size());
  const Eigen::VectorXd t = r.vector();
  for (std::ptrdiff_t i = 0; i + 2 < t.size(); i += 3) s.loads.traction.emplace_back(t(i), t(i + 1), t(i + 2));
  for (Vec3* v : {&s.frame.acceleration, &s.frame.omega, &s.frame.alpha, &s.frame.gravity}) *v = r.vec3();
  s.last_energy = r.get<double>();
  s.u.resize(n);
  s.rot.resize(n);
  r.get_doubles(s.u.front().data(), 3 * n);
  r.get_doubles(s.rot.front().data(), 9 * n);
  return s;
}

EarlierRows read_earlier_fsi_rows(const std::string& fluid_checkpoint) {
  EarlierRows out;
  out.fluid = cfd::read_earlier_samples(fluid_checkpoint);
  if (out.fluid.empty()) return out;
  const auto csv = std::filesystem::path(fluid_checkpoint).parent_path() / "forces.csv";
  const io::CsvTable t = io::read_csv(csv.string());
  for (const std::string& c : fsi_forces_columns())
    if (!t.has(c)) throw InputError(fmt::format("{}: column '{}' missing: not the forces.csv of a flexible-wing run",
                                                csv.string(), c));
  for (const auto& row : t.rows) {
    auto at = [&](const std::string& c) { return row[t.column(c)]; };
    WingDeformation d;
    d.twist = at("twist_08R_deg") * kDeg;
    d.bending = at("bending_08R_deg") * kDeg;
    d.tip_deflection = at("tip_deflection_m");
    for (std::size_t n = 0; n < kAoaStations.size(); ++n)
      d.local_aoa[n] = at(fmt::format("aoa_{:.1f}R_deg", kAoaStations[n])) * kDeg;
    d.elastic_energy = at("elastic_energy_J");
    d.kinetic_energy = at("kinetic_energy_J");
    d.min_volume_ratio = at("min_volume_ratio");
    d.coupling_iterations = int(at("coupling_iterations"));
    d.interface_residual = at("interface_residual");
    d.shell_iterations = int(at("shell_iterations"));
    out.wing.push_back(d);
  }
  return out;
}

}  // namespace flexfly::coupling
