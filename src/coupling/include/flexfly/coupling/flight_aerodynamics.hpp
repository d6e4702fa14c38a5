#pragma once
// The aerodynamics of the free flight (free_flight.hpp): the loads the air puts on the wings and
// the body at one step of the staggered coupling. The coupling places the wings on the body
// predicted at t(n+1) and asks one of these for the loads there: the quasi-steady blade-element
// model (each wing on its own), the fluid solver (flight_cfd.hpp: both wings and the body in
// one flow), or none (the check that the coupled run is the beam's own motion). One coupling
// loop serves them all.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "flexfly/beam/hawkmoth.hpp"
#include "flexfly/beam/measures.hpp"
#include "flexfly/beam/wing_loads.hpp"
#include "flexfly/coupling/wingbeat.hpp"
#include "flexfly/model/kinematics.hpp"
#include "flexfly/model/planform.hpp"
#include "flexfly/quasisteady/blade_element.hpp"

namespace flexfly::coupling {

// One wing at one step: its kinematics of the wingbeat (time counted from the wingbeat's
// start), its base's motion over the step (detail::advance(base_start, h) is the base at
// t(n+1)) and its pose at t(n+1).
struct WingOnBody {
  std::shared_ptr<const model::Kinematics> kinematics;
  double wingbeat_start = 0;     // s
  detail::BaseState base_start;  // at t(n)
  Pose pose;                     // at t(n+1)
};

// The flight at t = 0: the body as built, the first wingbeat's kinematics on the bases held
// there. Where a CFD builds its grids (a restart too: its grids are the straight run's).
struct FlightStart {
  beam::State state;
  std::array<WingOnBody, 2> wings;  // left, right
};

// What the aerodynamics sees at one step.
struct FlightStep {
  double t = 0;  // t(n), s
  double h = 0;  // the step, s
  bool tethered = false;
  std::array<WingOnBody, 2> wings;  // left, right
  const beam::HawkmothBody* body = nullptr;
  const beam::State* state = nullptr;  // the body at t(n)
  beam::RigidMotion motion;            // the body's rigid motion at t(n) (at rest when tethered)
  const FlightStart* start = nullptr;
};

// The loads at t(n+1), global components: each wing's aerodynamic force and moment about its
// base, and the body's own per beam node (force, moment about the node; empty: none).
struct FlightAeroLoads {
  std::array<beam::WingBaseLoad, 2> wings;
  std::vector<Vec3> body_force, body_moment;
};

class FlightAerodynamics {
public:
  virtual ~FlightAerodynamics() = default;
  // Called once per step, in order; throws SolverError (naming the step) when it fails.
  virtual FlightAeroLoads loads(const FlightStep& step) = 0;
  virtual std::string name() const = 0;
};

// The blade-element model of each wing (quasisteady/), evaluated at the wing's pose.
class QuasiSteadyFlight final : public FlightAerodynamics {
public:
  QuasiSteadyFlight(const model::Planform& planform, const quasisteady::QuasiSteadyParams& params);
  FlightAeroLoads loads(const FlightStep& step) override;
  std::string name() const override { return "quasi-steady"; }

private:
  quasisteady::BladeElementModel qs_;
};

// No air: gravity and the wings' inertia alone move the body.
class NoAerodynamics final : public FlightAerodynamics {
public:
  FlightAeroLoads loads(const FlightStep& step) override;
  std::string name() const override { return "none"; }
};

}  // namespace flexfly::coupling
