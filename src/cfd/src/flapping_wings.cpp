#include "flexfly/cfd/flapping_wings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "flexfly/cfd/revolving_wing.hpp"
#include "flexfly/core/error.hpp"
#include "flexfly/core/log.hpp"
#include "flexfly/fluid/forces.hpp"
#include "flexfly/overset/background_grid.hpp"
#include "flexfly/overset/hawkmoth.hpp"

namespace flexfly::cfd {
namespace {

fluid::NodeBox to_fluid(const overset::Block& b, double length) {
  fluid::NodeBox g;
  g.ni = b.ni - 1;
  g.nj = b.nj - 1;
  g.nk = b.nk - 1;
  g.x.reserve(b.x.size());
  for (const Vec3& p : b.x) g.x.push_back(p / length);
  return g;
}

const FlappingCfdSettings& checked(const FlappingCfdSettings& s) {
  if (s.steps_per_wingbeat < 8)
    throw InputError(fmt::format("cfd: steps per wingbeat must be >= 8 (found {})", s.steps_per_wingbeat));
  if (!(s.wingbeats > 0)) throw InputError(fmt::format("cfd: wingbeats must be > 0 (found {})", s.wingbeats));
  return s;
}

std::vector<PrescribedWingMotion> wing_motions(std::vector<FlappingWing> wings, const model::Planform& planform,
                                               const FlappingCfdSettings& s) {
  if (wings.empty() || wings.size() > 2) throw InputError(fmt::format("cfd: one or two wings (found {})", wings.size()));
  const overset::Block grid = overset::WingGridGenerator(planform, s.grid.wing).generate();
  std::vector<PrescribedWingMotion> out;
  for (FlappingWing& w : wings) {
    out.emplace_back(std::move(w), grid, planform, s.deformation, planform.mean_chord());
    if (std::abs(out.back().period() - out.front().period()) > 1e-12 * out.front().period())
      throw InputError("cfd: the wings flap with different periods");
  }
  return out;
}

}  // namespace

Vec3 FlappingSample::total_force() const {
  Vec3 f = body_force;
  for (const WingLoads& w : wings) f += w.force;
  return f;
}
double FlappingSample::total_power_aero() const {
  double p = 0;
  for (const WingLoads& w : wings) p += w.power_aero;
  return p;
}
double FlappingSample::total_power_inertial() const {
  double p = 0;
  for (const WingLoads& w : wings) p += w.power_inertial;
  return p;
}

FlappingGrid flapping_grid_level(const std::string& name) {
  const RevolvingGrid r = revolving_grid_level(name);
  FlappingGrid g;
  g.wing = r.wing;
  g.background_spacing = r.background_spacing;
  g.background_ratio = r.background_ratio;
  return g;
}

FlappingGrid flapping_check_grid() {
  FlappingGrid g;
  g.wing.points_around = 25;
  g.wing.points_normal = 11;
  g.wing.points_span = 9;
  g.wing.edge_cells = 3;
  g.wing.first_spacing = 5e-3;
  g.wing.outer_distance = 1.0;
  g.background_spacing = 0.6;
  g.background_ratio = 1.5;
  g.far_field = 1.5;
  return g;
}

double stroke_amplitude(const model::Kinematics& k) {
  const double T = k.period();
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i < 720; ++i) {
    const double phi = k.angles(i * T / 720).phi.q;
    lo = std::min(lo, phi);
    hi = std::max(hi, phi);
  }
  return hi - lo;
}

Scales flapping_scales(const model::Planform& wing, const model::Kinematics& k, double rho, double nu) {
  Scales s;
  s.length = wing.mean_chord();
  s.velocity = 2 * stroke_amplitude(k) * wing.R() / k.period();
  s.density = rho;
  s.viscosity = nu;
  validate(s);
  return s;
}

overset::BackgroundSettings flapping_background(const std::vector<PrescribedWingMotion>& wings,
                                                const std::optional<BodyGrid>& body, const FlappingGrid& grid,
                                                double c, double R) {
  std::vector<overset::Block> covered;
  for (const PrescribedWingMotion& w : wings)
    for (int n = 0; n < 36; ++n) {
      overset::Block p = w.frame_grid();
      p.x = w.nodes(n * w.period() / 36);
      covered.push_back(std::move(p));
    }
  if (body) covered.push_back(body->grid);
  overset::BackgroundSettings bs = overset::background_around(covered, grid.background_margin * c,
                                                              grid.background_spacing * c, grid.background_ratio,
                                                              grid.far_field * R);
  bs.core_lo.z() -= grid.core_depth * R;
  return bs;
}

