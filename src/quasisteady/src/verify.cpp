#include "flexfly/quasisteady/verify.hpp"
#include "flexfly/core/paths.hpp"

#include <fmt/format.h>
#include <numbers>

#include <cmath>
#include <filesystem>

#include "flexfly/model/kinematics.hpp"
#include "flexfly/model/planform_builders.hpp"
#include "flexfly/quasisteady/simulate.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::quasisteady {
namespace {

std::string data_file(const std::string& rel) {
  if (std::filesystem::exists(rel)) return rel;
  return source_path(rel);
}

model::Planform hawkmoth(double R, double cm) {
  return model::make_fourier_planform(
      model::read_fourier_outline(data_file("data/hawkmoth_wing.toml"), "hawkmoth2"), {R, cm});
}

// Rectangle 0..R by c, leading edge at y' = c/4 (x0 = 1/4 of the chord behind it).
model::Planform rectangle(double R, double c) {
  return model::make_polygon_planform({{0, 0.25}, {1, 0.25}, {1, -0.75}, {0, -0.75}}, {R, c},
                                      "rectangle");
}

const char* kSteadySrc =
    "closed form: steadily revolving flat wing, v_n = Omega r, F_v = rho/2 C_L Omega^2 "
    "(S2+ - S2-), Q = rho/2 C_D Omega^2 (S3+ + |S3-|) (- : inboard of the pivot) => C_v = C_L, "
    "C_h = C_D for a wing outboard of the pivot";

void steady_checks(std::vector<CheckResult>& out, bool full) {
  const model::Planform wing = hawkmoth(0.0505, 0.0183);
  for (CoefficientFit fit : {CoefficientFit::berman_wang2007, CoefficientFit::dickinson1999}) {
    QuasiSteadyParams qp;
    qp.fit = fit;
    qp.strips = full ? 200 : 40;
    const BladeElementModel be(wing, qp);
    const std::string fsrc = fit == CoefficientFit::dickinson1999
                                 ? "Dickinson, Lehmann & Sane 1999, Science 284, 1954"
                                 : "Berman & Wang 2007, J. Fluid Mech. 582, 153";
    for (double deg : {10.0, 20.0, 40.0, 60.0}) {
      model::RevolvingParams rp;
      rp.t_accel = 1.64 * 0.0183 / (rp.omega * 0.0505);
      rp.aoa = deg * kDeg;
      const auto k = model::make_kinematics(rp);
      CoefficientReference ref;
      ref.omega = rp.omega;
      const TimeSeries ts = simulate(*k, be, {3 * rp.t_accel + 0.01}, ref);
      const Coefficients c = translational_coefficients(fit, rp.aoa);
      // The part of the wing inboard of the pivot (x' < 0) moves backward: its lift is
      // reversed and its drag torque still resists the rotation.
      const model::StripMoments in = wing.strip(wing.x_min(), 0.0);
      const double cv_ref = c.lift * (wing.S2() - 2 * in.m[2]) / wing.S2();
      const double ch_ref = c.drag * (wing.S3() - 2 * in.m[3]) / wing.S3();
      const std::string name = fmt::format("quasisteady.steady.{}.aoa{:g}", fit_name(fit), deg);
      const std::string note = fmt::format(
          "hawkmoth2, {} strips; inboard of the pivot S2-/S2 = {:.2g}, S3-/S3 = {:.2g}; fit "
          "C_L = {:.9f}, C_D = {:.9f}", qp.strips, in.m[2] / wing.S2(), in.m[3] / wing.S3(),
          c.lift, c.drag);
      out.push_back(check_rel(name + ".Cv", ts.samples[0].cv, cv_ref, 1e-9,
                              std::string(kSteadySrc) + "; fit: " + fsrc, note));
      out.push_back(check_rel(name + ".Ch", ts.samples[0].ch, ch_ref, 1e-9,
                              std::string(kSteadySrc) + "; fit: " + fsrc, note));
    }
  }
}

// A wing wholly outboard of the pivot: C_v = C_L and C_h = C_D with nothing to correct.
void steady_ellipse_checks(std::vector<CheckResult>& out) {
  const model::Planform wing = model::make_ellipse_planform({0.0505, 0.0183});
  for (CoefficientFit fit : {CoefficientFit::berman_wang2007, CoefficientFit::dickinson1999}) {
    QuasiSteadyParams qp;
    qp.fit = fit;
    const BladeElementModel be(wing, qp);
    model::RevolvingParams rp;
    const auto k = model::make_kinematics(rp);
    const TimeSeries ts = simulate(*k, be, {2 * rp.t_accel + 0.005}, {rp.omega});
    const Coefficients c = translational_coefficients(fit, rp.aoa);
    const std::string name = fmt::format("quasisteady.steady.ellipse.{}.aoa40", fit_name(fit));
    out.push_back(check_rel(name + ".Cv", ts.samples[0].cv, c.lift, 1e-9, kSteadySrc,
                            "ellipse planform from x' = 0 to R, 40 strips"));
    out.push_back(check_rel(name + ".Ch", ts.samples[0].ch, c.drag, 1e-9, kSteadySrc,
                            "ellipse planform from x' = 0 to R, 40 strips"));
  }
}

void term_checks(std::vector<CheckResult>& out) {
  const double R = 0.05, c = 0.015, rho = 1.225, Omega = 100, q = 40, a = 0.5;
  const model::Planform rect = rectangle(R, c);
  QuasiSteadyParams qp;
  qp.strips = 16;
  const BladeElementModel be(rect, qp);
  // Revolving at Omega about Z while pitching nose-up at q about the span (t = 0, span along X).
  Pose p;
  p.rotation = rot_x(a);
  p.omega = Vec3(q, 0, Omega);
  p.alpha = Vec3(0, q * Omega, 0);
  const WingLoads l = be.loads(p);
  const double frot = std::numbers::pi * (0.75 - 0.25) * rho * q * Omega * c * c * R * R / 2;
  out.push_back(check_rel("quasisteady.rotational.rectangle", l.rotational.dot(p.rotation.col(2)),
                          frot, 1e-12,
                          "Sane & Dickinson 2002 (J. Exp. Biol. 205, 1087): F_rot = C_rot rho "
                          "Omega q int c^2 r dr, C_rot = pi (3/4 - x0); rectangle: c^2 R^2/2",
                          "x0 = 1/4"));
  out.push_back(check_max("quasisteady.rotational.rectangle.off_normal",
                          (l.rotational - l.rotational.dot(p.rotation.col(2)) * p.rotation.col(2))
                                  .norm() / frot, 1e-14, "force normal to the wing", ""));
  // Accelerating revolution: d/dt(v.z') = -psi_dd x sin a.
  Pose pa;
  pa.rotation = rot_x(a);
  pa.omega = Vec3(0, 0, 30);
  pa.alpha = Vec3(0, 0, 2.0e4);
  const WingLoads la = be.loads(pa);
  const double fam = rho * std::numbers::pi / 4 * c * c * 2.0e4 * std::sin(a) * R * R / 2;
  out.push_back(check_rel("quasisteady.added_mass.rectangle",
                          la.added_mass.dot(pa.rotation.col(2)), fam, 1e-12,
                          "flat-plate added mass rho pi c^2/4 per span (Sane & Dickinson 2002): "
                          "F = rho pi c^2/4 psi_dd sin(a) R^2/2 for a rectangle", ""));
}

// Flapping in a horizontal stroke plane at a constant feathering angle, on a rectangle: the span
// axis moves horizontally at r phi', so (thin-plate blade elements)
//   F_z = 1/2 rho C_L(alpha) S2 phi' |phi'| + rho pi/4 c^2 (R^2/2) phi'' sin(alpha) cos(alpha),
//   Q   = 1/2 rho C_D(alpha) S3 phi' |phi'|        (added mass off),
// the lift reversing with the stroke because the wing does not flip.
void flapping_checks(std::vector<CheckResult>& out) {
  const double R = 0.05, c = 0.015, rho = 1.225, alpha = 50 * kDeg;
  const model::Planform rect = rectangle(R, c);
  model::FlappingParams fp = model::harmonic_flapping(26.0, 1.71, 0.0, alpha, 0.0);
  const auto k = model::make_kinematics(fp);
  QuasiSteadyParams with, without;
  with.strips = without.strips = 25;
  without.added_mass = false;
  const BladeElementModel be(rect, with), be_tr(rect, without);
  const Coefficients cf = translational_coefficients(with.fit, alpha);
  const double S2 = c * R * R * R / 3, S3 = c * R * R * R * R / 4;
  double ef = 0, sf = 0, eq = 0, sq = 0;
  for (int i = 0; i < 24; ++i) {
    const double t = (i + 0.41) / (24 * fp.frequency);
    const model::StrokeAngles a = k->angles(t);
    const double fz = 0.5 * rho * cf.lift * S2 * a.phi.dq * std::abs(a.phi.dq) +
                      rho * std::numbers::pi / 4 * c * c * R * R / 2 * a.phi.ddq * std::sin(alpha) *
                          std::cos(alpha);
    const double q = 0.5 * rho * cf.drag * S3 * a.phi.dq * std::abs(a.phi.dq);
    const Pose p = k->pose(t);
    ef = std::max(ef, std::abs(be.loads(p).force.z() - fz));
    sf = std::max(sf, std::abs(fz));
    eq = std::max(eq, std::abs(-be_tr.loads(p).torque_base.z() - q));
    sq = std::max(sq, std::abs(q));
  }
  const std::string src =
      "closed form: thin-plate blade elements, horizontal stroke, constant feathering "
      "(translational + flat-plate added mass)";
  out.push_back(check_max("quasisteady.flapping.rectangle.Fz_rel_err", ef / sf, 1e-12, src,
                          "harmonic phi, Phi = 1.71 rad, 26 Hz, alpha = 50 deg, 24 times"));
  out.push_back(check_max("quasisteady.flapping.rectangle.Q_rel_err", eq / sq, 1e-12, src,
                          "same, added mass off"));
}

void power_checks(std::vector<CheckResult>& out) {
  const model::Planform wing = hawkmoth(0.0488, 0.0186);
  const WingInertia wi = plate_inertia_for_mass(wing, 35e-6);
  model::FlappingParams fp =
      model::harmonic_flapping(26.0, 1.71, 24 * kDeg, std::numbers::pi / 2, -50 * kDeg);
  fp.theta = model::FourierSeries{0.0, {0.1}, {0.05}};
  const auto k = model::make_kinematics(fp);
  const double T = 1 / fp.frequency, h = 1e-6 * T;
  double err = 0, scale = 0;
  for (int i = 0; i < 16; ++i) {
    const double t = T * (i + 0.3) / 16;
    const double dk = (kinetic_energy(wi, k->pose(t + h)) - kinetic_energy(wi, k->pose(t - h))) /
                      (2 * h);
    err = std::max(err, std::abs(inertial_power(wi, k->pose(t)) - dk));
    scale = std::max(scale, std::abs(dk));
  }
  out.push_back(check_max("quasisteady.inertial_power.vs_dKdt", err / scale, 1e-6,
                          "central difference of the kinetic energy, O(h^2)",
                          "hawkmoth2 plate of 35 mg (Table 4.1), harmonic flapping 26 Hz"));
  // Mid-downstroke the wing pushes the air: positive aerodynamic power.
  QuasiSteadyParams qp;
  const BladeElementModel be(wing, qp);
  const Pose p = k->pose(0.3 * T);
  const WingLoads l = be.loads(p);
  out.push_back(check_min("quasisteady.aero_power.mid_downstroke_positive", l.power, 0.0,
                          "a wing moving through air does work on it", "t = 0.3 T"));
}

}  // namespace

std::vector<CheckResult> verify_quasisteady(const SuiteOptions& o) {
  std::vector<CheckResult> out;
  steady_checks(out, o.full);
  steady_ellipse_checks(out);
  term_checks(out);
  flapping_checks(out);
  power_checks(out);
  return out;
}

}  // namespace flexfly::quasisteady
