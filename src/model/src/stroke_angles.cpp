#include "flexfly/model/stroke_angles.hpp"

#include <cmath>
#include <numbers>

namespace flexfly::model {

Pose stroke_pose(const StrokeAngles& a, double stroke_plane, const Vec3& hinge, WingSide side) {
  const Mat3 s = rot_y(stroke_plane) * rot_z(-std::numbers::pi / 2);
  const Mat3 rz = rot_z(a.phi.q);
  const Mat3 ry = rot_y(-a.theta.q);
  // Unit axes of the three rotations in stroke-plane components: omega = sum qdot_k e_k.
  const Vec3 e1 = Vec3::UnitZ();
  const Vec3 e2 = -(rz * Vec3::UnitY());
  const Vec3 e3 = rz * ry * Vec3::UnitX();
  const Vec3 w12 = a.phi.dq * e1 + a.theta.dq * e2;  // angular velocity of the frame carrying e3
  // d e2/dt = (phidot e1) x e2,  d e3/dt = w12 x e3.
  const Vec3 de2 = (a.phi.dq * e1).cross(e2);
  const Vec3 de3 = w12.cross(e3);
  Pose p;
  p.rotation = s * rz * ry * rot_x(a.alpha.q);
  p.position = hinge;
  p.omega = s * (w12 + a.alpha.dq * e3);
  p.alpha = s * (a.phi.ddq * e1 + a.theta.ddq * e2 + a.alpha.ddq * e3 + a.theta.dq * de2 +
                 a.alpha.dq * de3);
  // `hinge` is the right wing's; the left wing's is its mirror image.
  return side == WingSide::left ? mirror_pose_xz(p) : p;
}

Pose mirror_pose_xz(const Pose& r) {
  const Mat3 m = Vec3(1, -1, 1).asDiagonal();
  const Mat3 w = Vec3(1, 1, -1).asDiagonal();
  Pose l;
  l.rotation = m * r.rotation * w;
  l.position = m * r.position;
  l.velocity = m * r.velocity;
  l.acceleration = m * r.acceleration;
  l.omega = -(m * r.omega);  // angular velocity is a pseudo-vector
  l.alpha = -(m * r.alpha);
  return l;
}

}  // namespace flexfly::model
