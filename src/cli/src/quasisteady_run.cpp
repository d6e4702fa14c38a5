#include "quasisteady_run.hpp"

#include <fmt/format.h>
#include <numbers>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "case_loading.hpp"
#include "case_model.hpp"
#include "flexfly/core/units.hpp"
#include "flexfly/io/csv.hpp"
#include "flexfly/io/output_file.hpp"
#include "flexfly/io/vtk.hpp"
#include "flexfly/model/wing_mesh.hpp"

namespace flexfly::cli {
namespace {

// Omega and the rotation axis that C_v and C_h are normalised with (design notes 3). A flapping
// wing uses U_ref / R = 2 Phi f and the stroke-plane normal.
quasisteady::CoefficientReference coefficient_reference(const io::Case& c) {
  quasisteady::CoefficientReference r;
  const std::string& type = c.string("kinematics.type");
  if (type == "revolving") {
    r.omega = c.real("revolving.omega");
  } else {
    r.omega = derived_quantities(c).U_ref / c.real("wing.R");
    const double beta = type == "morphing" ? case_morphing_wing(c).stroke_plane
                                           : c.real("flapping.stroke_plane") * kDeg;
    r.axis = rot_y(beta) * Vec3::UnitZ();
  }
  return r;
}

void write_wing_frames(const io::Case& c, const model::Planform& wing,
                       const model::Kinematics& k, const std::vector<double>& times,
                       const std::string& dir) {
  const long frames = c.integer("output.vtk_frames");
  if (frames == 0) return;
  model::WingMeshOptions mo;
  mo.span_intervals = static_cast<int>(c.integer("wing.mesh_span_intervals"));
  const model::WingMesh mesh = model::mesh_planform(wing, mo);
  std::filesystem::create_directories(std::filesystem::path(dir) / "wing");
  io::PvdWriter pvd((std::filesystem::path(dir) / "wing.pvd").string());
  // A morphing wing's surface carries its measured deformation d(x', y', t) (wing frame).
  std::optional<capture::MorphingWing> morphing;
  if (c.string("kinematics.type") == "morphing") morphing = case_morphing_wing(c);
  const std::size_t n = times.size();
  const long count = std::min<long>(frames, static_cast<long>(n));
  for (long f = 0; f < count; ++f) {
    const std::size_t i = count == 1 ? 0 : static_cast<std::size_t>(f * (n - 1) / (count - 1));
    const Pose pose = k.pose(times[i]);
    io::SurfaceMesh s;
    s.triangles = mesh.triangles;
    io::DataArray vel{"velocity_m_s", 3, {}};
    for (const auto& p0 : mesh.points) {
      Vec3 p = p0, v_rel = Vec3::Zero();
      if (morphing) {
        p += morphing->displacement(p0.x(), p0.y(), times[i]);
        v_rel = pose.rotation * morphing->displacement_rate(p0.x(), p0.y(), times[i]);
      }
      s.points.push_back(pose.to_global(p));
      const Vec3 v = pose.point_velocity(p) + v_rel;
      vel.values.insert(vel.values.end(), {v.x(), v.y(), v.z()});
    }
    s.point_data.push_back(std::move(vel));
    const std::string name = fmt::format("wing/wing_{:05d}.vtp", f);
    io::write_vtp((std::filesystem::path(dir) / name).string(), s);
    pvd.add(times[i], name);
  }
  pvd.write();  // last: wing.pvd names only frames that are whole
}

}  // namespace

nlohmann::json phase_average_json(const PhaseAverage& a) {
  return {{"from_deg", a.from / kDeg}, {"to_deg", a.to / kDeg},       {"Cv", a.cv},
          {"Ch", a.ch},               {"Cv_over_Ch", a.cv / a.ch},  {"Fv_N", a.vertical_force},
          {"Q_Nm", a.axis_torque},    {"P_aero_W", a.power_aero},   {"P_inertial_W", a.power_inertial},
          {"duration_s", a.duration}};
}

RunSummary run_quasisteady(const io::Case& c, const model::Planform& wing, double aoa_deg,
                           const std::string& dir) {
  std::filesystem::create_directories(dir);
  const auto kin = model::make_kinematics(case_kinematics(c, aoa_deg));
  const double end = case_end_time(c, *kin);
  const quasisteady::BladeElementModel bem(wing, case_quasisteady_params(c));
  const int n = static_cast<int>(case_step_count(c, end));  // at most kMaxSteps
  const std::vector<double> times = time_grid(0, end, n);
  std::optional<quasisteady::WingInertia> inertia;
  if (c.real("wing.mass") > 0) inertia = quasisteady::plate_inertia_for_mass(wing, c.real("wing.mass"));
  const TimeSeries ts = quasisteady::simulate(
      *kin, bem, times, coefficient_reference(c), inertia ? &*inertia : nullptr);

  io::CsvWriter csv((std::filesystem::path(dir) / "forces.csv").string(),
                    quasisteady::csv_columns());
  for (const auto& s : ts.samples) csv.row(quasisteady::csv_row(s));
  csv.close();
  write_wing_frames(c, wing, *kin, times, dir);

  RunSummary r;
  r.aoa_deg = aoa_deg;
  r.end_time = end;
  r.samples = static_cast<int>(ts.samples.size());
  const double swept = ts.samples.back().revolution_angle;
  if (std::isfinite(swept)) {
    if (swept >= std::numbers::pi) r.unsteady = phase_average(ts, 0, std::numbers::pi);
    if (swept >= 6 * std::numbers::pi - 1e-9) r.steady = phase_average(ts, 4 * std::numbers::pi, 6 * std::numbers::pi);
  }
  nlohmann::json j;
  j["title"] = case_title(c);
  j["aero"] = c.string("aero");
  j["kinematics"] = kin->kind();
  j["aoa_deg"] = aoa_deg;
  j["end_time_s"] = end;
  j["samples"] = r.samples;
  const DerivedQuantities d = derived_quantities(c);
  j["U_ref_m_s"] = d.U_ref;
  j["Re"] = d.Re;
  j["S2_m4"] = wing.S2();
  j["S3_m5"] = wing.S3();
  if (r.unsteady) j["unsteady"] = phase_average_json(*r.unsteady);
  if (r.steady) j["steady"] = phase_average_json(*r.steady);
  io::write_file_atomically((std::filesystem::path(dir) / "summary.json").string(), j.dump(2) + "\n");
  return r;
}

}  // namespace flexfly::cli
