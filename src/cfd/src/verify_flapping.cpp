// `flexfly verify flapping`: the prescribed motion of flapping and morphing wings in the CFD,
// each row against an exact property (docs/cfd.md, "Flapping wings"):
//  - the wall velocity given to the solver is the time derivative of the wall's motion: against
//    a fourth-order difference quotient of the wall's face centres (flat and morphing, right
//    and mirrored left wing);
//  - a uniform stream stays uniform on the flapping and on the morphing wing grid (discrete
//    geometric conservation law);
//  - two mirrored wings on a symmetric body give no lateral force and no roll or yaw moment.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include "flexfly/cfd/flapping_wings.hpp"
#include "flexfly/cfd/verify.hpp"
#include "flexfly/core/stopwatch.hpp"
#include "flexfly/core/units.hpp"
#include "flexfly/fluid/verify.hpp"
#include "flexfly/model/body.hpp"
#include "flexfly/model/planform_builders.hpp"
#include "flexfly/overset/body_grid.hpp"

namespace flexfly::cfd {
namespace {

// Thesis ch. 3: R = 3.60 cm, c_m = 1.24 cm, f = 39 Hz, stroke plane 23 deg, amplitude 101 deg;
// an elliptic outline keeps the checks free of data files.
constexpr double kR = 0.036, kC = 0.0124, kF = 39;

const model::Planform& check_planform() {
  static const model::Planform p = model::make_ellipse_planform({kR, kC}, 512);
  return p;
}

// All three stroke angles move, with a second harmonic in each, so that every term of the pose
// is exercised.
std::shared_ptr<const model::Kinematics> check_kinematics(model::WingSide side) {
  model::FlappingParams p;
  p.frequency = kF;
  p.stroke_plane = 23 * kDeg;
  p.phi = {0.0, {-0.5 * 101 * kDeg, 0.04}, {0.0, 0.06}};
  p.theta = {0.1, {0.0, 0.08}, {0.03, 0.0}};
  p.alpha = {std::numbers::pi, {0.05, 0.0}, {-50 * kDeg, 0.1}};
  p.hinge = Vec3(0, -1.2 * kC, 0);
  p.side = side;
  return model::make_kinematics(p);
}

// A smooth deformation of the kind the capture pipeline measures: spanwise bending, a twist
// growing towards the tip and a camber, each oscillating over the wingbeat.
SurfaceDeformation check_deformation() {
  const double w = 2 * std::numbers::pi * kF;
  const auto shape = [](double x, double y) {
    const double s = x / kR, e = y / kC;
    return std::array<double, 3>{0.3 * s * s, 0.25 * s * e, 0.1 * (e * e - 0.25)};
  };
  SurfaceDeformation d;
  d.displacement = [=](double x, double y, double t) {
    const auto a = shape(x, y);
    return Vec3(0, 0, kC * (a[0] * std::sin(w * t) + a[1] * std::cos(w * t) + a[2] * std::sin(w * t + 0.5)));
  };
  d.rate = [=](double x, double y, double t) {
    const auto a = shape(x, y);
    return Vec3(0, 0, kC * w * (a[0] * std::cos(w * t) - a[1] * std::sin(w * t) + a[2] * std::cos(w * t + 0.5)));
  };
  return d;
}

FlappingWing check_wing(model::WingSide side, bool morphing) {
  FlappingWing w;
  w.name = side == model::WingSide::right ? "right" : "left";
  w.kinematics = check_kinematics(side);
  w.mirrored = side == model::WingSide::left;
  if (morphing) w.deformation = check_deformation();
  w.mass = 35e-6;
  return w;
}

overset::WingGridSettings check_wing_grid() {
  overset::WingGridSettings g;
  g.points_around = 25;
  g.points_normal = 13;
  g.points_span = 9;
  g.edge_cells = 3;
  g.first_spacing = 5e-3;
  g.outer_distance = 1.0;
  return g;
}

PrescribedWingMotion check_motion(model::WingSide side, bool morphing) {
  const overset::Block grid = overset::WingGridGenerator(check_planform(), check_wing_grid()).generate();
  return PrescribedWingMotion(check_wing(side, morphing), grid, check_planform(), {}, kC);
}

template <class F>
auto difference_quotient(const F& f, double t, double h) {
  using Value = std::decay_t<decltype(f(t))>;
  return Value((8.0 * (f(t + h) - f(t - h)) - (f(t + 2 * h) - f(t - 2 * h))) / (12 * h));
}

// Largest |u_wall - d/dt (face centre)| over the wall faces at eight phases, relative to U_ref.
CheckResult wall_velocity_row(bool morphing) {
  const auto t0 = std::chrono::steady_clock::now();
  double err = 0;
  int faces = 0;
  const double T = 1 / kF;
  const Scales sc = flapping_scales(check_planform(), *check_kinematics(model::WingSide::right), 1.225, 1.5e-5);
  for (model::WingSide side : {model::WingSide::right, model::WingSide::left}) {
    const PrescribedWingMotion m = check_motion(side, morphing);
    const overset::Block& g = m.frame_grid();
    const int nic = g.ni - 1, nkc = g.nk - 1;
    faces = nic * nkc;
    for (int n = 0; n < 8; ++n) {
      const double t = (n + 0.37) * T / 8;
      const std::vector<Vec3> v = m.wall_face_velocity(t);
      const auto centres = [&](double s) {
        const std::vector<Vec3> x = m.nodes(s);
        Eigen::VectorXd c(3 * nic * nkc);
        for (int i = 0; i < nic; ++i)
          for (int k = 0; k < nkc; ++k) {
            const Vec3 f = 0.25 * (x[g.point(i, 0, k)] + x[g.point(i + 1, 0, k)] + x[g.point(i, 0, k + 1)] +
                                   x[g.point(i + 1, 0, k + 1)]);
            c.segment<3>(3 * (k + nkc * i)) = f;
          }
        return c;
      };
      const Eigen::VectorXd dc = difference_quotient(centres, t, 2e-4 * T);
      for (std::size_t f = 0; f < v.size(); ++f)
        err = std::max(err, (v[f] - Vec3(dc.segment<3>(3 * Eigen::Index(f)))).norm() / sc.velocity);
    }
  }
  const char* kind = morphing ? "morphing" : "flat";
  return check_max(fmt::format("flapping.wall_velocity.{}.max_rel_error", kind), err, 1e-10,
                   "exact: the wall velocity is the time derivative of the wall's motion",
                   fmt::format("{} wing, right and mirrored left, all three stroke angles with second harmonics{}; "
                               "{} wall faces at 8 phases against a 4th-order difference quotient "
                               "(step 2e-4 T); relative to U_ref = {:.3f} m/s; {:.1f} s",
                               kind, morphing ? ", bending, twist and camber" : "", faces, sc.velocity,
                               seconds_since(t0)));
}

// A uniform stream through the wing grid alone (far field on every face but the periodic
// ones), the grid moved by the flapping kinematics and deformed by the morphing field.
CheckResult freestream_row(bool morphing, bool full) {
  const auto t0 = std::chrono::steady_clock::now();
  const PrescribedWingMotion m = check_motion(model::WingSide::right, morphing);
  const Scales sc = flapping_scales(check_planform(), *m.wing().kinematics, 1.225, 1.5e-5);
  const overset::Block& g = m.frame_grid();
  const int per_beat = 40, steps = full ? per_beat : 12;
  fluid::NodeBox box;
  box.ni = g.ni - 1;
  box.nj = g.nj - 1;
  box.nk = g.nk - 1;
  for (const Vec3& x : m.nodes(0)) box.x.push_back(x / sc.length);
  const double err = fluid::moving_block_freestream_error(
      box, true,
      [&](double t, int, const std::vector<Vec3>&, std::vector<Vec3>& cur) {
        const std::vector<Vec3> x = m.nodes(t * sc.time());
        for (std::size_t n = 0; n < x.size(); ++n) cur[n] = x[n] / sc.length;
      },
      1 / (kF * per_beat * sc.time()), steps, Vec3(0.5, 0.2, -0.1));
  const char* kind = morphing ? "morphing" : "flat";
  return check_max(fmt::format("flapping.freestream.{}.velocity_error", kind), err, 1e-10,
                   "exact: uniform flow is a solution; discrete GCL (Thomas & Lombard 1979)",
                   fmt::format("{} wing grid {}x{}x{} cells, {} BDF2 steps of T/{}; {:.1f} s", kind, box.ni, box.nj,
                               box.nk, steps, per_beat, seconds_since(t0)));
}

// Two mirrored wings on a symmetric body in still air, the sub-iterations converged far below
// the symmetry asked for: the lateral force and the roll and yaw moments about the symmetry
// plane vanish.
std::vector<CheckResult> symmetry_rows(bool full) {
  const auto t0 = std::chrono::steady_clock::now();
  FlappingCfdSettings s;
  s.grid.wing = check_wing_grid();
  s.grid.background_spacing = 0.5;
  s.grid.background_ratio = 1.4;
  s.grid.far_field = 2;
  // LU-SGS sweeps to round-off: on this coarse system from rest they reach 1e-11, where GMRES(30)
  // stalls near 1e-4.
  s.krylov_dim = 0;
  s.steps_per_wingbeat = 40;
  s.wingbeats = (full ? 4.0 : 2.0) / s.steps_per_wingbeat;
  s.max_subiterations = 3000;
  s.residual_drop = 1e-14;
  s.residual_abs = 1e-10;
  std::vector<FlappingWing> wings{check_wing(model::WingSide::right, false), check_wing(model::WingSide::left, false)};
  // The default body between the wings, level (symmetric about the XZ plane).
  overset::BodyGridSettings bg;
  bg.first_spacing = 2e-2;
  bg.points_around = 17;
  bg.points_normal = 9;
  bg.points_axial = 17;
  BodyGrid body;
  body.grid = overset::make_body_grid(model::make_body(), bg);
  FlappingWingsCfd sim(check_planform(), std::move(wings), body, 1.225, 1.5e-5, s);
  while (!sim.finished()) sim.step();
  const FlappingSample& q = sim.latest();
  const Vec3 F = q.total_force();
  Vec3 M = q.body_moment + body.origin.cross(q.body_force);
  for (std::size_t w = 0; w < q.wings.size(); ++w)
    M += q.wings[w].moment + sim.wings()[w].wing().kinematics->pose(q.t).position.cross(q.wings[w].force);
  const double fz = std::abs(F.z());
  const std::string note = fmt::format(
      "flat wings at hinges y = -+{:.1f} c_m beside the body, {} steps of T/{} from rest, LU-SGS to residual 1e-10; F_z = {:.4e} N, F_y = {:.2e} N, "
      "M_x = {:.2e}, M_z = {:.2e} N m; {} cells; last step {} sub-iterations to residual {:.1e}; {:.1f} s",
      1.2, sim.steps(), s.steps_per_wingbeat, F.z(), F.y(), M.x(), M.z(), [&] {
        std::size_t n = 0;
        for (const auto& b : sim.solver().blocks()) n += b.interior_cells();
        return n;
      }(),
      q.subiterations, q.residual, seconds_since(t0));
  const std::string src = "exact: mirror symmetry in the XZ plane";
  return {check_max("flapping.symmetry.lateral_force_over_vertical", std::abs(F.y()) / fz, 1e-8, src, note),
          check_max("flapping.symmetry.roll_yaw_moment_over_vertical_force_R",
                    std::max(std::abs(M.x()), std::abs(M.z())) / (fz * kR), 1e-8, src, note)};
}

}  // namespace

std::vector<CheckResult> verify_flapping(const SuiteOptions& o) {
  std::vector<CheckResult> rows;
  for (bool morphing : {false, true}) {
    add_rows(rows, "flapping.wall_velocity", [&] { return wall_velocity_row(morphing); });
    add_rows(rows, "flapping.freestream", [&] { return freestream_row(morphing, o.full); });
  }
  add_rows(rows, "flapping.symmetry", [&] { return symmetry_rows(o.full); });
  return rows;
}

}  // namespace flexfly::cfd
