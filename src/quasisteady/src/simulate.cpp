#include "flexfly/quasisteady/simulate.hpp"

#include <fmt/format.h>
#include <numbers>

#include <algorithm>
#include <cmath>

#include "flexfly/core/error.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::quasisteady {

std::vector<std::string> csv_columns() {
  return {"t_s",         "revolution_angle_deg", "Fx_N",        "Fy_N",       "Fz_N",
          "Mx_base_Nm",  "My_base_Nm",           "Mz_base_Nm",  "Fv_N",       "Q_Nm",
          "P_aero_W",    "P_inertial_W",         "Cv",          "Ch",         "Fz_trans_N",
          "Fz_rot_N",    "Fz_added_mass_N"};
}

std::vector<double> csv_row(const ForceSample& s) {
  return {s.t,
          s.revolution_angle / kDeg,
          s.force.x(), s.force.y(), s.force.z(),
          s.torque_base.x(), s.torque_base.y(), s.torque_base.z(),
          s.vertical_force, s.axis_torque, s.power_aero, s.power_inertial, s.cv, s.ch,
          s.translational.z(), s.rotational.z(), s.added_mass.z()};
}

TimeSeries simulate(const model::Kinematics& k, const BladeElementModel& wing,
                    const std::vector<double>& times, const CoefficientReference& ref,
                    const WingInertia* inertia) {
  if (!(ref.omega > 0) || !std::isfinite(ref.omega))
    throw InputError(fmt::format("quasi-steady: reference Omega must be > 0 rad/s, found {}",
                                 ref.omega));
  if (std::abs(ref.axis.norm() - 1) > 1e-9 || std::abs(ref.vertical.norm() - 1) > 1e-9)
    throw InputError("quasi-steady: reference axis and vertical must be unit vectors");
  const double rho = wing.params().density;
  const double qv = 0.5 * rho * ref.omega * ref.omega * wing.planform().S2();
  const double qh = 0.5 * rho * ref.omega * ref.omega * wing.planform().S3();
  TimeSeries ts;
  ts.samples.reserve(times.size());
  for (double t : times) {
    const Pose pose = k.pose(t);
    const WingLoads l = wing.loads(pose);
    ForceSample s;
    s.t = t;
    s.revolution_angle = k.revolution_angle(t);
    s.force = l.force;
    s.torque_base = l.torque_base;
    s.translational = l.translational;
    s.rotational = l.rotational;
    s.added_mass = l.added_mass;
    s.vertical_force = l.force.dot(ref.vertical);
    s.axis_torque = -l.torque_base.dot(ref.axis);
    s.power_aero = l.power;
    s.power_inertial = inertia ? inertial_power(*inertia, pose) : 0.0;
    s.cv = s.vertical_force / qv;
    s.ch = s.axis_torque / qh;
    // Loads are finite or the run stops here, with the sample named: a NaN would run on into
    // every average and output.
    if (!std::isfinite(s.force.sum() + s.torque_base.sum() + s.power_aero + s.power_inertial))
      throw SolverError(fmt::format("quasi-steady: non-finite loads at sample {} (t = {:.6g} s): force ({}, {}, {}), "
                                    "aerodynamic power {}; the kinematics give a non-finite pose there",
                                    ts.samples.size(), t, s.force.x(), s.force.y(), s.force.z(), s.power_aero));
    ts.samples.push_back(s);
  }
  return ts;
}

}  // namespace flexfly::quasisteady
