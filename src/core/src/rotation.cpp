#include "flexfly/core/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flexfly {

Mat3 rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

Mat3 rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

Mat3 rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

Vec3 unskew(const Mat3& s) {
  return 0.5 * Vec3(s(2, 1) - s(1, 2), s(0, 2) - s(2, 0), s(1, 0) - s(0, 1));
}

Mat3 exp_so3(const Vec3& theta) {
  const double t2 = theta.squaredNorm();
  const double t = std::sqrt(t2);
  // Taylor series below 1e-4 rad keeps full precision where sin(t)/t loses it.
  const double a = t < 1e-4 ? 1 - t2 / 6 + t2 * t2 / 120 : std::sin(t) / t;
  const double b = t < 1e-4 ? 0.5 - t2 / 24 + t2 * t2 / 720 : (1 - std::cos(t)) / t2;
  const Mat3 k = skew(theta);
  return Mat3::Identity() + a * k + b * k * k;
}

Vec3 log_so3(const Mat3& r) {
  const double c = std::clamp(0.5 * (r.trace() - 1), -1.0, 1.0);
  const double angle = std::acos(c);
  // r - r^T = 2 sin(angle) skew(n); angle / (2 sin angle) -> (1 + angle^2 / 6) / 2 for small angles.
  const Vec3 s2 = unskew(r - r.transpose());
  if (angle < 1e-6) return 0.5 * (1 + angle * angle / 6) * s2;
  if (std::numbers::pi - angle < 1e-6) {
    // Near pi: axis from the symmetric part, r = 2 n n^T - I.
    const Mat3 b = 0.5 * (r + Mat3::Identity());
    int k = 0;
    b.diagonal().maxCoeff(&k);
    Vec3 n = b.col(k) / std::sqrt(std::max(b(k, k), 1e-300));
    if (n.dot(s2) < 0) n = -n;
    return angle * n.normalized();
  }
  return angle / (2 * std::sin(angle)) * s2;
}

Vec3 Pose::point_velocity(const Vec3& p) const {
  return velocity + omega.cross(rotation * p);
}

Vec3 Pose::point_acceleration(const Vec3& p) const {
  const Vec3 rp = rotation * p;
  return acceleration + alpha.cross(rp) + omega.cross(omega.cross(rp));
}

}  // namespace flexfly
