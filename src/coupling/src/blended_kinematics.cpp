#include "flexfly/coupling/blended_kinematics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <tuple>

#include "flexfly/core/error.hpp"
#include "flexfly/core/rotation.hpp"

namespace flexfly::coupling {

BlendedKinematics::BlendedKinematics(std::shared_ptr<const model::Kinematics> previous,
                                     std::shared_ptr<const model::Kinematics> next, double duration)
    : previous_(std::move(previous)), next_(std::move(next)), duration_(duration) {
  if (!(duration_ > 0)) throw InputError(fmt::format("blended kinematics: duration must be > 0 (found {})", duration_));
  offset_ = previous_->period();
  if (!(offset_ > 0)) throw InputError("blended kinematics: the previous wingbeat is not periodic");
}

double BlendedKinematics::weight(double t) const {
  const double x = std::clamp(t / duration_, 0.0, 1.0);
  return x * x * x * (10 - 15 * x + 6 * x * x);
}

Mat3 BlendedKinematics::rotation(double t) const {
  const Mat3 a = previous_->pose(offset_ + t).rotation, b = next_->pose(t).rotation;
  return a * exp_so3(weight(t) * log_so3(a.transpose() * b));
}

Pose BlendedKinematics::pose(double t) const {
  if (t >= duration_ || t < 0) return next_->pose(t);
  const Pose a = previous_->pose(offset_ + t), b = next_->pose(t);
  const double w = weight(t);
  Pose p;
  p.rotation = rotation(t);
  p.position = (1 - w) * a.position + w * b.position;
  p.velocity = (1 - w) * a.velocity + w * b.velocity;
  p.acceleration = (1 - w) * a.acceleration + w * b.acceleration;
  // Rates of R by central differences: omega from R(t+d) R(t-d)^T (second order; with
  // d = 1e-5 T the truncation is ~1e-10 and the round-off ~1e-10 of omega), alpha from omega's
  // differences over 1e-3 T (round-off ~1e-5 of alpha).
  const double T = next_->period(), d = 1e-5 * T, D = 1e-3 * T;
  auto omega = [&](double s) { return Vec3(log_so3(rotation(s + d) * rotation(s - d).transpose()) / (2 * d)); };
  p.omega = omega(t);
  p.alpha = (omega(t + D) - omega(t - D)) / (2 * D);
  return p;
}

model::StrokeAngles BlendedKinematics::angles(double t) const {
  if (t >= duration_ || t < 0) return next_->angles(t);
  const model::StrokeAngles a = previous_->angles(offset_ + t), b = next_->angles(t);
  const double w = weight(t);
  model::StrokeAngles s = b;
  for (auto [sa, sb, ss] : {std::tuple{&a.phi, &b.phi, &s.phi}, std::tuple{&a.theta, &b.theta, &s.theta},
                            std::tuple{&a.alpha, &b.alpha, &s.alpha}}) {
    ss->q = (1 - w) * sa->q + w * sb->q;
    ss->dq = (1 - w) * sa->dq + w * sb->dq;
    ss->ddq = (1 - w) * sa->ddq + w * sb->ddq;
  }
  return s;
}

}  // namespace flexfly::coupling
