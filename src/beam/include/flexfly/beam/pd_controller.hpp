#pragma once
// PD flight controller (thesis 4.2.4, Eq. 4.5): once per wingbeat, from the period-averaged
// position, attitude and their rates, O_w = K_P e + K_D de/dt gives the changes of the next
// wingbeat's kinematic parameters (positional angle, feathering angle, stroke plane angle,
// frequency) relative to the baseline kinematics. Longitudinal control, as in the thesis.
//
// Errors e = target - measured for (X, Z, thoracic pitch); de/dt = -(period-averaged rate) for a
// fixed target. Which error drives which parameter, and with which sign, depends on the
// kinematics convention, so both gain matrices are inputs (rows: outputs, columns: errors).
#include <Eigen/Dense>
#include <limits>
#include <vector>

#include "flexfly/core/rotation.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::beam {

// One sample of the body per time step.
struct FlightSample {
  double time = 0;             // s
  Vec3 com = Vec3::Zero();     // m
  double pitch = 0;            // thoracic angle, rad
};

// Period averages: mean position and pitch (trapezoidal in time), and the mean rates
// (last - first) / period, which is exactly the mean of the derivative.
struct PeriodAverage {
  Vec3 com = Vec3::Zero();
  double pitch = 0;
  Vec3 com_rate = Vec3::Zero();
  double pitch_rate = 0;
  double duration = 0;
};

class PeriodAverager {
public:
  void add(const FlightSample& s);
  // InputError when fewer than two samples, or when time does not increase.
  PeriodAverage average() const;
  void reset() { samples_.clear(); }
  std::size_t size() const { return samples_.size(); }
  const std::vector<FlightSample>& samples() const { return samples_; }

private:
  std::vector<FlightSample> samples_;
};

// Changes of the next wingbeat's parameters relative to the baseline.
struct KinematicsChange {
  double positional_angle = 0;    // offset of the positional (stroke) angle phi, rad
  double feathering_angle = 0;    // offset of the feathering angle alpha, rad
  double stroke_plane_angle = 0;  // change of the stroke plane angle beta, rad
  double frequency = 0;           // change of the flapping frequency, Hz
};

struct PdGains {
  // Rows: positional, feathering, stroke plane (rad per unit error), frequency (Hz per unit).
  // Columns: X error (m), Z error (m), pitch error (rad). K_D per unit error rate (s).
  Eigen::Matrix<double, 4, 3> kp = Eigen::Matrix<double, 4, 3>::Zero();
  Eigen::Matrix<double, 4, 3> kd = Eigen::Matrix<double, 4, 3>::Zero();
  // Integral gains (per unit error times seconds). NOT in the thesis's Eq. 4.5 (a PD): an
  // optional extension (the thesis, 4.3.1, names PID as the way to remove its PD's
  // steady-state deviation). Zero (default) gives the thesis's PD.
  Eigen::Matrix<double, 4, 3> ki = Eigen::Matrix<double, 4, 3>::Zero();
};

struct PdTarget {
  double x = 0, z = 0;            // m
  double pitch = 40.0 * kDeg;  // rad (the thesis's initial thoracic angle)
};

class PdController {
public:
  // `limits`: largest |change| per output (saturation), same order as the rows; inf = none.
  PdController(PdGains gains, PdTarget target,
               Eigen::Vector4d limits = Eigen::Vector4d::Constant(
                   std::numeric_limits<double>::infinity()));
  // Once per period: O_w = K_P e + K_D de/dt (+ K_I * sum of e * period). The integral is
  // accumulated only while no output is saturated (conditional integration against windup).
  KinematicsChange update(const PeriodAverage& avg);
  const Eigen::Vector3d& integral() const { return integral_; }
  void set_integral(const Eigen::Vector3d& i) { integral_ = i; }  // a restart's

private:
  PdGains gains_;
  PdTarget target_;
  Eigen::Vector4d limits_;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();  // sum of e * period (m, m, rad s)
};

}  // namespace flexfly::beam
