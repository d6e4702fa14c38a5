#include "flexfly/cfd/revolving_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <numbers>

#include "flexfly/cfd/wing_sections.hpp"
#include "flexfly/fluid/output.hpp"
#include "flexfly/overset/hawkmoth.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::cfd {
namespace {
constexpr double deg = kDeg;
}

std::vector<std::string> forces_columns() {
  return {"t_s",  "revolution_angle_deg", "Fx_N", "Fy_N", "Fz_N",       "Mx_base_Nm",       "My_base_Nm",
          "Mz_base_Nm", "Fv_N",           "Q_Nm", "P_aero_W", "Cv", "Ch", "Cv_viscous", "Ch_viscous",
          "subiterations", "residual"};
}

std::vector<double> forces_row(const RevolvingSample& s) {
  const ForceSample& q = s.loads;
  return {q.t,          q.revolution_angle / deg, q.force.x(),       q.force.y(),       q.force.z(),
          q.torque_base.x(), q.torque_base.y(),   q.torque_base.z(), q.vertical_force,  q.axis_torque,
          q.power_aero, q.cv,                     q.ch,              s.viscous.cv,      s.viscous.ch,
          double(s.subiterations), s.residual};
}

std::vector<RevolvingSample> read_earlier_samples(const std::string& checkpoint) {
  const auto csv = std::filesystem::path(checkpoint).parent_path() / "forces.csv";
  if (!std::filesystem::exists(csv)) return {};
  const io::CsvTable t = io::read_csv(csv.string());
  const bool split = t.has("Cv_viscous") && t.has("Ch_viscous");
  std::vector<RevolvingSample> out;
  for (const auto& r : t.rows) {
    RevolvingSample s;
    ForceSample& q = s.loads;
    q.t = r[t.column("t_s")];
    q.revolution_angle = r[t.column("revolution_angle_deg")] * deg;
    q.force = Vec3(r[t.column("Fx_N")], r[t.column("Fy_N")], r[t.column("Fz_N")]);
    q.torque_base = Vec3(r[t.column("Mx_base_Nm")], r[t.column("My_base_Nm")], r[t.column("Mz_base_Nm")]);
    q.vertical_force = r[t.column("Fv_N")];
    q.axis_torque = r[t.column("Q_Nm")];
    q.power_aero = r[t.column("P_aero_W")];
    q.cv = r[t.column("Cv")];
    q.ch = r[t.column("Ch")];
    if (split) s.viscous = {r[t.column("Cv_viscous")], r[t.column("Ch_viscous")]};
    s.subiterations = int(r[t.column("subiterations")]);
    s.residual = r[t.column("residual")];
    out.push_back(s);
  }
  return out;
}

ForcesCsv::ForcesCsv(const std::string& path, std::vector<RevolvingSample> earlier)
    : csv_(path, forces_columns()), earlier_(std::move(earlier)) {}

bool ForcesCsv::is_new(const RevolvingSample& s) const {
  return earlier_.empty() || s.loads.t > earlier_.back().loads.t;
}

void ForcesCsv::begin(const RevolvingWingCfd& sim) {
  for (const RevolvingSample& e : earlier_) csv_.row(forces_row(e));
  if (is_new(sim.latest())) csv_.row(forces_row(sim.latest()));
}

void ForcesCsv::after_step(const RevolvingWingCfd& sim) {
  if (is_new(sim.latest())) csv_.row(forces_row(sim.latest()));
}

FlowSnapshots::FlowSnapshots(std::string dir, std::vector<double> angles)
    : dir_(std::move(dir)), angles_(std::move(angles)), flow_pvd_((std::filesystem::path(dir_) / "flow.pvd").string()) {
  std::sort(angles_.begin(), angles_.end());
  if (!angles_.empty()) std::filesystem::create_directories(std::filesystem::path(dir_) / "flow");
}

void FlowSnapshots::begin(const RevolvingWingCfd& sim) {
  while (next_ < angles_.size() && angles_[next_] < sim.angle()) ++next_;
}

void FlowSnapshots::after_step(const RevolvingWingCfd& sim) {
  if (next_ >= angles_.size() || sim.angle() < angles_[next_]) return;
  write(sim);
  while (next_ < angles_.size() && angles_[next_] <= sim.angle()) ++next_;
}

void FlowSnapshots::write(const RevolvingWingCfd& sim) {
  const double angle = sim.angle(), t = sim.latest().loads.t;
  const std::string folder = (std::filesystem::path(dir_) / "flow").string();
  const std::string base = fmt::format("flow_{:04.0f}deg", angle / kDeg);
  const std::string vtm = fluid::write_vtk(sim.solver(), folder, base);
  flow_pvd_.add(t, "flow/" + std::filesystem::path(vtm).filename().string());
  flow_pvd_.write();
  // The span axis turned with the wing.
  const Vec3 span = rot_z(angle) * (overset::revolving_wing_rotation(sim.kinematics().aoa, 0) * Vec3::UnitX());
  const auto files = write_wing_sections(sim.solver(), sim.wing_block(), Vec3::Zero(), span,
                                         sim.wing_length() / sim.scales().length, {0.5, 0.8}, folder, base);
  // One time series per kind (surface.pvd, section_0.5R.pvd, ...) next to flow.pvd.
  for (const std::string& f : files) add_to_series(f.substr(base.size() + 1, f.size() - base.size() - 5), t, f);
}

void FlowSnapshots::add_to_series(const std::string& kind, double t, const std::string& file) {
  auto it = series_.find(kind);
  if (it == series_.end())
    it = series_.emplace(kind, io::PvdWriter((std::filesystem::path(dir_) / (kind + ".pvd")).string())).first;
  it->second.add(t, "flow/" + file);
  it->second.write();
}

void Checkpoints::after_step(const RevolvingWingCfd& sim) {
  if (every_ > 0 && sim.steps() % every_ == 0) sim.solver().write_checkpoint(path_);
}

void Checkpoints::end(const RevolvingWingCfd& sim) { sim.solver().write_checkpoint(path_); }

}  // namespace flexfly::cfd
