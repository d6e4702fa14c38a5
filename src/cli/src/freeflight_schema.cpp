#include "freeflight_schema.hpp"

namespace flexfly::cli {

namespace {

// The flight and the body: wingbeats, attitude, the joint elements.
void add_freeflight_body_keys(io::Schema& s) {
  s.section("freeflight",
            "Free flight of the hawkmoth body (thesis 4.2.4): the 43-node beam body of [body] "
            "with both wings of [wing] flapping with the harmonic stroke of [flapping] "
            "(kinematics.type = \"flapping\"), the aerodynamics of `aero` (quasi-steady: [quasisteady]; "
            "cfd: both wings and the body in the flow of [cfd]; none: a check), the first wingbeats "
            "tethered, then free, under the PD controller (Eq. 4.5) acting once per wingbeat. "
            "docs/coupling.md.");
  s.boolean("freeflight.enabled", false,
            "Run this case as a free flight (true) instead of a single wing (false).");
  s.integer("freeflight.wingbeats", 20, "-", "Wingbeats in all, tethered ones included.")
      .range(1, 100000);
  s.integer("freeflight.tethered_wingbeats", 1, "-",
            "Wingbeats with the body held before the release (thesis: 1).")
      .range(0, 100000);
  s.integer("freeflight.steps_per_wingbeat", 100, "-", "Body time steps per wingbeat.")
      .range(8, 100000);
  s.integer("freeflight.coupling_iterations", 1, "-",
            "Coupling of the free steps: 1 = staggered (thesis Fig. 4.6, one aerodynamic evaluation per step); "
            "more = strong coupling, at most this many evaluations per step (the body's step, the wings and "
            "body placed where it put them, the aerodynamics of the step again), Aitken-relaxed.")
      .range(1, 1000);
  s.real("freeflight.coupling_tolerance", 1e-3, "-",
         "Strong coupling: the loads on the beam change by less than this (relative) between evaluations.")
      .positive()
      .at_most(1);
  s.real("freeflight.relaxation", 0.5, "-", "Strong coupling: the first relaxation factor of each step (Aitken after).")
      .positive()
      .at_most(1);
  s.real("freeflight.kinematics_blend", 0.0, "-",
         "The first this fraction of a wingbeat whose kinematics changed (the controller's, or open-loop "
         "changes) blends the last wingbeat's wing pose into the new one, so that pose and rates stay "
         "continuous; 0: the new kinematics at once (the pose jumps by the change, which the CFD's wing "
         "grids cannot follow: aero = cfd needs > 0, the CFD cases set 0.2).")
      .range(0, 1);
  s.integer("freeflight.checkpoint_steps", 100, "-",
            "Write checkpoint.flight (and a CFD flight's checkpoint.chk beside it) every this many steps "
            "and at the end; 0: at the end only.")
      .range(0, 1000000000);
  s.string("freeflight.restart", "",
           "Checkpoint to continue from (checkpoint.flight of an earlier run of this case; a CFD flight "
           "reads the checkpoint.chk beside it); empty: from the start. The restarted run continues the "
           "straight one bit for bit; write it into another output folder.");
  s.real("freeflight.thoracic_angle", 40.0, "deg",
         "Initial thoracic angle from the horizon, nose up (thesis: 40 deg).")
      .range(-90, 90);
  s.real("freeflight.abdominal_flexion", 0.0, "deg",
         "Static (active) abdominal flexion; + lifts the abdomen tip dorsally (thesis: +-15 deg).")
      .range(-90, 90);
  s.real("freeflight.E_j0", 1.0e11, "Pa",
         "Young's modulus of the middle joint element; its neighbours get 2 E_j0 (thesis: "
         "1e5 MPa rigid body; 0.025-0.1 MPa flexible).")
      .positive();
  s.real("freeflight.E_j2", 1.0e11, "Pa", "Young's modulus of every other body element.")
      .positive();
  s.real("freeflight.joint_length", 3.0e-3, "m",
         "Length of the three joint elements between thorax and abdomen, part of "
         "body.abdomen_length (assumed).")
      .positive();
  s.real("freeflight.joint_radius", 2.5e-3, "m", "Radius of the joint elements (assumed).")
      .positive();
}

// Trim, release and the PD controller: targets, gains, saturation.
void add_freeflight_control_keys(io::Schema& s) {
  s.boolean("freeflight.trim", true,
            "Trim the baseline kinematics on the tethered wingbeat first (frequency, stroke "
            "plane, positional offset: mean force = weight, no mean pitching moment).");
  s.boolean("freeflight.free_trim", true,
            "Then trim the free periodic motion (a short open-loop free run fitted by the "
            "linearised model).");
  s.boolean("freeflight.periodic_release", true,
            "Release the body with the free periodic motion's velocity (true) or from rest "
            "(false, the thesis's tether: a velocity kick at release).");
  s.boolean("freeflight.controller", true, "PD controller on (true) or off (false).");
  s.real("freeflight.target_x", 0.0, "m", "Controller target: CoM X relative to the start.");
  s.real("freeflight.target_z", 0.0, "m", "Controller target: CoM Z relative to the start.");
  s.real("freeflight.target_pitch", 40.0, "deg",
         "Controller target: cycle-averaged thoracic angle.")
      .range(-90, 90);
  // Defaults: FreeFlightParams::default_gains(), derived from the linearised model
  // (coupling/pitch_stability.hpp).
  s.real("freeflight.kp_pitch", 0.119, "rad/rad",
         "K_P: positional-angle offset per rad of pitch error (default derived from the "
         "linearised wingbeat-sampled model, docs/coupling.md).");
  s.real("freeflight.kd_pitch", 0.0141, "s",
         "K_D: positional-angle offset per rad/s of pitch-error rate.");
  s.real("freeflight.ki_pitch", 0.0, "1/s",
         "K_I: positional-angle offset per rad s of integrated pitch error (an extension: "
         "the thesis's Eq. 4.5 is PD; 0 = PD).");
  s.real("freeflight.kp_x", 1.84, "rad/m", "K_P: stroke plane angle per m of X error.");
  s.real("freeflight.kd_x", -0.0547, "rad s/m", "K_D: stroke plane angle per m/s of X-error rate.");
  s.real("freeflight.ki_x", 0.0, "rad/(m s)", "K_I: stroke plane angle per m s of integrated X "
         "error (extension; 0 = PD).");
  s.real("freeflight.kp_z", 248.0, "Hz/m", "K_P: frequency per m of altitude error.");
  s.real("freeflight.kd_z", 36.8, "Hz s/m", "K_D: frequency per m/s of altitude-error rate.");
  s.real("freeflight.ki_z", 0.0, "Hz/(m s)", "K_I: frequency per m s of integrated altitude "
         "error (extension; 0 = PD).");
  s.real("freeflight.kp_pitch_feathering", 0.0, "rad/rad",
         "K_P: feathering-angle offset per rad of pitch error (thesis's fourth control "
         "parameter; 0 by default).");
  s.real("freeflight.kd_pitch_feathering", 0.0, "s",
         "K_D: feathering-angle offset per rad/s of pitch-error rate.");
  s.real("freeflight.limit_positional", 17.19, "deg",
         "Saturation of the positional-angle offset.").positive();
  s.real("freeflight.limit_feathering", 17.19, "deg",
         "Saturation of the feathering-angle offset.").positive();
  s.real("freeflight.limit_stroke_plane", 17.19, "deg",
         "Saturation of the stroke plane change.").positive();
  s.real("freeflight.limit_frequency", 5.0, "Hz", "Saturation of the frequency change.")
      .positive();
}

}  // namespace

void add_freeflight_keys(io::Schema& s) {
  add_freeflight_body_keys(s);
  add_freeflight_control_keys(s);
}

}  // namespace flexfly::cli