FlappingWingsCfd::FlappingWingsCfd(const model::Planform& planform, std::vector<FlappingWing> wings,
                                   std::optional<BodyGrid> body, double rho, double nu,
                                   const FlappingCfdSettings& s, const std::vector<FlappingSample>& earlier)
    : start_(std::chrono::steady_clock::now()),
      wings_(wing_motions(std::move(wings), planform, checked(s))),
      body_(std::move(body)),
      s_(s),
      scales_(flapping_scales(planform, *wings_.front().wing().kinematics, rho, nu)),
      rho_(rho),
      R_(planform.R()),
      period_(wings_.front().period()),
      flow_(fluid_settings(s_, scales_, period_ / s_.steps_per_wingbeat / scales_.time()), overset_settings(s_, true)) {
  build_grids();
  flow_.initialise([](const Vec3&) { return fluid::State{0, 0, 0, 0}; });
  if (!s_.restart.empty()) restart(earlier);
  set_face_velocities(solver().time() * scales_.time());
  flow_.solver().update_ghosts();
  history_.push_back(sample(0, 0.0));
  std::size_t wing_cells = 0;
  for (int b : wing_blocks_) wing_cells += solver().block(b).interior_cells();
  log::info("cfd: {} flapping wing{}{}, Re = {:.0f}, f = {:.4g} Hz, {} steps per wingbeat; wing grids {} cells, "
            "{}background {} cells",
            wings_.size(), wings_.size() > 1 ? "s" : "", body_ ? " and a body" : "", scales_.reynolds(),
            1 / period_, s_.steps_per_wingbeat, wing_cells,
            body_ ? fmt::format("body {} cells, ", solver().block(body_block_).interior_cells()) : "",
            solver().block(background_block_).interior_cells());
  log::info("cfd: overset assembly: {}", flow_.assembly().report.summary());
}

void FlappingWingsCfd::build_grids() {
  using overset::FaceKind;
  const double c = scales_.length;
  background_ = s_.background ? *s_.background : flapping_background(wings_, body_, s_.grid, c, R_);
  const overset::Block bg = overset::make_background_grid(background_);

  fluid::BoundaryCondition wall;
  wall.type = fluid::BcType::wall;
  for (std::size_t w = 0; w < wings_.size(); ++w) {
    overset::Block wb = wings_[w].frame_grid();
    wb.x = wings_[w].nodes(0);
    const std::string& name = wings_[w].wing().name;
    const int b = flow_.add_block(to_fluid(wb, c), name.empty() ? fmt::format("wing{}", w) : name,
                                  {FaceKind::periodic, FaceKind::periodic, FaceKind::wall, FaceKind::overset,
                                   FaceKind::overset, FaceKind::overset});
    flow_.solver().set_periodic(b, 0);
    flow_.solver().set_bc(b, fluid::jmin, wall);
    wing_blocks_.push_back(b);
  }
  if (body_) {
    const overset::Block& g = body_->grid;
    if (!g.periodic_i() || g.faces[2] != FaceKind::wall)
      throw InputError("cfd: the body grid must be an O-grid (periodic i) with its wall on jmin");
    body_block_ = flow_.add_block(to_fluid(g, c), "body", g.faces);
    flow_.solver().set_periodic(body_block_, 0);
    flow_.solver().set_bc(body_block_, fluid::jmin, wall);
  }
  background_block_ = flow_.add_block(to_fluid(bg, c), "background",
                                      {FaceKind::farfield, FaceKind::farfield, FaceKind::farfield,
                                       FaceKind::farfield, FaceKind::farfield, FaceKind::farfield});
  fluid::BoundaryCondition far;
  far.type = s_.far_field;
  for (int f = 0; f < 6; ++f) flow_.solver().set_bc(background_block_, fluid::BlockFace(f), far);
  flow_.set_motion([this](double t, int block, const std::vector<Vec3>&, std::vector<Vec3>& cur) {
    move_block(t, block, cur);
  });
}

void FlappingWingsCfd::move_block(double t_solver, int block, std::vector<Vec3>& current) {
  if (block == body_block_ && !body_nodes_.empty()) {
    current = body_nodes_;
    return;
  }
  const auto it = std::find(wing_blocks_.begin(), wing_blocks_.end(), block);
  if (it == wing_blocks_.end()) return;  // a held body and the background stay
  const int w = int(it - wing_blocks_.begin());
  const double t = t_solver * scales_.time();
  const PrescribedWingMotion& wing = wings_[std::size_t(w)];
  const Pose pose = wing.wing().kinematics->pose(t);
  double ratio = 1;
  const std::vector<Vec3> y = wing.frame_nodes(t, &ratio);
  for (std::size_t n = 0; n < y.size(); ++n) current[n] = pose.to_global(y[n]) / scales_.length;
  if (w == 0) min_volume_ratio_ = 1;
  min_volume_ratio_ = std::min(min_volume_ratio_, ratio);
  std::vector<Vec3> v = wing.wall_face_velocity(t);
  for (Vec3& u : v) u /= scales_.velocity;
  flow_.solver().set_wall_face_velocity(block, fluid::jmin, std::move(v));
}

void FlappingWingsCfd::set_face_velocities(double t) {
  for (std::size_t w = 0; w < wings_.size(); ++w) {
    std::vector<Vec3> v = wings_[w].wall_face_velocity(t);
    for (Vec3& u : v) u /= scales_.velocity;
    flow_.solver().set_wall_face_velocity(wing_blocks_[w], fluid::jmin, std::move(v));
  }
}

