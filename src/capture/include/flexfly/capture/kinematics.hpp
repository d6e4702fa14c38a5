#pragma once
// Frames and rigid wing kinematics of the capture pipeline (docs/capture.md, "Frames").
//
// heading frame h: origin at the wing base, x_h = horizontal projection of the body axis
//   (forward), z_h = global Z (up), y_h = z_h x x_h (to the left).
// stroke-plane frame s = h rotated by the stroke plane angle beta about y_h:
//   R_s = R_h rot_y(beta), so x_s points forward and down by beta, z_s is the stroke plane normal.
// wing frame w (design notes 3): x' span axis base -> tip, y' chordwise toward the leading edge,
//   z' = x' x y'. Relative to the stroke-plane frame (right wing):
//   R_sw = rot_z(phi) rot_x(-theta) R0 rot_x(alpha),  R0 = rot_z(-pi/2) (x' -> -y_s, y' -> x_s),
//   phi positional angle (tip forward > 0), theta elevation (tip above the stroke plane > 0),
//   alpha feathering about the span axis (leading edge up > 0). Span direction in s:
//   e = (cos theta sin phi, -cos theta cos phi, sin theta).
#include <vector>

#include "flexfly/core/rotation.hpp"

namespace flexfly::capture {

struct WingAngles {
  double positional = 0, elevation = 0, feathering = 0;  // rad
};

Mat3 stroke_to_wing(const WingAngles& a);
WingAngles wing_angles(const Mat3& stroke_to_wing_rotation);
Mat3 heading_frame(const Vec3& body_axis);  // columns x_h, y_h, z_h in global components
Mat3 stroke_plane_frame(const Mat3& heading, double stroke_plane_angle);

// Body frame from three body markers: x_b from the tail marker to the head marker, z_b the part of
// (dorsal - midpoint(head, tail)) normal to x_b, y_b = z_b x x_b. Throws SolverError if degenerate.
Mat3 body_frame(const Vec3& head, const Vec3& dorsal, const Vec3& tail);

// Q(t) = a0/2 + sum_k a_k cos(2 pi k f t) + b_k sin(2 pi k f t): the convention of the FLUSI/WABBIT
// kinematics files (design notes 3).
struct FourierSeries {
  double frequency = 0;  // Hz
  double a0 = 0;
  std::vector<double> a, b;
  double operator()(double t) const;
  double rate(double t) const;  // dQ/dt
};

// Least-squares Fourier series of the finite samples (t_i, y_i) at a given frequency, by QR.
FourierSeries fit_fourier(const std::vector<double>& t, const std::vector<double>& y,
                          double frequency, int order);
// The frequency in [f_min, f_max] of the samples: a scan, on a grid finer than the resolution
// 1/T_record, for the sinusoid (order 1) that leaves the least residual, then golden-section
// refinement of the residual of the Fourier fit of the given order around it.
double estimate_frequency(const std::vector<double>& t, const std::vector<double>& y, int order,
                          double f_min, double f_max);

// Rotation R minimising sum |R p_k - q_k|^2 over pairs (Kabsch 1976, Acta Cryst. A32:922), with
// det R = +1. Returns false when the p_k do not span a plane (rotation undetermined).
bool best_rotation(const std::vector<Vec3>& p, const std::vector<Vec3>& q, Mat3& R);

}  // namespace flexfly::capture
