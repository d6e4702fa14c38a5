#include "flexfly/model/kinematics.hpp"

#include <fmt/format.h>
#include <numbers>

#include <cmath>
#include <limits>

#include "flexfly/core/error.hpp"

namespace flexfly::model {

double Kinematics::revolution_angle(double) const {
  return std::numeric_limits<double>::quiet_NaN();
}

double revolving_angle(const RevolvingParams& p, double t) {
  if (t <= 0) return 0;
  const double ta = p.t_accel;
  if (t < ta) return p.omega * (2 * ta / std::numbers::pi) * (1 - std::cos(std::numbers::pi * t / (2 * ta)));
  return p.omega * (2 * ta / std::numbers::pi + (t - ta));
}

double revolving_time_at_angle(const RevolvingParams& k, double angle) {
  const double swept_accel = revolving_angle(k, k.t_accel);
  if (angle >= swept_accel || k.t_accel <= 0) return k.t_accel + (angle - swept_accel) / k.omega;
  return 2 * k.t_accel / std::numbers::pi * std::acos(1 - angle * std::numbers::pi / (2 * k.omega * k.t_accel));
}

double revolving_rate(const RevolvingParams& p, double t) {
  if (t < 0) return 0;
  if (t < p.t_accel) return p.omega * std::sin(std::numbers::pi * t / (2 * p.t_accel));
  return p.omega;
}

double revolving_accel(const RevolvingParams& p, double t) {
  if (t < 0 || t >= p.t_accel) return 0;
  return p.omega * std::numbers::pi / (2 * p.t_accel) * std::cos(std::numbers::pi * t / (2 * p.t_accel));
}

namespace {

void require(bool ok, const std::string& key, const std::string& expected, double found) {
  if (!ok)
    throw InputError(fmt::format("kinematics.{}: expected {}, found {}", key, expected, found));
}

class Revolving final : public Kinematics {
public:
  explicit Revolving(const RevolvingParams& p) : p_(p) {
    require(p.omega > 0 && std::isfinite(p.omega), "omega", "> 0 rad/s", p.omega);
    require(p.t_accel >= 0 && std::isfinite(p.t_accel), "t_accel", ">= 0 s", p.t_accel);
    require(std::abs(p.aoa) <= std::numbers::pi / 2, "aoa", "in [-pi/2, pi/2] rad", p.aoa);
    require(p.revolutions > 0 && std::isfinite(p.revolutions), "revolutions", "> 0",
            p.revolutions);
    pitch_ = rot_x(p.aoa);
  }
  Pose pose(double t) const override {
    Pose q;
    q.rotation = rot_z(revolving_angle(p_, t)) * pitch_;
    q.position = p_.pivot;
    q.omega = Vec3(0, 0, revolving_rate(p_, t));
    q.alpha = Vec3(0, 0, revolving_accel(p_, t));
    return q;
  }
  StrokeAngles angles(double t) const override {
    StrokeAngles a;
    a.phi = {revolving_angle(p_, t), revolving_rate(p_, t), revolving_accel(p_, t)};
    a.alpha = {p_.aoa, 0, 0};
    return a;
  }
  double revolution_angle(double t) const override { return revolving_angle(p_, t); }
  double end_time() const override {
    return p_.t_accel + p_.revolutions * 2 * std::numbers::pi / p_.omega;
  }
  std::string kind() const override { return "revolving"; }

private:
  RevolvingParams p_;
  Mat3 pitch_;
};

void check_stroke(double f, double beta) {
  require(f > 0 && std::isfinite(f), "frequency", "> 0 Hz", f);
  require(std::abs(beta) <= std::numbers::pi / 2, "stroke_plane", "in [-pi/2, pi/2] rad", beta);
}

void check_series(const FourierSeries& s, const char* name) {
  if (s.a.size() != s.b.size())
    throw InputError(fmt::format("kinematics.{}: {} cosine but {} sine coefficients", name,
                                 s.a.size(), s.b.size()));
}

class Flapping final : public Kinematics {
public:
  explicit Flapping(const FlappingParams& p) : p_(p) {
    check_stroke(p.frequency, p.stroke_plane);
    check_series(p.phi, "phi");
    check_series(p.theta, "theta");
    check_series(p.alpha, "alpha");
  }
  StrokeAngles angles(double t) const override {
    const double f = p_.frequency, tau = f * t;
    auto st = [&](const FourierSeries& s) {
      return AngleState{s.value(tau), f * s.d1(tau), f * f * s.d2(tau)};
    };
    return {st(p_.phi), st(p_.theta), st(p_.alpha)};
  }
  Pose pose(double t) const override {
    return stroke_pose(angles(t), p_.stroke_plane, p_.hinge, p_.side);
  }
  double period() const override { return 1 / p_.frequency; }
  double end_time() const override { return period(); }
  std::string kind() const override { return "flapping"; }

private:
  FlappingParams p_;
};

class Tabulated final : public Kinematics {
public:
  explicit Tabulated(const TabulatedParams& p) : p_(p) {
    check_stroke(p.frequency, p.stroke_plane);
    phi_ = PeriodicSpline(p.phase, p.phi, 1.0, "kinematics.tabulated.phi");
    theta_ = PeriodicSpline(p.phase, p.theta, 1.0, "kinematics.tabulated.theta");
    alpha_ = PeriodicSpline(p.phase, p.alpha, 1.0, "kinematics.tabulated.alpha");
  }
  StrokeAngles angles(double t) const override {
    const double f = p_.frequency, tau = f * t;
    auto st = [&](const PeriodicSpline& s) {
      return AngleState{s.value(tau), f * s.d1(tau), f * f * s.d2(tau)};
    };
    return {st(phi_), st(theta_), st(alpha_)};
  }
  Pose pose(double t) const override {
    return stroke_pose(angles(t), p_.stroke_plane, p_.hinge, p_.side);
  }
  double period() const override { return 1 / p_.frequency; }
  double end_time() const override { return period(); }
  std::string kind() const override { return "tabulated"; }

private:
  TabulatedParams p_;
  PeriodicSpline phi_, theta_, alpha_;
};

}  // namespace

std::unique_ptr<Kinematics> make_kinematics(const KinematicsParams& p) {
  return std::visit(
      [](const auto& q) -> std::unique_ptr<Kinematics> {
        using T = std::decay_t<decltype(q)>;
        if constexpr (std::is_same_v<T, RevolvingParams>) return std::make_unique<Revolving>(q);
        else if constexpr (std::is_same_v<T, FlappingParams>) return std::make_unique<Flapping>(q);
        else return std::make_unique<Tabulated>(q);
      },
      p);
}

FlappingParams harmonic_flapping(double frequency, double amplitude, double stroke_plane,
                                 double alpha_mid, double alpha_amp) {
  FlappingParams p;
  p.frequency = frequency;
  p.stroke_plane = stroke_plane;
  p.phi = harmonic(0, -0.5 * amplitude);
  p.theta = harmonic(0, 0);
  p.alpha = harmonic(alpha_mid, 0, alpha_amp);
  return p;
}

}  // namespace flexfly::model
