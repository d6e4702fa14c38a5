#include "flexfly/coupling/wingbeat.hpp"

#include <fmt/format.h>
#include <numbers>

#include <algorithm>
#include <cmath>

#include "flexfly/beam/measures.hpp"
#include "flexfly/core/error.hpp"
#include "flexfly/core/log.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::coupling::detail {

model::FlappingParams flapping(const model::FlappingParams& base, const BeatKinematics& k,
                               model::WingSide side) {
  model::FlappingParams p = base;
  p.frequency = k.frequency;
  p.stroke_plane = k.stroke_plane;
  p.phi.a0 += 2 * k.positional_offset;   // a0/2 is the mean
  p.alpha.a0 += 2 * k.feathering_offset;
  p.hinge = Vec3::Zero();
  p.side = side;
  return p;
}

BaseState advance(const BaseState& start, double tau) {
  BaseState b;
  b.x = start.x + tau * start.v + 0.5 * tau * tau * start.a;
  b.v = start.v + tau * start.a;
  b.a = start.a;
  b.R = exp_so3(tau * start.omega + 0.5 * tau * tau * start.alpha) * start.R;
  b.omega = start.omega + tau * start.alpha;
  b.alpha = start.alpha;
  return b;
}

// The rigid motion, not the node's own velocity and acceleration, carries the wing: the light
// wing-base node on its stiff link has local modes far above the flight motion, and feeding
// their accelerations to the wing's inertial reaction couples a 1e-8 kg m^2 wing explicitly to
// a 1e-11 kg m^2 node (unstable).
BaseState base_start(const beam::NodeState& n, const beam::RigidMotion& rm) {
  return BaseState{n.x, rm.point_velocity(n.x), rm.point_acceleration(n.x), n.R, rm.omega, rm.alpha};
}

BaseState held_base(const beam::NodeState& n) {
  return BaseState{n.x, Vec3::Zero(), Vec3::Zero(), n.R, Vec3::Zero(), Vec3::Zero()};
}

Pose wing_pose(const model::Kinematics& kin, double t_local, const BaseState& b) {
  const Pose k = kin.pose(t_local);
  Pose p;
  p.rotation = b.R * k.rotation;
  p.position = b.x;
  p.velocity = b.v;
  p.acceleration = b.a;
  const Vec3 wk = b.R * k.omega;
  p.omega = b.omega + wk;
  p.alpha = b.alpha + b.R * k.alpha + b.omega.cross(wk);
  return p;
}

beam::WingBaseLoad wing_inertial_load(const Pose& p, const BaseState& b, const quasisteady::WingInertia& wi,
                                      const Vec3& g) {
  beam::WingMotion m;
  m.mass = wi.mass;
  m.com_offset = p.rotation * wi.com;
  m.com_offset_acceleration = p.alpha.cross(m.com_offset) +
                              p.omega.cross(p.omega.cross(m.com_offset));
  m.inertia = p.rotation * wi.inertia_com * p.rotation.transpose();
  m.omega = p.omega;
  m.alpha = p.alpha;
  return beam::wing_inertial_reaction(m, b.a, g);
}

WingResult evaluate_wing(const model::Kinematics& kin, double t_local, const BaseState& b,
                         const quasisteady::BladeElementModel& qs,
                         const quasisteady::WingInertia& wi, const Vec3& g) {
  WingResult out;
  out.pose = wing_pose(kin, t_local, b);
  const quasisteady::WingLoads l = qs.loads(out.pose);
  out.aero.force = l.force;
  out.aero.moment = l.torque_base;
  out.inertial = wing_inertial_load(out.pose, b, wi, g);
  return out;
}

FlightSetup make_setup(const FreeFlightParams& P, const model::Planform& planform) {
  FlightSetup S;
  beam::HawkmothBodyParams bp = P.body;
  bp.wing_mass = P.wing_mass;
  S.body = beam::build_hawkmoth_body(bp);
  S.qs = std::make_unique<quasisteady::BladeElementModel>(planform, P.aero);
  S.wi = quasisteady::plate_inertia_for_mass(planform, P.wing_mass);
  S.s = beam::initial_state(S.body.model);
  // The wings' inertia about their bases, averaged over the baseline wingbeat (body axes), goes
  // into the wing-base nodes' rotary inertia, where the integrator treats it implicitly; the
  // explicit wing reaction then carries only the difference. Without this split the wings'
  // roll inertia (larger than the slender body's own) would be coupled explicitly, through the
  // previous step's body acceleration, and the roll-yaw motion would blow up.
  const BeatKinematics k0{P.kinematics.frequency, P.kinematics.stroke_plane, 0, 0};
  const int samples = 200;
  for (int side = 0; side < 2; ++side) {
    const auto kin = model::make_kinematics(
        flapping(P.kinematics, k0, side == 0 ? model::WingSide::left : model::WingSide::right));
    for (int i = 0; i < samples; ++i) {
      const Mat3 Rw = kin->pose((i + 0.5) / (samples * k0.frequency)).rotation;
      const Vec3 r = Rw * S.wi.com;
      S.lumped[side] += (Rw * S.wi.inertia_com * Rw.transpose() +
                         S.wi.mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose())) /
                        samples;
    }
    S.body.model.nodes[S.body.wing_base[side]].inertia += S.lumped[side];
  }
  S.weight = beam::total_mass(S.body.model) * P.gravity.norm();
  S.body_length = beam::body_length(bp);
  return S;
}

