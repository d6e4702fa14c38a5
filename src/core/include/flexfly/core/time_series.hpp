#pragma once
// The force history of a wing, whatever computes it (blade elements or the fluid solver), and
// its phase averages (design notes 3: "unsteady" 0-180 deg, "steady" 720-1080 deg of
// revolution). Below the solvers, so that every aerodynamic model and every output shares it.
#include <vector>

#include "flexfly/core/rotation.hpp"

namespace flexfly {

// The wing's loads at one time. C_v = 2 F_v / (rho Omega^2 S2), C_h = 2 Q / (rho Omega^2 S3)
// (design notes 3, Usherwood & Ellington 2002).
struct ForceSample {
  double t = 0;                 // s
  double revolution_angle = 0;  // rad (NaN when the kinematics do not revolve)
  Vec3 force = Vec3::Zero();        // N, global
  Vec3 torque_base = Vec3::Zero();  // N m about the wing base, global
  // The blade-element model's parts of the force (translational, rotational, added mass; zero
  // for the fluid solver, whose force is not split this way).
  Vec3 translational = Vec3::Zero(), rotational = Vec3::Zero(), added_mass = Vec3::Zero();
  double vertical_force = 0;    // F_v (N)
  double axis_torque = 0;       // Q (N m)
  double power_aero = 0;        // W
  double power_inertial = 0;    // W (0 when no wing inertia is given)
  double cv = 0, ch = 0;
};

struct TimeSeries {
  std::vector<ForceSample> samples;
};

struct PhaseAverage {
  double from = 0, to = 0;  // revolution angle window (rad)
  double cv = 0, ch = 0;    // time averages over the window
  double vertical_force = 0, axis_torque = 0, power_aero = 0, power_inertial = 0;
  double duration = 0;      // s
};

// Time average over the part of the run whose revolution angle lies in [from, to] (rad):
// the samples are joined linearly in time and cut exactly where the angle (increasing along the
// series) crosses `from` and `to`. Throws InputError if the series does not cover the window.
PhaseAverage phase_average(const TimeSeries& s, double from, double to);

// n + 1 evenly spaced times over [t0, t1] (n >= 1).
std::vector<double> time_grid(double t0, double t1, int n);

}  // namespace flexfly
