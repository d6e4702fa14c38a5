// The rigid hawkmoth body (E_j0 = E_j2 = 1e5 MPa) under a pure moment turns as a rigid
// body with the inertia tensor the builder reports.
#include <fmt/format.h>

#include <cmath>

#include "flexfly/beam/dynamics.hpp"
#include "flexfly/beam/hawkmoth.hpp"
#include "flexfly/beam/measures.hpp"
#include "flexfly/beam/verify.hpp"

namespace flexfly::beam {

namespace {

// Rigid body from rest under a constant spatial moment M: pi(t) = M t exactly, and
// dR/dt = skew(omega) R with omega = R I0^-1 R^T pi, integrated by the exponential midpoint rule
// with steps fine enough that its error is far below the check's tolerance.
Mat3 rigid_rotation(const Mat3& I0, const Vec3& M, double t_end, int steps) {
  Mat3 R = Mat3::Identity();
  const double h = t_end / steps;
  const Mat3 I0inv = I0.inverse();
  auto omega = [&](const Mat3& Q, double t) { return Vec3(Q * I0inv * Q.transpose() * (M * t)); };
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    const Mat3 Rm = exp_so3(0.5 * h * omega(R, t)) * R;
    R = exp_so3(h * omega(Rm, t + 0.5 * h)) * R;
  }
  return R;
}

}  // namespace

std::vector<CheckResult> verify_rigid_hawkmoth(bool full) {
  HawkmothBodyParams p;
  p.E_j0 = 1.0e11;  // 1.0e5 MPa: the thesis's rigid body
  p.E_j2 = 1.0e11;
  const HawkmothBody body = build_hawkmoth_body(p);
  const Model& m = body.model;
  // The thesis's Newmark scheme: its end-of-step configuration is an exact rigid rotation. (The
  // midpoint scheme averages positions, which shortens a turning element by cos(theta/2) and
  // loads a 1e5 MPa element with large spurious axial forces.)
  DynamicsOptions o;
  o.scheme = Scheme::newmark;
  const Dynamics dyn(m, o);
  State s = initial_state(dyn.model());
  const Mat3 I0 = inertia_about_com(m, s);
  const Vec3 c0 = centre_of_mass(m, s);
  const double theta0 = abdominal_angle(body, s);

  // A pure moment, not along a principal axis, sized to turn the body about 0.5 rad in T.
  const double T = 0.02;
  const Vec3 dir = Vec3(0.3, 1.0, 0.2).normalized();
  const Vec3 M = 2 * 0.5 * dir.dot(I0 * dir) / (T * T) * dir;
  Loads loads = Loads::none(m.nodes.size());
  loads.moment[body.thorax_front] = M;
  // Start from the rigid body's acceleration: the 43 nodes' own response to a moment suddenly
  // put on one light node is a local transient far above the body's motion.
  dyn.initialize_rigid(s, loads);
  const int steps = full ? 800 : 200;
  for (int k = 0; k < steps; ++k) dyn.step(s, T / steps, loads);

  const Mat3 Rref = rigid_rotation(I0, M, T, 20000);
  const double turned = log_so3(Rref).norm();
  // Rotation of the FE body: every node's triad, and the node positions about the centre of mass.
  double triad_err = 0, position_err = 0;
  const Vec3 c = centre_of_mass(m, s);
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    triad_err = std::max(triad_err, log_so3(s.nodes[k].R * Rref.transpose()).norm());
    const Vec3 expect = c0 + Rref * (m.nodes[k].position - c0);
    position_err = std::max(position_err, (s.nodes[k].x - expect).norm());
  }
  const double Lb = body_length(p);
  const std::string src =
      "rigid-body dynamics, Euler's equations with the builder's inertia tensor about the CoM";
  const std::string note = fmt::format(
      "{} steps of {:.3g} s (Newmark beta=1/4, gamma=1/2); reference turned {:.3f} rad; Ixx,Iyy,Izz = "
      "{:.4g}, {:.4g}, {:.4g} kg m^2", steps, T / steps, turned, I0(0, 0), I0(1, 1), I0(2, 2));
  return {
      check_max("beam.hawkmoth.rigid.rotation_error_over_angle", triad_err / turned, 1e-3, src,
                note),
      check_max("beam.hawkmoth.rigid.position_error_over_length", position_err / Lb, 1e-3, src,
                note),
      check_max("beam.hawkmoth.rigid.com_drift_over_length", (c - c0).norm() / Lb, 1e-9,
                "exact: a pure moment has no resultant force", note),
      check_max("beam.hawkmoth.rigid.abdominal_angle_change_rad",
                std::abs(abdominal_angle(body, s) - theta0), 1e-4,
                "E = 1e5 MPa everywhere: the body must not flex", note)};
}

}  // namespace flexfly::beam
