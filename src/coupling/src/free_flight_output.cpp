#include "flexfly/coupling/free_flight_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <memory>
#include <numbers>
#include "flexfly/core/units.hpp"
#include "flexfly/cfd/flapping_output.hpp"
#include "flexfly/coupling/flight_cfd.hpp"

namespace flexfly::coupling {

StepsCsv::StepsCsv(const std::string& path)
    : csv_(path, {"t_s", "com_x_m", "com_y_m", "com_z_m", "com_vx_m_per_s", "com_vy_m_per_s", "com_vz_m_per_s",
                  "thoracic_angle_deg", "abdominal_angle_deg", "aero_force_x_N", "aero_force_y_N", "aero_force_z_N",
                  "aero_moment_y_Nm", "body_aero_moment_y_Nm", "coupling_evaluations", "coupling_residual"}) {}

// A restarted flight's records first.
void StepsCsv::begin(const FreeFlight& sim) {
  for (const StepRecord& sr : sim.result().steps) write(sr);
}

void StepsCsv::after_step(const FreeFlight& sim) { write(sim.latest()); }

void StepsCsv::write(const StepRecord& sr) {
  const Vec3& fa = sr.aero_force;
  csv_.row({sr.t, sr.com.x(), sr.com.y(), sr.com.z(), sr.com_velocity.x(), sr.com_velocity.y(),
            sr.com_velocity.z(), sr.thoracic_angle / kDeg, sr.abdominal_angle / kDeg, fa.x(), fa.y(), fa.z(),
            sr.aero_moment.y(), sr.body_aero_moment.y(), double(sr.coupling_iterations), sr.coupling_residual});
}

WingbeatsCsv::WingbeatsCsv(const std::string& path)
    : csv_(path, {"wingbeat", "tethered", "t0_s", "t1_s", "frequency_Hz", "stroke_plane_deg",
                  "positional_offset_deg", "feathering_offset_deg", "mean_aero_force_x_N", "mean_aero_force_y_N",
                  "mean_aero_force_z_N", "mean_aero_moment_y_Nm", "mean_body_aero_moment_y_Nm", "mean_com_x_m",
                  "mean_com_z_m",
                  "mean_thoracic_angle_deg", "mean_abdominal_angle_deg"}) {}

void WingbeatsCsv::begin(const FreeFlight& sim) {
  for (const WingbeatRecord& rec : sim.result().beats) write(rec);
}

void WingbeatsCsv::after_step(const FreeFlight& sim) {
  if (sim.wingbeat_ended()) write(sim.result().beats.back());
}

void WingbeatsCsv::write(const WingbeatRecord& rec) {
  constexpr double pi = std::numbers::pi;
  csv_.row({double(rec.index), rec.tethered ? 1.0 : 0.0, rec.t0, rec.t1, rec.frequency, rec.stroke_plane * 180 / pi,
            rec.positional_offset * 180 / pi, rec.feathering_offset * 180 / pi, rec.mean_aero_force.x(),
            rec.mean_aero_force.y(), rec.mean_aero_force.z(), rec.mean_aero_moment.y(),
            rec.mean_body_aero_moment.y(), rec.mean_com.x(),
            rec.mean_com.z(), rec.mean_thoracic_angle * 180 / pi, rec.mean_abdominal_angle * 180 / pi});
}

FlightFrames::FlightFrames(std::string dir, const model::Planform& planform)
    : dir_(std::move(dir)),
      mesh_(model::mesh_planform(planform, model::WingMeshOptions{12, 2})),
      pvd_(dir_ + "/free_flight.pvd") {
  std::filesystem::create_directories(dir_);
}

// Ten frames per wingbeat: the body's nodes and elements, and both wings.
void FlightFrames::after_step(const FreeFlight& sim) {
  if (sim.step_in_wingbeat() % std::max(1, sim.params().steps_per_wingbeat / 10) != 0) return;
  const beam::State& s = sim.state();
  io::SurfaceMesh m;
  for (const beam::NodeState& n : s.nodes) m.points.push_back(n.x);
  for (const beam::Element& e : sim.body().model.elements) m.lines.push_back({e.i, e.j});
  for (int side = 0; side < 2; ++side) {
    const int base = static_cast<int>(m.points.size());
    // The left wing is the mirror image: its frame W = diag(1,1,-1) keeps the planform in x'y'.
    for (const Vec3& p : mesh_.points) m.points.push_back(sim.wing_poses()[side].to_global(p));
    for (const auto& t : mesh_.triangles) m.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  }
  const std::string name = fmt::format("frame_{:06d}.vtp", s.step);
  io::write_vtp(dir_ + "/" + name, m);
  pvd_.add(s.time, name);
}

void FlightFrames::end(const FreeFlight&) { pvd_.write(); }

Observers<FreeFlight> free_flight_observers(const std::string& dir, const model::Planform& planform) {
  std::filesystem::create_directories(dir);
  Observers<FreeFlight> o;
  o.push_back(std::make_unique<StepsCsv>(dir + "/free_flight_steps.csv"));
  o.push_back(std::make_unique<WingbeatsCsv>(dir + "/free_flight_wingbeats.csv"));
  o.push_back(std::make_unique<FlightFrames>(dir + "/vtk", planform));
  return o;
}

namespace {

// An observer of the flow of a CFD free flight: begins at the first step the flow exists (the
// grids are built there) and forwards every later step.
class OfFlightCfd : public Observer<FreeFlight> {
public:
  using Make = std::function<std::unique_ptr<cfd::FlappingObserver>(const cfd::FlappingWingsCfd&)>;
  explicit OfFlightCfd(Make make) : make_(std::move(make)) {}
  void after_step(const FreeFlight& sim) override {
    const auto* f = dynamic_cast<const FlightCfd*>(&sim.aerodynamics());
    if (!f || !f->started()) return;
    if (!inner_) {
      inner_ = make_(f->cfd());
      inner_->begin(f->cfd());
    }
    inner_->after_step(f->cfd());
  }
  void end(const FreeFlight& sim) override {
    if (inner_) inner_->end(dynamic_cast<const FlightCfd&>(sim.aerodynamics()).cfd());
  }

private:
  Make make_;
  std::unique_ptr<cfd::FlappingObserver> inner_;
};

}  // namespace

Observers<FreeFlight> flight_cfd_observers(const std::string& dir, const std::vector<double>& phases) {
  Observers<FreeFlight> o;
  // Made after the flow's first step: its samples so far are all written at its begin.
  o.push_back(std::make_unique<OfFlightCfd>([dir](const cfd::FlappingWingsCfd& cfd) {
    return std::make_unique<cfd::FlappingForcesCsv>(dir + "/forces.csv", cfd, cfd.history());
  }));
  if (!phases.empty())
    o.push_back(std::make_unique<OfFlightCfd>([dir, phases](const cfd::FlappingWingsCfd&) {
      return std::make_unique<cfd::FlappingSnapshots>(dir, phases);
    }));
  return o;
}

}  // namespace flexfly::coupling
