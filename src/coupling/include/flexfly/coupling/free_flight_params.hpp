#pragma once
// Free flight of the hawkmoth body with quasi-steady wing aerodynamics and the PD controller
// (thesis 4.2.4, with the blade-element model in place of the CFD solver).
//
// Staggered coupling after Piperno & Farhat (2001) (thesis Fig. 4.6): (1) predict the body at
// t(n+1) from displacement, velocity and acceleration at t(n); (2) place the wings there with
// their kinematics at t(n+1); (3) evaluate the wings' aerodynamic loads and inertial reactions;
// (4) advance the body (beam/ Newmark) with those loads on the wing-base nodes.
//
// The wing kinematics are defined in a frame that turns with the thorax and coincides with the
// global frame at t = 0 (the tethered pose): the stroke plane angle is measured from the
// horizontal at the start, as in Table 4.1. The first `tethered_wingbeats` hold the body fixed;
// then it is free. The controller acts at the end of every free wingbeat on that wingbeat's
// averages and sets the next wingbeat's kinematics = baseline + change.
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "flexfly/beam/dynamics.hpp"
#include "flexfly/beam/hawkmoth.hpp"
#include "flexfly/beam/pd_controller.hpp"
#include "flexfly/model/kinematics.hpp"
#include "flexfly/quasisteady/blade_element.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::coupling {

struct FreeFlightParams {
  beam::HawkmothBodyParams body;
  // Baseline wing kinematics of the right wing (the left is its mirror image); `hinge` and
  // `side` are ignored: the wing bases are the body's wing-base nodes.
  model::FlappingParams kinematics = model::harmonic_flapping(26.0, 1.71, 24.0 * kDeg,
                                                              std::numbers::pi / 2, -50.0 * kDeg);
  quasisteady::QuasiSteadyParams aero;
  double wing_mass = 35e-6;               // kg per wing (Table 4.1)
  int steps_per_wingbeat = 100;           // >= 8
  int wingbeats = 20;                     // free + tethered
  int tethered_wingbeats = 1;             // thesis: the first wingbeat is tethered
  // Trim of the baseline from tethered wingbeats before the run: frequency, positional-angle
  // offset and stroke plane angle such that the tethered wingbeat's mean aerodynamic force
  // balances the weight and its mean pitching moment about the CoM vanishes (Newton on three
  // tethered quasi-steady wingbeats, no body motion). The thesis refined its kinematics with the
  // controller instead (4.3.1).
  bool trim = true;
  // Release: false = from rest (the thesis's tether). A body released from rest under periodic
  // loads keeps a mean velocity equal to minus the free periodic motion's velocity at the
  // release phase (for the rigid body v(t) = v0 + int a, whose periodic part has zero mean), a
  // kick of the tether, not of the flight. true = released with that periodic velocity,
  // v0 = -(1/T) int_0^T int_0^t a, from the rigid body's accelerations under the tethered
  // wingbeats' loads (linear and angular), so that the free motion starts on its periodic orbit
  // (to first order).
  bool periodic_release = true;
  // Trim of the FREE periodic motion (after the tethered trim): the free body feels mean
  // loads that the tethered wingbeat does not (its own intra-wingbeat motion changes the wings'
  // velocities: about -6% vertical force and a nose-down moment here). An open-loop free run of
  // `free_trim_wingbeats` (after the tethered ones) is fitted, beat means of X, Z and pitch, by
  // the linearised model (pitch_stability.hpp) with an unknown initial velocity and a constant
  // load disturbance; the positional offset, stroke plane and frequency that cancel the
  // disturbance are added to the baseline (one Newton step each, `free_trim_iterations`).
  bool free_trim = true;
  int free_trim_wingbeats = 5;
  int free_trim_iterations = 2;
  bool controller = true;
  // Coupling of the free steps: 1 = staggered (the thesis's, one aerodynamic evaluation per
  // step); more = strong coupling, at most this many evaluations per step, until the loads on
  // the beam change by less than `coupling_tolerance` (relative), Aitken-relaxed from
  // `relaxation`.
  int coupling_iterations = 1;
  // The first this fraction of a wingbeat whose kinematics changed blends the previous
  // wingbeat's pose into the new (blended_kinematics.hpp); 0: the new kinematics at once (a jump
  // of the pose by the change of the positional offset or stroke plane, which a fluid grid cannot
  // follow: the CFD cases set 0.2).
  double kinematics_blend = 0;
  double coupling_tolerance = 1e-3;
  double relaxation = 0.5;
  // Open-loop changes of the kinematic parameters per wingbeat (positional offset, feathering
  // offset, stroke plane, frequency; rad, rad, rad, Hz), added to the baseline (and to the
  // controller's output); wingbeat i uses entry i, missing entries are zero. For response
  // experiments (the check of the linearised model, pitch_stability.hpp).
  std::vector<Eigen::Vector4d> open_loop_changes;
  beam::PdGains gains = default_gains();
  // Controller targets: CoM X and Z relative to the start (m), thoracic angle (rad; NaN = the
  // initial thoracic angle, body.thoracic_angle).
  double target_dx = 0, target_dz = 0;
  double target_pitch = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector4d limits = Eigen::Vector4d(0.3, 0.3, 0.3, 5.0);  // rad, rad, rad, Hz
  // Newmark-beta (the thesis's scheme) with slight numerical dissipation, gamma = 0.55,
  // beta = (gamma + 1/2)^2 / 4: it damps the stiff (1e5 MPa) elements' high-frequency modes that
  // the staggered loads excite, and leaves the flight motion (period 1/f) nearly untouched.
  beam::DynamicsOptions dynamics = dissipative_newmark();
  static beam::DynamicsOptions dissipative_newmark();
  Vec3 gravity = Vec3(0, 0, -9.81);

  // Gains for the kinematics convention of model/stroke_angles.hpp: pitch error -> positional
  // angle offset (a forward mean stroke moves the lift ahead of the CoM: nose up), X error ->
  // stroke plane angle (tilts the mean force forward), Z error -> frequency.
  static beam::PdGains default_gains();
};

}  // namespace flexfly::coupling
