#include "flexfly/coupling/flight_cfd.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "flexfly/core/error.hpp"
#include "flexfly/core/log.hpp"
#include "flexfly/core/rotation.hpp"

namespace flexfly::coupling {

void CarriedKinematics::set(std::shared_ptr<const model::Kinematics> wingbeat, double wingbeat_start,
                            const detail::BaseState& base, double t_end) {
  k_ = std::move(wingbeat);
  t0_ = wingbeat_start;
  base_ = base;
  tend_ = t_end;
}

Pose CarriedKinematics::pose(double t) const {
  return detail::wing_pose(*k_, t - t0_, detail::advance(base_, t - tend_));
}
model::StrokeAngles CarriedKinematics::angles(double t) const { return k_->angles(t - t0_); }
double CarriedKinematics::period() const { return k_->period(); }
double CarriedKinematics::end_time() const { return k_->end_time(); }
std::string CarriedKinematics::kind() const { return "carried " + k_->kind(); }

model::BodyModel flight_body_model(const beam::HawkmothBodyParams& p) {
  model::BodyParams b;
  b.head = {"head", p.head_mass, p.head_length, 2 * p.head_radius};
  b.thorax = {"thorax", p.thorax_mass, p.thorax_length, 2 * p.thorax_radius};
  b.abdomen = {"abdomen", p.abdomen_mass, p.joint_length + p.abdomen_length, 2 * p.abdomen_radius};
  b.wing_mass = p.wing_mass;
  return model::make_body(b);
}

namespace {

// The axis nodes 0 .. abdomen_tip, their arc coordinates from the head's front (chords of the
// body as built) and their section frames as built.
struct AxisReference {
  std::vector<double> s;
  std::vector<Mat3> frame;
  double thorax_centre = 0;
};

AxisReference axis_reference(const beam::HawkmothBody& body) {
  const beam::HawkmothBodyParams& p = body.params;
  const std::vector<beam::Node>& nodes = body.model.nodes;
  const int pivot = body.model.elements[std::size_t(body.joint_elements[1])].j;  // first flexed node
  AxisReference a;
  double s = 0;
  for (int k = 0; k <= body.abdomen_tip; ++k) {
    if (k > 0) s += (nodes[std::size_t(k)].position - nodes[std::size_t(k - 1)].position).norm();
    a.s.push_back(s);
    a.frame.push_back(k >= pivot ? body.body_rotation * rot_y(p.abdominal_flexion) : body.body_rotation);
  }
  a.thorax_centre = p.head_length + 0.5 * p.thorax_length;
  return a;
}

}  // namespace

overset::Centreline beam_centreline(const beam::HawkmothBody& body, const std::vector<beam::NodeState>& nodes,
                                    double smoothing) {
  const AxisReference ref = axis_reference(body);
  const std::size_t n = ref.s.size();
  if (nodes.size() < n)
    throw InputError(fmt::format("beam centreline: {} nodes, the axis has {}", nodes.size(), n));
  std::vector<Vec3> x(n);
  std::vector<Mat3> G(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = nodes[k].x;
    G[k] = nodes[k].R * ref.frame[k];
  }
  // The axis point and the frame interpolated between the nodes (straight beyond the ends).
  auto at = [ref, x, G](double s) {
    overset::CentrelinePoint c;
    const std::size_t last = ref.s.size() - 1;
    if (s <= 0) {
      c.frame = G[0];
      c.position = x[0] + G[0] * Vec3(-s, 0, 0);
    } else if (s >= ref.s[last]) {
      c.frame = G[last];
      c.position = x[last] + G[last] * Vec3(ref.s[last] - s, 0, 0);
    } else {
      const std::size_t a = std::size_t(std::upper_bound(ref.s.begin(), ref.s.end(), s) - ref.s.begin()) - 1;
      const double tau = (s - ref.s[a]) / (ref.s[a + 1] - ref.s[a]);
      c.position = (1 - tau) * x[a] + tau * x[a + 1];
      c.frame = G[a] * exp_so3(tau * log_so3(G[a].transpose() * G[a + 1]));
    }
    return c;
  };
  const double thorax_centre = ref.thorax_centre;
  if (!(smoothing > 0)) return [at, thorax_centre](double xb) { return at(thorax_centre - xb); };
  // The frame averaged over the arc [s - L/2, s + L/2] (the mean of the rotations relative to
  // the frame at s, 21 points): a kink of the axis by theta turns the sections over L instead
  // of at a node, so that sections r from the axis stay apart where r theta < L.
  return [at, thorax_centre, smoothing](double xb) {
    const double s = thorax_centre - xb;
    overset::CentrelinePoint c = at(s);
    constexpr int samples = 21;
    Vec3 mean = Vec3::Zero();
    for (int k = 0; k < samples; ++k)
      mean += log_so3(c.frame.transpose() * at(s + smoothing * (double(k) / (samples - 1) - 0.5)).frame) / samples;
    c.frame = c.frame * exp_so3(mean);
    return c;
  };
}

FlightCfd::FlightCfd(const model::Planform& planform, double wing_mass, const FlightCfdSettings& settings,
                     std::vector<cfd::FlappingSample> earlier)
    : planform_(planform), wing_mass_(wing_mass), s_(settings), earlier_(std::move(earlier)) {
  if (!s_.cfd.restart.empty() && !s_.cfd.background)
    throw InputError("free flight: a CFD restart needs the background of the run it continues");
  for (auto& c : carried_) c = std::make_shared<CarriedKinematics>();
}

// The grids are built on the flight's start (the body as built, the first wingbeat's wings on
// the bases held there; the background's core around their sweep); a restart builds the same
// and then reads the flow and the grids of its checkpoint.
void FlightCfd::start(const FlightStep& step) {
  if (!step.start) throw InputError("free flight: the CFD needs the flight's start");
  const FlightStart& s0 = *step.start;
  body_ = step.body;
  for (std::size_t side = 0; side < 2; ++side)
    carried_[side]->set(s0.wings[side].kinematics, 0.0, s0.wings[side].base_end, 0.0);
  std::vector<cfd::FlappingWing> wings;
  for (int side = 0; side < 2; ++side) {
    cfd::FlappingWing w;
    w.name = side == 0 ? "left" : "right";
    w.kinematics = carried_[std::size_t(side)];
    w.mirrored = side == 0;
    w.mass = wing_mass_;
    wings.push_back(std::move(w));
  }
  std::optional<cfd::BodyGrid> grid;
  if (s_.body) {
    body_grid_.emplace(flight_body_model(body_->params), s_.body_grid);
    cfd::BodyGrid b;
    b.grid = body_grid_->generate(beam_centreline(*body_, s0.state.nodes, bend_smoothing()));
    b.frame = beam::body_frame(*body_, s0.state);
    b.origin = beam::centre_of_mass(body_->model, s0.state);
    grid = std::move(b);
  }
  cfd::FlappingCfdSettings cs = s_.cfd;
  cs.wingbeats = std::numeric_limits<double>::max();  // the flight decides when it ends
  cs.steps_per_wingbeat = std::max(8, int(std::lround(s0.wings[0].kinematics->period() / step.h)));
  cfd_ = std::make_unique<cfd::FlappingWingsCfd>(planform_, std::move(wings), std::move(grid), s_.rho, s_.nu, cs,
                                                 earlier_);
}

// The body grid on the body's axis at t(n+1).
void FlightCfd::place_body(const FlightStep& step) {
  if (!s_.body) return;
  beam::State s = *step.state;
  s.nodes = step.body_end;
  cfd_->set_body(body_grid_->generate(beam_centreline(*body_, step.body_end, bend_smoothing())).x,
                 beam::body_frame(*body_, s),
                 beam::centre_of_mass(body_->model, s));
}

double FlightCfd::bend_smoothing() const { return s_.bend_smoothing * body_grid_->profile().max_diameter(); }

// Every moving grid inside the background's uniform core at t.
void FlightCfd::check_core(double t) const {
  const overset::BackgroundSettings& bg = cfd_->background();
  auto inside = [&](const std::vector<Vec3>& x) {
    for (const Vec3& p : x)
      if ((p.array() < bg.core_lo.array()).any() || (p.array() > bg.core_hi.array()).any()) return false;
    return true;
  };
  bool ok = true;
  for (const cfd::PrescribedWingMotion& w : cfd_->wings()) ok = ok && inside(w.nodes(t));
  if (ok) return;
  throw SolverError(fmt::format(
      "free flight: at t = {:.6g} s a wing grid leaves the background's uniform core ({:.4g} .. {:.4g}, "
      "{:.4g} .. {:.4g}, {:.4g} .. {:.4g} m); enlarge cfd.background_margin",
      t, bg.core_lo.x(), bg.core_hi.x(), bg.core_lo.y(), bg.core_hi.y(), bg.core_lo.z(), bg.core_hi.z()));
}

FlightAeroLoads FlightCfd::loads(const FlightStep& step) {
  if (!cfd_) start(step);
  if (repeat_)
    cfd_->repeat_step(step_start_);
  else if (step.repeatable)
    step_start_ = cfd_->step_start();  // a copy of the flow: only when the coupling may go back
  repeat_ = false;
  const double t_n = cfd_->latest().t;
  if (std::abs(t_n - step.t) > 1e-9 * step.h)
    throw SolverError(fmt::format("free flight: the flow is at t = {} s, the body at {} s", t_n, step.t));
  for (std::size_t side = 0; side < 2; ++side)
    carried_[side]->set(step.wings[side].kinematics, step.wings[side].wingbeat_start, step.wings[side].base_end,
                        t_n + step.h);
  place_body(step);
  check_core(t_n + step.h);
  cfd_->set_time_step(step.h);
  cfd_->step();
  const cfd::FlappingSample& l = cfd_->latest();
  FlightAeroLoads out;
  for (std::size_t side = 0; side < 2; ++side) {
    out.wings[side].force = l.wings[side].force;
    out.wings[side].moment = l.wings[side].moment;
  }
  if (s_.body) spread_body_loads(step.body_end, out);
  return out;
}

void FlightCfd::spread_body_loads(const std::vector<beam::NodeState>& nodes, FlightAeroLoads& out) const {
  const std::size_t axis = std::size_t(body_->abdomen_tip) + 1;
  out.body_force.assign(nodes.size(), Vec3::Zero());
  out.body_moment.assign(nodes.size(), Vec3::Zero());
  const fluid::WallFaceForces f = cfd_->body_face_forces();
  for (std::size_t i = 0; i < f.force.size(); ++i) {
    std::size_t best = 0;
    double d2 = std::numeric_limits<double>::max();
    for (std::size_t k = 0; k < axis; ++k) {
      const double d = (nodes[k].x - f.centre[i]).squaredNorm();
      if (d < d2) d2 = d, best = k;
    }
    out.body_force[best] += f.force[i];
    out.body_moment[best] += (f.centre[i] - nodes[best].x).cross(f.force[i]);
  }
}

}  // namespace flexfly::coupling
