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
// start), its base's state at t(n+1) (position, velocity, acceleration, turn, angular velocity
// and acceleration) and its pose there.
struct WingOnBody {
  std::shared_ptr<const model::Kinematics> kinematics;
  double wingbeat_start = 0;   // s
  detail::BaseState base_end;  // at t(n+1)
  Pose pose;                   // at t(n+1)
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
  bool repeatable = false;  // the coupling may repeat this step (repeat_step)
  std::array<WingOnBody, 2> wings;  // left, right
  const beam::HawkmothBody* body = nullptr;
  const beam::State* state = nullptr;     // the body at t(n)
  std::vector<beam::NodeState> body_end;  // its nodes at t(n+1), predicted or a coupling iterate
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
  // The next loads() computes the last step again, from t(n), with the grids placed anew (the
  // strong coupling's sub-iterations).
  virtual void repeat_step() {}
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
