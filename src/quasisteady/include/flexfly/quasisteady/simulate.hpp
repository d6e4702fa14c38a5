#pragma once
// Time series of a quasi-steady wing over a time span (core/time_series.hpp has its phase
// averages).
#include <string>
#include <vector>

#include "flexfly/core/time_series.hpp"
#include "flexfly/model/kinematics.hpp"
#include "flexfly/quasisteady/blade_element.hpp"
#include "flexfly/quasisteady/wing_inertia.hpp"

namespace flexfly::quasisteady {

// Normalisation of the coefficients (design notes 3, Usherwood & Ellington 2002):
//   C_v = 2 F_v / (rho Omega^2 S2),  C_h = 2 Q / (rho Omega^2 S3),
// F_v the force along `vertical`, Q the aerodynamic torque about the rotation axis `axis`
// through the wing base that resists the rotation: Q = -M_base . axis.
struct CoefficientReference {
  double omega = 104.41;           // Omega (rad/s), > 0: the steady angular velocity
  Vec3 axis = Vec3::UnitZ();       // rotation axis (unit), global
  Vec3 vertical = Vec3::UnitZ();   // direction of F_v (unit), global
};

// forces.csv of a quasi-steady run: column names with SI units, one row per sample.
std::vector<std::string> csv_columns();
std::vector<double> csv_row(const ForceSample& s);

// Evaluates the model at each time (s, any order). `inertia` may be null (no inertial power).
TimeSeries simulate(const model::Kinematics& kinematics, const BladeElementModel& wing,
                    const std::vector<double>& times, const CoefficientReference& ref,
                    const WingInertia* inertia = nullptr);

}  // namespace flexfly::quasisteady