void FlappingWingsCfd::restart(const std::vector<FlappingSample>& earlier) {
  flow_.read_checkpoint(s_.restart);
  const double t = solver().time() * scales_.time();
  for (const FlappingSample& e : earlier)
    if (e.t < t - 1e-9 * period_) history_.push_back(e);
}

void FlappingWingsCfd::set_body(std::vector<Vec3> nodes, const Mat3& frame, const Vec3& origin) {
  if (!body_) throw InputError("cfd: set_body without a body grid");
  if (nodes.size() != body_->grid.x.size())
    throw InputError(fmt::format("cfd: the body grid has {} nodes, set_body gives {}", body_->grid.x.size(),
                                 nodes.size()));
  for (Vec3& p : nodes) p /= scales_.length;
  body_nodes_ = std::move(nodes);
  body_->frame = frame;
  body_->origin = origin;
}

void FlappingWingsCfd::repeat_step(const StepStart& start) {
  flow_.solver().restore(start.fluid);
  history_.resize(start.history);
  steps_ = start.steps;
}

void FlappingWingsCfd::set_time_step(double seconds) {
  if (!(seconds > 0)) throw InputError(fmt::format("cfd: the time step must be > 0 (found {} s)", seconds));
  const double dt = seconds / scales_.time();
  if (dt != solver().settings().dt) flow_.solver().set_time_step(dt);
}

fluid::WallFaceForces FlappingWingsCfd::body_face_forces() const {
  if (!body_) throw InputError("cfd: body_face_forces without a body grid");
  fluid::WallFaceForces f = fluid::wall_face_forces(solver(), body_block_, fluid::jmin);
  for (Vec3& x : f.force) x *= scales_.force();
  for (Vec3& x : f.centre) x *= scales_.length;
  return f;
}

bool FlappingWingsCfd::finished() const { return latest().t >= s_.wingbeats * period_ - 1e-9 * period_; }

void FlappingWingsCfd::step() {
  const auto t0 = std::chrono::steady_clock::now();
  const fluid::StepReport rep = flow_.step();
  step_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++steps_;
  history_.push_back(sample(rep.subiterations, rep.residual));
  log::debug("cfd step {}: t/T {:.4f}, {} sub-iterations, residual {:.3e} -> {:.3e}, F_z {:.4g} N", rep.step,
             latest().phase, rep.subiterations, rep.residual0, rep.residual, latest().total_force().z());
}

FlappingSample FlappingWingsCfd::sample(int subiterations, double residual) const {
  const Scales& sc = scales_;
  FlappingSample out;
  out.t = solver().time() * sc.time();
  out.phase = out.t / period_;
  for (std::size_t w = 0; w < wings_.size(); ++w) {
    const int blk = wing_blocks_[w];
    const Vec3 base = wings_[w].wing().kinematics->pose(out.t).position;
    const fluid::WallLoads L =
        fluid::wall_loads(solver(), base / sc.length, [&](int b, fluid::BlockFace) { return b == blk; });
    WingLoads l;
    l.force = L.force() * sc.force();
    l.moment = L.moment() * sc.moment();
    l.power_aero = L.power() * sc.power();
    l.power_inertial = wings_[w].inertial_power(out.t);
    out.wings.push_back(l);
  }
  if (body_) {
    const int blk = body_block_;
    const fluid::WallLoads L =
        fluid::wall_loads(solver(), body_->origin / sc.length, [&](int b, fluid::BlockFace) { return b == blk; });
    out.body_force = L.force() * sc.force();
    out.body_moment = L.moment() * sc.moment();
  }
  out.subiterations = subiterations;
  out.residual = residual;
  out.min_volume_ratio = min_volume_ratio_;
  return out;
}

double FlappingWingsCfd::wall_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::vector<WingbeatMean> wingbeat_means(const std::vector<FlappingSample>& history, double period) {
  std::vector<WingbeatMean> out;
  if (history.size() < 2 || !(period > 0)) return out;
  const double eps = 1e-9 * period;
  for (int n = 1;; ++n) {
    const double a = (n - 1) * period, b = n * period;
    if (history.back().t < b - eps) break;
    if (history.front().t > a + eps) continue;
    WingbeatMean m;
    m.wingbeat = n;
    double span = 0;
    for (std::size_t i = 1; i < history.size(); ++i) {
      const FlappingSample &p = history[i - 1], &q = history[i];
      if (p.t < a - eps || q.t > b + eps) continue;
      const double dt = q.t - p.t;
      span += dt;
      m.vertical_force += 0.5 * dt * (p.total_force().z() + q.total_force().z());
      m.horizontal_force += 0.5 * dt * (p.total_force().x() + q.total_force().x());
      m.power_aero += 0.5 * dt * (p.total_power_aero() + q.total_power_aero());
      m.power_inertial += 0.5 * dt * (p.total_power_inertial() + q.total_power_inertial());
    }
    if (!(span > 0)) continue;
    m.vertical_force /= span;
    m.horizontal_force /= span;
    m.power_aero /= span;
    m.power_inertial /= span;
    if (m.power_aero != 0) m.efficiency = m.vertical_force / m.power_aero;
    out.push_back(m);
  }
  return out;
}

}  // namespace flexfly::cfd
