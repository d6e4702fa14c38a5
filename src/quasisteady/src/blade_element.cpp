#include "flexfly/quasisteady/blade_element.hpp"

#include <fmt/format.h>
#include <numbers>

#include <cmath>

#include "flexfly/core/error.hpp"

namespace flexfly::quasisteady {

BladeElementModel::BladeElementModel(const model::Planform& planform,
                                     const QuasiSteadyParams& params)
    : planform_(planform), p_(params) {
  if (!(p_.density > 0) || !std::isfinite(p_.density))
    throw InputError(fmt::format("quasi-steady: density must be > 0 kg/m^3, found {}",
                                 p_.density));
  if (p_.strips < 1 || p_.strips > 10000)
    throw InputError(fmt::format("quasi-steady: strips must be in [1, 10000], found {}",
                                 p_.strips));
  const double x0 = planform_.x_min(), x1 = planform_.x_max();
  std::vector<double> edges;
  for (int i = 0; i <= p_.strips; ++i) edges.push_back(x0 + (x1 - x0) * i / p_.strips);
  // A strip never straddles the pivot: inboard of it the span-axis velocity reverses.
  if (x0 < 0 && x1 > 0)
    for (std::size_t i = 0; i + 1 < edges.size(); ++i)
      if (edges[i] < 0 && edges[i + 1] > 0) {
        edges.insert(edges.begin() + static_cast<std::ptrdiff_t>(i) + 1, 0.0);
        break;
      }
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const double a = edges[i], b = edges[i + 1];
    const model::StripMoments sm = planform_.strip(a, b);
    if (!(sm.m[0] > 0)) continue;
    Strip s;
    for (int k = 0; k < 5; ++k) s.m[k] = sm.m[k];
    s.r_centroid = sm.m[1] / sm.m[0];
    s.r_force = sm.m[2] > 0 ? sm.m[3] / sm.m[2] : s.r_centroid;
    s.chord = sm.m[0] / (b - a);
    const model::ChordStation st = planform_.station(s.r_centroid);
    s.leading = st.leading;
    s.trailing = st.trailing;
    strips_.push_back(s);
  }
}

WingLoads BladeElementModel::loads(const Pose& pose) const {
  WingLoads w;
  const Mat3& R = pose.rotation;
  const Vec3 e = R.col(0), ey = R.col(1), ez = R.col(2);
  const Mat3 P = Mat3::Identity() - e * e.transpose();
  const Vec3 a = P * pose.velocity;
  const Vec3 b = P * pose.omega.cross(e);
  const double omega_span = pose.omega.dot(e);
  const double rho = p_.density;
  for (const Strip& s : strips_) {
    // Translational: exact int |v_n|^2 dA, direction at r_force.
    const double q = a.squaredNorm() * s.m[0] + 2 * a.dot(b) * s.m[1] + b.squaredNorm() * s.m[2];
    const Vec3 vf = a + s.r_force * b;
    const double vy = vf.dot(ey), vz = vf.dot(ez);
    const double speed = vf.norm();
    const bool le_first = vy >= 0;
    // Chordwise point of action: quarter chord from the edge that leads.
    const double y_qc = le_first ? s.leading - 0.25 * s.chord : s.trailing + 0.25 * s.chord;
    if (speed > 0 && q > 0) {
      const double aoa = std::atan2(std::abs(vz), std::abs(vy));
      const Coefficients c = translational_coefficients(p_.fit, aoa);
      const Vec3 d = -vf / speed;
      Vec3 l = ez - ez.dot(vf / speed) * (vf / speed);  // normal to v_n within the chord plane
      l *= (vz > 0 ? -1.0 : 1.0);
      const double ln = l.norm();
      const Vec3 lift_dir = ln > 1e-14 ? Vec3(l / ln) : Vec3(e.cross(d).normalized());
      const Vec3 f = 0.5 * rho * q * (c.lift * lift_dir + c.drag * d);
      w.translational += f;
      w.torque_base += (R * Vec3(s.r_force, y_qc, 0)).cross(f);
    }
    const Vec3 vc = a + s.r_centroid * b;
    if (p_.rotational && omega_span != 0) {
      const double x0 = le_first ? s.leading / s.chord : -s.trailing / s.chord;
      const double crot = p_.rotational_coefficient >= 0 ? p_.rotational_coefficient
                                                         : std::numbers::pi * (0.75 - x0);
      const double sign = le_first ? 1.0 : -1.0;
      const Vec3 f = crot * rho * vc.norm() * s.chord * s.m[0] * omega_span * sign * ez;
      w.rotational += f;
      w.torque_base += (R * Vec3(s.r_centroid, y_qc, 0)).cross(f);
    }
    if (p_.added_mass) {
      // d/dt (v . z') of the mid-chord point, fixed in the wing: a_p . z' + v_p . (omega x z').
      const Vec3 pm(s.r_centroid, 0.5 * (s.leading + s.trailing), 0);
      const Vec3 vp = pose.point_velocity(pm), ap = pose.point_acceleration(pm);
      const double dvn = ap.dot(ez) + vp.dot(pose.omega.cross(ez));
      const Vec3 f = -rho * std::numbers::pi / 4 * s.chord * s.m[0] * dvn * ez;
      w.added_mass += f;
      w.torque_base += (R * pm).cross(f);
    }
  }
  w.force = w.translational + w.rotational + w.added_mass;
  w.power = -(w.force.dot(pose.velocity) + w.torque_base.dot(pose.omega));
  return w;
}

}  // namespace flexfly::quasisteady
