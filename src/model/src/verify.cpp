#include "flexfly/model/verify.hpp"
#include "flexfly/core/paths.hpp"

#include <fmt/format.h>
#include <numbers>

#include <cmath>
#include <filesystem>

#include "flexfly/model/body.hpp"
#include "flexfly/model/derivative_check.hpp"
#include "flexfly/model/kinematics.hpp"
#include "flexfly/model/planform_builders.hpp"
#include "flexfly/model/wing_mesh.hpp"
#include "flexfly/io/vtk.hpp"
#include "flexfly/model/model_io.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::model {
namespace {

std::string data_file(const std::string& rel) {
  if (std::filesystem::exists(rel)) return rel;
  return source_path(rel);
}

constexpr const char* kEllipseSrc =
    "closed form: ellipse with semi-axes a = R/2, b: S = pi a b, S1 = S R/2, S2 = 5 S R^2/16, "
    "S3 = 7 S R^3/32";

// Chapter 2 revolving wing (thesis 2.2.1; design notes 3).
RevolvingParams chapter2_revolving() {
  RevolvingParams p;
  const double R = 0.0505, cm = 0.0183;
  p.omega = 104.41;
  p.t_accel = 1.64 * cm / (p.omega * R);
  return p;
}

void ellipse_checks(std::vector<CheckResult>& out, bool full) {
  const PlanformScale sc{0.0505, 0.0183};
  const int n = full ? 32768 : 8192;
  const Planform e = make_ellipse_planform(sc, n);
  const double a = sc.R / 2, b = 2 * sc.c_m / std::numbers::pi, S = std::numbers::pi * a * b;
  const std::string note = fmt::format("polygon of {} vertices on the ellipse", n);
  out.push_back(check_rel("model.planform.ellipse.area", e.area(), S, 1e-6, kEllipseSrc, note));
  out.push_back(check_rel("model.planform.ellipse.S1", e.S1(), S * sc.R / 2, 1e-6, kEllipseSrc,
                          note));
  out.push_back(check_rel("model.planform.ellipse.S2", e.S2(), 5 * S * sc.R * sc.R / 16, 1e-6,
                          kEllipseSrc, note));
  out.push_back(check_rel("model.planform.ellipse.S3", e.S3(),
                          7 * S * sc.R * sc.R * sc.R / 32, 1e-6, kEllipseSrc, note));
  // Observed order of the polygon's S2 error (inscribed polygon: second order).
  auto err = [&](int m) {
    return std::abs(make_ellipse_planform(sc, m).S2() / (5 * S * sc.R * sc.R / 16) - 1);
  };
  const double order = std::log2(err(256) / err(512));
  out.push_back(check_abs("model.planform.ellipse.S2_order", order, 2.0, 0.05,
                          "inscribed polygon: error O(N^-2)", "N = 256 -> 512"));
}

void beta_checks(std::vector<CheckResult>& out, bool full) {
  const int n = full ? 32768 : 8192;
  const BetaPlanformParams bp;
  const BetaShape s = beta_shape(bp);
  const Planform p = make_beta_planform(bp, {0.0505, 0.0183}, n);
  const std::string src =
      "Ellington 1984 (Phil. Trans. R. Soc. B 305, 17-40): beta-distribution moments "
      "E[r^k] = prod_{j<k} (p+j)/(p+q+j)";
  const std::string note = fmt::format("r1_hat = 0.436, r2 from 0.929 r1^0.732; p = {:.4f}, "
                                       "q = {:.4f}; {} stations", s.p, s.q, n);
  out.push_back(check_rel("model.planform.beta.area", p.area(), 0.0505 * 0.0183, 1e-6,
                          "c(r) normalised to mean chord c_m: S = c_m R", note));
  out.push_back(check_rel("model.planform.beta.r1", p.r1(), s.r1, 1e-6, src, note));
  out.push_back(check_rel("model.planform.beta.r2", p.r2(), s.r2, 1e-6, src, note));
  out.push_back(check_rel("model.planform.beta.r3", p.r3(), s.r3, 1e-6, src, note));
}

void hawkmoth_checks(std::vector<CheckResult>& out, const SuiteOptions& o) {
  const FourierOutline f = read_fourier_outline(data_file("data/hawkmoth_wing.toml"),
                                                "hawkmoth2");
  const PlanformScale scales[] = {{0.0505, 0.0183}, {0.0488, 0.0186}, {1.0, 0.1}};
  for (const PlanformScale& sc : scales) {
    const Planform p = make_fourier_planform(f, sc);
    const std::string note = fmt::format("hawkmoth2 outline, R = {} m, c_m = {} m", sc.R, sc.c_m);
    out.push_back(check_abs(fmt::format("model.planform.hawkmoth2.r2.R_{:g}mm", sc.R * 1000), p.r2(),
                            0.505, 0.005,
                            "data/hawkmoth_wing.toml header (r2 = 0.505)", note));
  }
  const Planform p = make_fourier_planform(f, scales[0]);
  const std::string src = "data/hawkmoth_wing.toml header (3 digits)";
  out.push_back(check_abs("model.planform.hawkmoth2.r1", p.r1(), 0.436, 6e-4, src));
  out.push_back(check_abs("model.planform.hawkmoth2.r3", p.r3(), 0.556, 6e-4, src));
  // Mid-surface mesh: covers the outline (the trailing-edge notch is bridged) with sound angles.
  const int nspan = o.full ? 80 : 40;
  const WingMesh m = mesh_planform(p, {nspan, 6});
  const MeshQuality q = mesh_quality(m);
  const std::string mnote = fmt::format("h = R/{}; {} triangles, {} points", nspan, q.triangles,
                                        q.points);
  out.push_back(check_rel("model.mesh.hawkmoth2.area_vs_outline", q.area, p.area(), 1e-2,
                          "outline area (polygon moments); the mesh bridges the notch and "
                          "chords the rounded edges", mnote));
  out.push_back(check_abs("model.mesh.hawkmoth2.open_boundary_edges", q.open_boundary_edges, 0,
                          0, "a conforming triangulation of the outline", mnote));
  out.push_back(check_min("model.mesh.hawkmoth2.min_angle_deg", q.min_angle_deg, 20.0,
                          "element quality target for the shell solver (flexfly)", mnote));
  if (!o.output_dir.empty()) {  // for inspection in ParaView
    std::filesystem::create_directories(o.output_dir);
    io::write_vtp(o.output_dir + "/model_hawkmoth2_mesh.vtp", to_surface_mesh(m));
  }
}

void kinematics_checks(std::vector<CheckResult>& out, bool full) {
  const std::string fd_src = "central differences of the pose, O(h^2)";
  // Revolving: swept angle at T_accel.
  const RevolvingParams rp = chapter2_revolving();
  const auto rev = make_kinematics(rp);
  out.push_back(check_abs("model.kinematics.revolving.sweep_at_taccel_deg",
                          rev->revolution_angle(rp.t_accel) / kDeg, 21.7, 0.05,
                          "thesis 2.2.1, Eq. 2.1: the wing has swept 21.7 deg at T_accel",
                          fmt::format("T_accel = {:.6g} s = 1.64 c_m/U_ref", rp.t_accel)));
  const int ns = full ? 200 : 20;
  std::vector<double> times;
  for (int i = 0; i < ns; ++i) times.push_back(rp.t_accel * (0.05 + 0.9 * i / (ns - 1)));
  for (double t : {1.5, 3.0, 20.0}) times.push_back(t * rp.t_accel);
  const double hr = 1e-5 * rp.t_accel;
  DerivativeErrors e = derivative_errors(*rev, times, hr, 1e-3 * rp.omega,
                                         1e-3 * rp.omega / rp.t_accel);
  out.push_back(check_max("model.kinematics.revolving.omega_fd_rel", e.omega, 1e-6, fd_src,
                          "h = 1e-5 T_accel"));
  out.push_back(check_max("model.kinematics.revolving.alpha_fd_rel", e.alpha, 1e-6, fd_src,
                          "h = 1e-5 T_accel"));

  // Flapping: a multi-harmonic stroke with all three angles.
  FlappingParams fp = harmonic_flapping(26.0, 1.71, 24 * kDeg, std::numbers::pi / 2, -50 * kDeg);
  fp.phi.a.push_back(0.05);
  fp.phi.b.push_back(-0.03);
  fp.theta = FourierSeries{0.04, {0.05, 0.02, 0.01}, {-0.03, 0.015, 0.0}};
  fp.alpha.a.push_back(0.1);
  fp.alpha.b.push_back(0.07);
  fp.hinge = Vec3(0.002, -0.004, 0.001);
  std::vector<double> ft;
  const double T = 1 / fp.frequency;
  for (int i = 0; i < ns; ++i) ft.push_back(T * (i + 0.37) / ns);
  for (WingSide side : {WingSide::right, WingSide::left}) {
    fp.side = side;
    const auto k = make_kinematics(fp);
    e = derivative_errors(*k, ft, 1e-5 * T, 1e-3 * 2 * std::numbers::pi / T, 1e-3 * 4 * std::numbers::pi * std::numbers::pi / (T * T));
    const char* s = side == WingSide::right ? "right" : "left";
    out.push_back(check_max(fmt::format("model.kinematics.flapping.{}.omega_fd_rel", s), e.omega,
                            1e-6, fd_src, "h = 1e-5 T"));
    out.push_back(check_max(fmt::format("model.kinematics.flapping.{}.alpha_fd_rel", s), e.alpha,
                            1e-6, fd_src, "h = 1e-5 T"));
  }

  // Tabulated: 48 samples of the flapping stroke, checked between knots.
  TabulatedParams tp;
  tp.frequency = fp.frequency;
  tp.stroke_plane = fp.stroke_plane;
  const int nk = 48;
  for (int i = 0; i < nk; ++i) {
    const double tau = static_cast<double>(i) / nk;
    tp.phase.push_back(tau);
    tp.phi.push_back(fp.phi.value(tau));
    tp.theta.push_back(fp.theta.value(tau));
    tp.alpha.push_back(fp.alpha.value(tau));
  }
  const auto tab = make_kinematics(tp);
  std::vector<double> tt;
  for (int i = 0; i < nk; i += (full ? 1 : 4)) tt.push_back(T * (i + 0.5) / nk);
  e = derivative_errors(*tab, tt, 1e-5 * T, 1e-3 * 2 * std::numbers::pi / T, 1e-3 * 4 * std::numbers::pi * std::numbers::pi / (T * T));
  out.push_back(check_max("model.kinematics.tabulated.omega_fd_rel", e.omega, 1e-6, fd_src,
                          "h = 1e-5 T, times between spline knots"));
  out.push_back(check_max("model.kinematics.tabulated.alpha_fd_rel", e.alpha, 1e-6, fd_src,
                          "h = 1e-5 T, times between spline knots"));
  // The periodic spline through 48 samples reproduces the smooth stroke (fourth order).
  double dev = 0;
  for (int i = 0; i < 400; ++i) {
    const double t = T * i / 400.0;
    dev = std::max(dev, std::abs(tab->angles(t).phi.q - fp.phi.value(fp.frequency * t)));
  }
  out.push_back(check_max("model.kinematics.tabulated.phi_spline_dev_rad", dev, 1e-4,
                          "periodic cubic spline error O(h^4) on a smooth periodic function",
                          "48 knots"));
}

void body_checks(std::vector<CheckResult>& out) {
  const BodyModel b = make_body();
  out.push_back(check_rel("model.body.total_mass_mg", b.total_mass * 1e6, 1591.0, 1e-12,
                          "thesis Table 4.1: 107 + 596 + 818 + 2 x 35 mg"));
  // Principal moment about the body axis: sum of m d^2/10 (all centres lie on x_b).
  const BodyParams p;
  const double ixx = (p.head.mass * p.head.diameter * p.head.diameter +
                      p.thorax.mass * p.thorax.diameter * p.thorax.diameter +
                      p.abdomen.mass * p.abdomen.diameter * p.abdomen.diameter) / 10;
  out.push_back(check_rel("model.body.Ixx", b.inertia(0, 0), ixx, 1e-12,
                          "solid ellipsoid I_xx = m d^2/10; parallel axes along x_b add nothing"));
}

}  // namespace

std::vector<CheckResult> verify_model(const SuiteOptions& o) {
  std::vector<CheckResult> out;
  ellipse_checks(out, o.full);
  beta_checks(out, o.full);
  hawkmoth_checks(out, o);
  kinematics_checks(out, o.full);
  body_checks(out);
  return out;
}

}  // namespace flexfly::model
