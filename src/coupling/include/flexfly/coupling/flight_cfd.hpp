#pragma once
// The free flight's aerodynamics computed by the fluid solver (thesis 4.2.4, Fig. 4.6): both
// wings and the body in one overset flow (cfd/flapping_wings.hpp), the grids placed at every
// step on the body the coupling predicts at t(n+1).
//
// - Each wing's grid is carried by its wing-base node: its kinematics (CarriedKinematics) are
//   the wingbeat's flapping kinematics turned and moved by the base's motion over the step, so
//   that the wall velocity is the closed form of both.
// - The body grid follows the beam's deformed axis (beam_centreline): every cross-section of the
//   body-fitted O-grid moves rigidly with the axis point of its arc coordinate, its frame
//   interpolated between the beam nodes' triads; the abdomen bends with the joint elements.
// - The background stays fixed (the fluid at rest far away needs no frame change), its uniform
//   core large enough for the flight: FlappingGrid::background_margin around the wings' sweep
//   on the body held as it is at the start. A step whose wing grids leave the core stops the
//   run (SolverError naming the time).
// - The overset assembly is redone after every step (the wings move relative to the body).
// - The body's own loads go to the beam's axis nodes: each wall face's force to the axis node
//   nearest its centre, with the moment of its offset, so that their sum and moment are the
//   body's wall loads.
#include <memory>
#include <optional>
#include <vector>

#include "flexfly/beam/hawkmoth.hpp"
#include "flexfly/cfd/flapping_wings.hpp"
#include "flexfly/coupling/flight_aerodynamics.hpp"
#include "flexfly/model/body.hpp"
#include "flexfly/overset/body_grid.hpp"

namespace flexfly::coupling {

// A wing's kinematics on a moving base: the pose at time t (s) of the wingbeat's kinematics at
// t - wingbeat_start, turned and carried by the base, whose state at t_end is given and which
// moves with constant accelerations about it (detail::advance; exact at t_end, where the grid is
// placed, and the rates there are the base's). The coupling sets it before every step.
class CarriedKinematics final : public model::Kinematics {
public:
  void set(std::shared_ptr<const model::Kinematics> wingbeat, double wingbeat_start, const detail::BaseState& base,
           double t_end);
  Pose pose(double t) const override;
  model::StrokeAngles angles(double t) const override;
  double period() const override;
  double end_time() const override;
  std::string kind() const override;

private:
  std::shared_ptr<const model::Kinematics> k_;
  double t0_ = 0, tend_ = 0;
  detail::BaseState base_{};
};

// The body of revolution of the CFD for the beam's body: its head, thorax and abdomen (joint
// included) with the beam's masses, lengths and diameters, thorax centre at the origin.
model::BodyModel flight_body_model(const beam::HawkmothBodyParams& p);

// The deformed axis of the beam body as the body grid's centreline (overset/body_grid.hpp):
// body-frame axial coordinate x (origin at the thorax centre) -> the axis point at arc
// coordinate s = s_c - x from the head's front node (s_c: the thorax centre's), linear between
// the axis nodes `nodes`, and its frame R_k G_k interpolated on SO(3), G_k the section's frame
// in the body as built (the thoracic pitch, the static abdominal flexion behind the middle joint
// element); beyond the end nodes, straight along their frames. `smoothing` > 0 (m): each frame
// averaged over that much arc around its point, so that a bend at the joint turns the grid's
// sections over that length (the body grid's outer sections would cross at a kink).
overset::Centreline beam_centreline(const beam::HawkmothBody& body, const std::vector<beam::NodeState>& nodes,
                                    double smoothing = 0);

struct FlightCfdSettings {
  cfd::FlappingCfdSettings cfd;  // grids and solver; the flight sets the time step per wingbeat
  bool body = true;              // the body in the flow (false: the wings alone)
  overset::BodyGridSettings body_grid;
  // The arc over which the body grid's sections turn where the axis bends (beam_centreline), in
  // the body's largest diameters: a bend theta keeps cells r from the axis positive for
  // r theta < this length (1 diameter: 38 deg at the default grid's outer face, 15 mm out).
  double bend_smoothing = 1.0;
  double rho = 1.225, nu = 1.5e-5;  // air (kg/m^3, m^2/s)
};

class FlightCfd final : public FlightAerodynamics {
public:
  // `planform`: the wing (wing frame, metres); `wing_mass`: per wing (the inertial power of the
  // CFD samples). The grids are built at the first step, where the wings' first kinematics and
  // the body are known. A restart (settings.cfd.restart, the fluid checkpoint, with
  // settings.cfd.background of the run it continues) reads the flow there; `earlier`: the CFD
  // samples of that run (kept in the history).
  FlightCfd(const model::Planform& planform, double wing_mass, const FlightCfdSettings& settings,
            std::vector<cfd::FlappingSample> earlier = {});
  FlightAeroLoads loads(const FlightStep& step) override;
  std::string name() const override { return "cfd"; }

  bool started() const { return bool(cfd_); }
  const cfd::FlappingWingsCfd& cfd() const { return *cfd_; }

private:
  void start(const FlightStep& step);
  void place_body(const FlightStep& step);
  void repeat_step() override { repeat_ = true; }
  void check_core(double t) const;
  double bend_smoothing() const;  // m
  std::vector<Vec3> body_nodes(const std::vector<beam::NodeState>& axis) const;
  void spread_body_loads(const std::vector<beam::NodeState>& nodes, FlightAeroLoads& out) const;

  model::Planform planform_;
  double wing_mass_ = 0;
  FlightCfdSettings s_;
  std::array<std::shared_ptr<CarriedKinematics>, 2> carried_;
  std::optional<overset::BodyGridGenerator> body_grid_;
  const beam::HawkmothBody* body_ = nullptr;
  std::unique_ptr<cfd::FlappingWingsCfd> cfd_;
  cfd::FlappingWingsCfd::StepStart step_start_;
  bool repeat_ = false;
  std::vector<cfd::FlappingSample> earlier_;
};

}  // namespace flexfly::coupling