Mean wingbeat_mean(const FreeFlightParams& P, const BeatKinematics& k, const FlightSetup& S,
                   const beam::State& s, int samples, const Vec3& v, const Vec3& omega) {
  const Vec3 c = beam::centre_of_mass(S.body.model, s);
  std::unique_ptr<model::Kinematics> kin[2] = {
      model::make_kinematics(flapping(P.kinematics, k, model::WingSide::left)),
      model::make_kinematics(flapping(P.kinematics, k, model::WingSide::right))};
  Mean m;
  const double T = 1 / k.frequency;
  for (int i = 0; i < samples; ++i) {
    const double t = (i + 0.5) * T / samples;  // midpoint rule: exact for trigonometric terms
    for (int side = 0; side < 2; ++side) {
      const beam::NodeState& n = s.nodes[S.body.wing_base[side]];
      const Vec3 vb = v + omega.cross(n.x - c);
      const Vec3 ab = omega.cross(omega.cross(n.x - c));
      const BaseState b{n.x, vb, ab, n.R, omega, Vec3::Zero()};
      const WingResult w = evaluate_wing(*kin[side], t, b, *S.qs, S.wi, P.gravity);
      const Vec3 f = w.aero.force + w.inertial.force;
      m.force += f / samples;
      m.aero_force += w.aero.force / samples;
      m.moment += ((n.x - c).cross(f) + w.aero.moment + w.inertial.moment) / samples;
    }
  }
  return m;
}

BeatKinematics trim(const FreeFlightParams& P, BeatKinematics k, const FlightSetup& S) {
  const int samples = std::max(200, P.steps_per_wingbeat);
  const double weight = S.weight, Lb = S.body_length;
  auto residual = [&](const BeatKinematics& q) {
    const Mean m = wingbeat_mean(P, q, S, S.s, samples);
    // Force per weight, moment per weight times body length.
    return Eigen::Vector3d(m.force.x() / weight, m.force.z() / weight - 1,
                           m.moment.y() / (weight * Lb));
  };
  // Quasi-steady forces scale with f^2 at fixed angle histories: start from that.
  const Mean m0 = wingbeat_mean(P, k, S, S.s, samples);
  if (m0.force.z() > 0) k.frequency *= std::sqrt(weight / m0.force.z());
  for (int it = 0; it < 12; ++it) {
    const Eigen::Vector3d r = residual(k);
    log::debug("trim iteration {}: f {:.4f} Hz, beta {:.3f} deg, phi0 {:.3f} deg, residual "
               "{:.2e} {:.2e} {:.2e}", it, k.frequency, k.stroke_plane / kDeg,
               k.positional_offset / kDeg, r(0), r(1), r(2));
    if (r.norm() < 1e-9) break;
    Eigen::Matrix3d J;
    const double d[3] = {1e-3 * k.frequency, 1e-4, 1e-4};
    for (int c = 0; c < 3; ++c) {
      BeatKinematics q = k;
      (c == 0 ? q.frequency : c == 1 ? q.stroke_plane : q.positional_offset) += d[c];
      J.col(c) = (residual(q) - r) / d[c];
    }
    const Eigen::Vector3d dx = J.fullPivLu().solve(-r);
    if (!dx.allFinite())
      throw SolverError("free flight trim: singular Jacobian (the kinematics cannot be trimmed)");
    k.frequency += dx(0);
    k.stroke_plane += std::clamp(dx(1), -0.2, 0.2);
    k.positional_offset += std::clamp(dx(2), -0.2, 0.2);
    if (!(k.frequency > 0))
      throw SolverError(fmt::format("free flight trim: frequency went to {} Hz", k.frequency));
  }
  const Eigen::Vector3d r = residual(k);
  if (r.norm() > 1e-6)
    throw SolverError(fmt::format("free flight trim did not converge: residual ({:.2e}, {:.2e}, "
                                  "{:.2e})", r(0), r(1), r(2)));
  return k;
}

BeatKinematics baseline_kinematics(const FreeFlightParams& P, const FlightSetup& S) {
  BeatKinematics b{P.kinematics.frequency, P.kinematics.stroke_plane, 0, 0};
  if (P.trim) b = trim(P, b, S);
  return b;
}

}  // namespace flexfly::coupling::detail
