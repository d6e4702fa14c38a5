#pragma once
// The wings on the body at one instant and over one wingbeat, shared by the free flight
// (free_flight.hpp) and its linearisation (pitch_stability.hpp).
#include <array>
#include <memory>

#include "flexfly/beam/measures.hpp"
#include "flexfly/beam/wing_loads.hpp"
#include "flexfly/coupling/free_flight_params.hpp"
#include "flexfly/model/kinematics.hpp"
#include "flexfly/quasisteady/blade_element.hpp"
#include "flexfly/quasisteady/wing_inertia.hpp"

namespace flexfly::coupling::detail {

// Kinematic parameters of one wingbeat (absolute values; offsets relative to the kinematics'
// own means).
struct BeatKinematics {
  double frequency, stroke_plane, positional_offset, feathering_offset;
};

model::FlappingParams flapping(const model::FlappingParams& base, const BeatKinematics& k,
                               model::WingSide side);

// Body state of the point that carries a wing.
struct BaseState {
  Vec3 x, v, a;
  Mat3 R;
  Vec3 omega, alpha;
};

// The base's motion over a step (Piperno & Farhat's predictor): from its state at t(n), the
// state tau later with constant accelerations, x + tau v + tau^2/2 a and R turned by
// exp(tau omega + tau^2/2 alpha). advance(start, h) is the body point predicted at t(n+1).
BaseState advance(const BaseState& start, double tau);
// The start of that motion for the body point at node n, carried by the body's rigid motion.
BaseState base_start(const beam::NodeState& n, const beam::RigidMotion& rm);
// The start of a held (tethered) base: at rest at node n.
BaseState held_base(const beam::NodeState& n);

// The wing's pose on the base: the kinematics' pose at t_local turned by the base (the
// kinematics' frame turns with the body), at the base's position.
Pose wing_pose(const model::Kinematics& kin, double t_local, const BaseState& b);
// The wing's inertial reaction on its base (gravity included) in pose p on base b.
beam::WingBaseLoad wing_inertial_load(const Pose& p, const BaseState& b, const quasisteady::WingInertia& wi,
                                      const Vec3& g);

struct WingResult {
  beam::WingBaseLoad aero, inertial;
  Pose pose;
};

// One wing at one instant: kinematic-frame pose carried by the body point's motion.
WingResult evaluate_wing(const model::Kinematics& kin, double t_local, const BaseState& b,
                         const quasisteady::BladeElementModel& qs,
                         const quasisteady::WingInertia& wi, const Vec3& g);

// The body with the wings' mean inertia lumped into the wing-base nodes, the wing models and
// the initial state (what the free-flight loop and its linearisation both start from).
struct FlightSetup {
  beam::HawkmothBody body;
  std::unique_ptr<quasisteady::BladeElementModel> qs;
  quasisteady::WingInertia wi;
  beam::State s;
  std::array<Mat3, 2> lumped{Mat3::Zero(), Mat3::Zero()};  // per wing, reference axes
  double weight = 0, body_length = 0;
};
FlightSetup make_setup(const FreeFlightParams& P, const model::Planform& planform);

// Mean aerodynamic + inertial force and moment about the CoM (global) over one wingbeat of the
// body held in state `s` and moving rigidly with CoM velocity `v` and angular velocity `omega`
// (the pose is held: the quasi-steady linearisation of the body's velocity), midpoint rule.
struct Mean {
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero(), aero_force = Vec3::Zero();
};
Mean wingbeat_mean(const FreeFlightParams& P, const BeatKinematics& k, const FlightSetup& S,
                   const beam::State& s, int samples, const Vec3& v = Vec3::Zero(),
                   const Vec3& omega = Vec3::Zero());

// Tethered trim (free_flight.hpp, FreeFlightParams::trim).
BeatKinematics trim(const FreeFlightParams& P, BeatKinematics k, const FlightSetup& S);

BeatKinematics baseline_kinematics(const FreeFlightParams& P, const FlightSetup& S);

// Free-flight trim (FreeFlightParams::free_trim): offsets (positional, feathering, stroke plane,
// frequency) to the tethered baseline, from open-loop free flights fitted by the linearised
// model (pitch_stability.hpp).
Eigen::Vector4d free_trim_offsets(const FreeFlightParams& P, const model::Planform& planform);

}  // namespace flexfly::coupling::detail
