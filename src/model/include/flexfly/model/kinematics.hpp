#pragma once
// Prescribed wing kinematics: each gives the wing-base pose (flexfly::Pose: rotation, position,
// velocity, acceleration, omega, alpha; omega and alpha in global components) evaluated in
// closed form directly from the time t (s). Three kinds: revolving (thesis ch. 2, Eq. 2.1 as
// design notes 3 reads it), flapping (Fourier series of the stroke angles, ch. 3-4), tabulated
// (periodic spline through samples of the stroke angles).
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "flexfly/core/rotation.hpp"
#include "flexfly/model/fourier_series.hpp"
#include "flexfly/model/periodic_spline.hpp"
#include "flexfly/model/stroke_angles.hpp"

namespace flexfly::model {

class Kinematics {
public:
  virtual ~Kinematics() = default;
  // Wing-base pose at time t (s).
  virtual Pose pose(double t) const = 0;
  // Stroke angles at t (flapping, tabulated); revolving: phi = revolution angle, alpha = AoA.
  virtual StrokeAngles angles(double t) const = 0;
  // Revolution angle swept since t = 0 (rad); NaN for kinematics that do not revolve.
  virtual double revolution_angle(double t) const;
  // Wingbeat period (s); 0 for non-periodic motion.
  virtual double period() const { return 0; }
  // Natural end of the motion (s): revolving T_accel + revolutions 2 pi / Omega; periodic: one
  // period.
  virtual double end_time() const = 0;
  virtual std::string kind() const = 0;
};

// Revolving wing (thesis ch. 2.2.1, Eq. 2.1 as design notes 3 reads it):
//   omega(t) = Omega sin(pi t / (2 T_accel)) for 0 <= t < T_accel, Omega after; at rest for t < 0.
//   psi(t)   = Omega (2 T_accel / pi) (1 - cos(pi t / (2 T_accel)))  (t < T_accel),
//              Omega (2 T_accel / pi + t - T_accel)                  (t >= T_accel),
// so psi(T_accel) = 2 Omega T_accel / pi (21.7 deg with the chapter 2 numbers).
// Rotation about global Z through the pivot; AoA is the geometric pitch about x':
//   R(t) = rot_z(psi(t)) rot_x(aoa): at psi = 0 the span is +X and the wing moves toward +Y,
//   leading edge first, the leading edge raised by aoa.
struct RevolvingParams {
  double omega = 104.41;       // steady angular velocity Omega (rad/s), > 0; thesis ch. 2
  double t_accel = 5.6916e-3;  // acceleration time T_accel (s), >= 0 (0 = impulsive start);
                               // default 1.64 c_m / U_ref with c_m = 1.83 cm, U_ref = Omega R,
                               // R = 5.05 cm (thesis ch. 2)
  double aoa = 0.6981317007977318;  // angle of attack (rad), in [-pi/2, pi/2]; default 40 deg
  double revolutions = 3;      // steady revolutions after T_accel (end_time), > 0; thesis: 3
  Vec3 pivot = Vec3::Zero();   // wing base, global (m)
};

// Flapping wing: stroke angles as Fourier series of the wingbeat phase tau = f t, composed by
// the sequence of stroke_angles.hpp.
struct FlappingParams {
  double frequency = 26.0;     // wingbeat frequency f (Hz), > 0; default Table 4.1
  double stroke_plane = 0.41887902047863906;  // beta (rad), in [-pi/2, pi/2]; default 24 deg
                                              // (Table 4.1)
  FourierSeries phi;           // positional angle (rad) of tau
  FourierSeries theta;         // elevation (rad)
  FourierSeries alpha;         // feathering (rad)
  Vec3 hinge = Vec3::Zero();   // right wing's base, global (m); left wing mirrored
  WingSide side = WingSide::right;  // which wing (left = mirror image in the XZ plane)
};

// Tabulated angles: samples over one wingbeat, periodic cubic splines in tau = f t.
struct TabulatedParams {
  double frequency = 26.0;     // wingbeat frequency f (Hz), > 0; default Table 4.1
  double stroke_plane = 0.41887902047863906;  // beta (rad), in [-pi/2, pi/2]; default 24 deg
  std::vector<double> phase;   // tau = f t of each sample, strictly increasing, span < 1 (>= 3)
  std::vector<double> phi, theta, alpha;  // stroke angles (rad), one per sample
  Vec3 hinge = Vec3::Zero();   // right wing's base, global (m); left wing mirrored
  WingSide side = WingSide::right;  // which wing (left = mirror image in the XZ plane)
};

using KinematicsParams = std::variant<RevolvingParams, FlappingParams, TabulatedParams>;

// Factory. Throws InputError for parameters out of range.
std::unique_ptr<Kinematics> make_kinematics(const KinematicsParams& p);

// The revolving kinematics' closed forms, for callers that want them without a Kinematics.
double revolving_angle(const RevolvingParams& p, double t);     // psi (rad)
double revolving_rate(const RevolvingParams& p, double t);      // omega (rad/s)
double revolving_accel(const RevolvingParams& p, double t);     // d omega/dt (rad/s^2)
// Eq. 2.1 inverted: the time (s) at which the wing has swept `angle` (rad, >= 0).
double revolving_time_at_angle(const RevolvingParams& p, double angle);

// Harmonic flapping: phi = -(amplitude/2) cos(2 pi f t) (t = 0: wing at the back, start of the
// downstroke, phi rising), alpha = alpha_mid + alpha_amp sin(2 pi f t), theta = 0; all in rad.
// A hovering-like stroke with the wing pitched 40 deg to its motion: alpha_mid = pi/2,
// alpha_amp = -50 deg (alpha = 40 deg mid-downstroke, 140 deg mid-upstroke). Table 4.1:
// amplitude 1.71 rad, f = 26 Hz, beta = 24 deg.
FlappingParams harmonic_flapping(double frequency, double amplitude, double stroke_plane,
                                 double alpha_mid, double alpha_amp);

}  // namespace flexfly::model
