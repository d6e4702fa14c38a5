#include "flexfly/coupling/free_flight.hpp"

#include <fmt/format.h>
#include <numbers>

#include <cmath>
#include <memory>

#include "flexfly/beam/measures.hpp"
#include "flexfly/beam/wing_loads.hpp"
#include "flexfly/core/error.hpp"
#include "flexfly/core/log.hpp"
#include "flexfly/coupling/blended_kinematics.hpp"
#include "flexfly/coupling/free_flight_output.hpp"
#include "flexfly/model/fourier_outline.hpp"
#include "flexfly/model/planform_builders.hpp"
#include "flexfly/coupling/wingbeat.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::coupling {

beam::PdGains FreeFlightParams::default_gains() {
  // Derived from the linearised, wingbeat-sampled model (pitch_stability.hpp), not from runs:
  // the diagonal PD gains that minimise the spectral radius of the once-per-wingbeat closed
  // loop (Nelder-Mead from 30 random starts, `design_pd_gains` refines them, rounded to three
  // digits). Closed-loop spectral radius 0.78 per wingbeat (optimum 0.77; open loop 1.20: the
  // unstable pitch-surge oscillation); stable for all six gains scaled by 0.76 to 1.95. The
  // previous hand-searched set (0.1, 0.06, 2, 2, 300, 30) has 1.22: unstable.
  beam::PdGains g;
  g.kp(0, 2) = 0.119;    // positional offset per rad of pitch error
  g.kd(0, 2) = 0.0141;   // ... per rad/s of pitch-error rate
  g.kp(2, 0) = 1.84;     // stroke plane per m of X error
  g.kd(2, 0) = -0.0547;  // ... per m/s
  g.kp(3, 1) = 248.0;    // Hz per m of altitude error
  g.kd(3, 1) = 36.8;     // Hz per m/s
  return g;
}

beam::DynamicsOptions FreeFlightParams::dissipative_newmark() {
  beam::DynamicsOptions o;
  o.scheme = beam::Scheme::newmark;
  o.gamma = 0.55;
  o.beta = 0.25 * (o.gamma + 0.5) * (o.gamma + 0.5);
  return o;
}

model::Planform table41_planform(const std::string& data_dir) {
  const model::FourierOutline f =
      model::read_fourier_outline(data_dir + "/hawkmoth_wing.toml", "hawkmoth2");
  return model::make_fourier_planform(f, model::PlanformScale{0.0488, 0.0186}, 2048);
}

namespace {

using namespace detail;

// Sets the rigid-body velocity (CoM velocity v, angular velocity w) on every node.
void release_with_periodic_velocity(const beam::Model& m, beam::State& s, const Vec3& v,
                                    const Vec3& w) {
  const Vec3 c = beam::centre_of_mass(m, s);
  for (beam::NodeState& n : s.nodes) {
    n.v = v + w.cross(n.x - c);
    n.omega = w;
  }
}


const FreeFlightParams& checked(const FreeFlightParams& P) {
  if (!(P.kinematics_blend >= 0 && P.kinematics_blend <= 1))
    throw InputError(fmt::format("free flight: kinematics_blend must be in [0, 1] (found {})", P.kinematics_blend));
  if (P.coupling_iterations < 1 || !(P.coupling_tolerance > 0) || !(P.relaxation > 0 && P.relaxation <= 1))
    throw InputError(fmt::format("free flight: expected coupling_iterations >= 1, coupling_tolerance > 0, relaxation "
                                 "in (0, 1]; found {}, {}, {}",
                                 P.coupling_iterations, P.coupling_tolerance, P.relaxation));
  if (P.steps_per_wingbeat < 8 || P.wingbeats < 1 || P.tethered_wingbeats < 0 ||
      P.tethered_wingbeats > P.wingbeats || !(P.wing_mass > 0))
    throw InputError(fmt::format(
        "free flight: expected steps_per_wingbeat >= 8, wingbeats >= 1, 0 <= tethered_wingbeats "
        "<= wingbeats, wing_mass > 0; found {}, {}, {}, {}", P.steps_per_wingbeat, P.wingbeats,
        P.tethered_wingbeats, P.wing_mass));
  return P;
}

// The loads before the first step: gravity alone, so that a body free from the start is
// predicted to fall.
beam::Loads start_loads(std::size_t nodes, const Vec3& gravity) {
  beam::Loads l = beam::Loads::none(nodes);
  l.gravity = gravity;
  return l;
}

FreeFlightResult initial_result(const FlightSetup& S) {
  FreeFlightResult res;
  res.body_length = S.body_length;
  res.weight = S.weight;
  res.com0 = beam::centre_of_mass(S.body.model, S.s);
  res.thoracic0 = beam::thoracic_angle(S.body, S.s);
  return res;
}

// The tethered trim, then (FreeFlightParams::free_trim) the free trim's offsets.
BeatKinematics trimmed_baseline(const FreeFlightParams& P, const FlightSetup& S, const model::Planform& planform) {
  BeatKinematics baseline = baseline_kinematics(P, S);
  if (P.free_trim) {
    const Eigen::Vector4d o = free_trim_offsets(P, planform);
    baseline.positional_offset += o(0);
    baseline.feathering_offset += o(1);
    baseline.stroke_plane += o(2);
    baseline.frequency += o(3);
  }
  log::info("free flight: baseline f = {:.3f} Hz, stroke plane {:.2f} deg, positional offset "
            "{:.2f} deg", baseline.frequency, baseline.stroke_plane / kDeg,
            baseline.positional_offset / kDeg);
  return baseline;
}

// The first wingbeat: the baseline with the first open-loop change.
BeatKinematics first_wingbeat(const FreeFlightParams& P, const BeatKinematics& baseline) {
  if (P.open_loop_changes.empty()) return baseline;
  const Eigen::Vector4d& o = P.open_loop_changes[0];
  return BeatKinematics{baseline.frequency + o(3), baseline.stroke_plane + o(2), baseline.positional_offset + o(0),
                        baseline.feathering_offset + o(1)};
}

}  // namespace

FreeFlight::FreeFlight(const FreeFlightParams& P, const model::Planform& planform,
                       std::unique_ptr<FlightAerodynamics> aerodynamics)
    : P_(checked(P)),
      S_(make_setup(P_, planform)),
      dyn_(S_.body.model, P_.dynamics),
      res_(initial_result(S_)),
      baseline_(trimmed_baseline(P_, S_, planform)),
      current_(first_wingbeat(P_, baseline_)),
      pd_(P_.gains,
          beam::PdTarget{res_.com0.x() + P_.target_dx, res_.com0.z() + P_.target_dz,
                         std::isnan(P_.target_pitch) ? res_.thoracic0 : P_.target_pitch},
          P_.limits),
      previous_(start_loads(S_.body.model.nodes.size(), P_.gravity)),
      aero_(aerodynamics ? std::move(aerodynamics) : std::make_unique<QuasiSteadyFlight>(planform, P_.aero)) {
  start_.state = S_.s;
  for (int side = 0; side < 2; ++side) {
    WingOnBody& w = start_.wings[std::size_t(side)];
    w.kinematics = model::make_kinematics(
        flapping(P_.kinematics, current_, side == 0 ? model::WingSide::left : model::WingSide::right));
    w.base_end = held_base(S_.s.nodes[std::size_t(S_.body.wing_base[side])]);
    w.pose = wing_pose(*w.kinematics, 0, w.base_end);
  }
}

// One step of the coupling (Fig. 4.6): staggered, or strongly coupled by sub-iterations.
void FreeFlight::step() {
  if (i_ == 0 || wingbeat_ended()) begin_wingbeat();
  ++i_;
  const double t_local = i_ * h_;
  const beam::RigidMotion rm = beam::rigid_motion(S_.body.model, S_.s, previous_);
  const FlightStep st = predicted_step(t_local, rm);       // (1) predicted body, (2) wings placed
  AeroShare share;
  beam::Loads loads = loads_of(st, aero_->loads(st), share);  // (3) loads
  iterations_ = 1;
  residual_ = 0;
  if (tethered_ || P_.coupling_iterations <= 1)
    advance_body(loads);  // (4) the body's step
  else
    loads = coupled_body_step(t_local, std::move(loads), share);
  previous_ = loads;
  record_step(share);
  if (wingbeat_ended()) end_wingbeat();
}

// The body predicted at t(n+1) (Piperno & Farhat): the wing bases by the body's rigid motion, each
// node by its own position and velocity with the rigid motion's acceleration (which keeps the
// stiff elements' local modes out); held while tethered. The wings on it.
FlightStep FreeFlight::predicted_step(double t_local, const beam::RigidMotion& rm) {
  const beam::State& s = S_.s;
  log::debug("free flight step {}: t {:.5f} s, pitch {:.2f} deg, omega ({:.2f}, {:.2f}, {:.2f}) rad/s, alpha_y {:.1f}",
             s.step + 1, s.time + h_, beam::thoracic_angle(S_.body, s) / kDeg, rm.omega.x(),
             rm.omega.y(), rm.omega.z(), rm.alpha.y());
  std::array<BaseState, 2> bases;
  for (int side = 0; side < 2; ++side) {
    const beam::NodeState& node = s.nodes[std::size_t(S_.body.wing_base[side])];
    bases[std::size_t(side)] = tethered_ ? held_base(node) : advance(base_start(node, rm), h_);
  }
  std::vector<beam::NodeState> body = s.nodes;
  if (!tethered_)
    for (beam::NodeState& n : body) {
      n.x = n.x + h_ * n.v + 0.5 * h_ * h_ * rm.point_acceleration(n.x);
      n.R = exp_so3(h_ * n.omega + 0.5 * h_ * h_ * rm.alpha) * n.R;
    }
  return placed_step(t_local, bases, std::move(body));
}

// The wings placed on bases at t(n+1), the body's nodes there.
FlightStep FreeFlight::placed_step(double t_local, const std::array<BaseState, 2>& bases,
                                   std::vector<beam::NodeState> body) {
  FlightStep st;
  st.t = S_.s.time;
  st.h = h_;
  st.tethered = tethered_;
  st.repeatable = !tethered_ && P_.coupling_iterations > 1;
  st.body = &S_.body;
  st.state = &S_.s;
  st.body_end = std::move(body);
  st.start = &start_;
  for (std::size_t side = 0; side < 2; ++side) {
    WingOnBody& w = st.wings[side];
    w.kinematics = kin_[side];
    w.wingbeat_start = rec_.t0;
    w.base_end = bases[side];
    w.pose = wing_pose(*kin_[side], t_local, bases[side]);
    poses_[side] = w.pose;
  }
  return st;
}

// The loads on the beam's nodes: the wings' aerodynamic loads and inertial reactions on the
// wing-base nodes, the body's own aerodynamic loads on its nodes, gravity; `share` gets the
// aerodynamic part (about the CoM) and the body's own pitching moment.
beam::Loads FreeFlight::loads_of(const FlightStep& st, const FlightAeroLoads& aero, AeroShare& share) const {
  beam::Loads loads = beam::Loads::none(S_.body.model.nodes.size());
  loads.gravity = P_.gravity;
  const Vec3 c = beam::centre_of_mass(S_.body.model, S_.s);
  std::array<beam::WingBaseLoad, 2> wl;
  share = AeroShare{};
  for (std::size_t side = 0; side < 2; ++side) {
    const BaseState& b = st.wings[side].base_end;
    const beam::WingBaseLoad& a = aero.wings[side];
    const beam::WingBaseLoad inertial = wing_inertial_load(st.wings[side].pose, b, S_.wi, P_.gravity);
    const Mat3 JL = b.R * S_.lumped[side] * b.R.transpose();
    wl[side].force = a.force + inertial.force;
    wl[side].moment = a.moment + inertial.moment + JL * b.alpha + b.omega.cross(JL * b.omega);
    share.force += a.force;
    share.moment += (b.x - c).cross(a.force) + a.moment;
  }
  beam::add_wing_loads(loads, S_.body, wl);
  for (std::size_t k = 0; k < aero.body_force.size(); ++k) {
    loads.force[k] += aero.body_force[k];
    loads.moment[k] += aero.body_moment[k];
    share.force += aero.body_force[k];
    share.body_moment += (st.body_end[k].x - c).cross(aero.body_force[k]) + aero.body_moment[k];
  }
  share.moment += share.body_moment;
  return loads;
}

namespace {

Eigen::VectorXd flatten(const beam::Loads& l) {
  Eigen::VectorXd v(std::ptrdiff_t(6 * l.force.size()));
  for (std::size_t k = 0; k < l.force.size(); ++k) {
    v.segment<3>(std::ptrdiff_t(6 * k)) = l.force[k];
    v.segment<3>(std::ptrdiff_t(6 * k + 3)) = l.moment[k];
  }
  return v;
}

void add(beam::Loads& l, const Eigen::VectorXd& v, double w) {
  for (std::size_t k = 0; k < l.force.size(); ++k) {
    l.force[k] += w * v.segment<3>(std::ptrdiff_t(6 * k));
    l.moment[k] += w * v.segment<3>(std::ptrdiff_t(6 * k + 3));
  }
}

}  // namespace

// Strong coupling (Kuettler & Wall 2008): the body's step under the loads, the wings and the
// body placed where that step put them, the aerodynamics of the same step again (repeat_step),
// the loads there; until the loads change by less than the tolerance, each new guess the
// Aitken-relaxed one. Returns the loads of the accepted body step.
beam::Loads FreeFlight::coupled_body_step(double t_local, beam::Loads loads, AeroShare& share) {
  // The release's accelerations are the rigid ones of each iterate's loads.
  const beam::State before = S_.s;
  const bool was_released = released_;
  Eigen::VectorXd r_last;
  double omega = P_.relaxation;
  for (int k = 1;; ++k) {
    S_.s = before;
    released_ = was_released;
    release_once(loads);
    const beam::State s0 = S_.s;
    dyn_.step(S_.s, h_, loads);
    const beam::RigidMotion rm = beam::rigid_motion(S_.body.model, S_.s, loads);
    std::array<BaseState, 2> bases;
    for (int side = 0; side < 2; ++side) {
      const beam::NodeState& n = S_.s.nodes[std::size_t(S_.body.wing_base[side])];
      bases[std::size_t(side)] = BaseState{n.x, rm.point_velocity(n.x), rm.point_acceleration(n.x), n.R, rm.omega,
                                           rm.alpha};
    }
    const beam::State s1 = S_.s;
    S_.s = s0;  // the aerodynamics of the step from t(n)
    const FlightStep st = placed_step(t_local, bases, s1.nodes);
    aero_->repeat_step();
    AeroShare fresh_share;
    const beam::Loads fresh = loads_of(st, aero_->loads(st), fresh_share);
    S_.s = s1;
    const Eigen::VectorXd f = flatten(fresh), r = f - flatten(loads);
    residual_ = r.norm() / std::max(f.norm(), 1e-300);
    iterations_ = k + 1;
    share = fresh_share;
    if (residual_ <= P_.coupling_tolerance) return loads;
    if (k + 1 >= P_.coupling_iterations)
      throw SolverError(fmt::format("free flight step {} (t = {:.6g} s): the strong coupling did not converge in {} "
                                    "aerodynamic evaluations (load residual {:.3e} > {:.1e})",
                                    s0.step + 1, s0.time + h_, k + 1, residual_, P_.coupling_tolerance));
    if (k > 1) {
      const Eigen::VectorXd dr = r - r_last;
      if (const double dd = dr.squaredNorm(); dd > 0) omega = -omega * r_last.dot(dr) / dd;
    }
    add(loads, r, omega);
    r_last = r;
  }
}

void FreeFlight::advance_body(const beam::Loads& loads) {
  beam::State& s = S_.s;
  if (tethered_) {
    // The rigid body's acceleration under this step's loads, integrated twice over the
    // tethered wingbeat (for the periodic release velocity).
    const beam::RigidMotion held = beam::rigid_motion(S_.body.model, s, loads);
    rate_v_ += held.com_acceleration * h_;
    rate_w_ += held.alpha * h_;
    mean_v_ += rate_v_ * h_;
    mean_w_ += rate_w_ * h_;
    held_time_ += h_;
    s.time += h_;
    ++s.step;
    return;
  }
  release_once(loads);
  dyn_.step(s, h_, loads);
}

// The first free step: the periodic release velocity (FreeFlightParams::periodic_release) and
// the rigid accelerations of the step's loads.
void FreeFlight::release_once(const beam::Loads& loads) {
  if (released_) return;
  if (P_.periodic_release && held_time_ > 0)
    release_with_periodic_velocity(S_.body.model, S_.s, -mean_v_ / held_time_, -mean_w_ / held_time_);
  dyn_.initialize_rigid(S_.s, loads);
  released_ = true;
}

// The wingbeat's kinematics; with kinematics_blend, the first part of a wingbeat whose
// kinematics changed blends from the last wingbeat's.
void FreeFlight::make_wingbeat_kinematics() {
  for (int side = 0; side < 2; ++side) {
    const model::WingSide w = side == 0 ? model::WingSide::left : model::WingSide::right;
    std::shared_ptr<const model::Kinematics> k = model::make_kinematics(flapping(P_.kinematics, current_, w));
    const bool changed = beat_ > 0 && (last_.frequency != current_.frequency || last_.stroke_plane != current_.stroke_plane ||
                                       last_.positional_offset != current_.positional_offset ||
                                       last_.feathering_offset != current_.feathering_offset);
    if (P_.kinematics_blend > 0 && changed)
      k = std::make_shared<BlendedKinematics>(model::make_kinematics(flapping(P_.kinematics, last_, w)), k,
                                              P_.kinematics_blend / current_.frequency);
    kin_[std::size_t(side)] = std::move(k);
  }
}

void FreeFlight::begin_wingbeat() {
  i_ = 0;
  tethered_ = beat_ < P_.tethered_wingbeats;
  h_ = 1 / current_.frequency / P_.steps_per_wingbeat;
  make_wingbeat_kinematics();
  avg_.reset();
  rec_ = WingbeatRecord{};
  rec_.index = beat_;
  rec_.tethered = tethered_;
  rec_.t0 = S_.s.time;
  rec_.frequency = current_.frequency;
  rec_.stroke_plane = current_.stroke_plane;
  rec_.positional_offset = current_.positional_offset;
  rec_.feathering_offset = current_.feathering_offset;
  avg_.add(beam::FlightSample{S_.s.time, beam::centre_of_mass(S_.body.model, S_.s), beam::thoracic_angle(S_.body, S_.s)});
  abdominal_sum_ = 0;
}

void FreeFlight::record_step(const AeroShare& share) {
  const int n = P_.steps_per_wingbeat;
  StepRecord sr;
  sr.t = S_.s.time;
  sr.com = beam::centre_of_mass(S_.body.model, S_.s);
  sr.com_velocity = beam::centre_of_mass_velocity(S_.body.model, S_.s);
  sr.thoracic_angle = beam::thoracic_angle(S_.body, S_.s);
  sr.abdominal_angle = beam::abdominal_angle(S_.body, S_.s);
  sr.aero_force = share.force;
  sr.aero_moment = share.moment;
  sr.body_aero_moment = share.body_moment;
  sr.coupling_iterations = iterations_;
  sr.coupling_residual = residual_;
  res_.steps.push_back(sr);
  avg_.add(beam::FlightSample{sr.t, sr.com, sr.thoracic_angle});
  rec_.mean_aero_force += share.force / n;
  rec_.mean_aero_moment += share.moment / n;
  rec_.mean_body_aero_moment += share.body_moment / n;
  abdominal_sum_ += sr.abdominal_angle / n;
}

// The wingbeat's record, then the controller (once per free wingbeat, on that wingbeat's
// averages, Eq. 4.5) and the open-loop changes set the next wingbeat's kinematics.
void FreeFlight::end_wingbeat() {
  const beam::PeriodAverage a = avg_.average();
  rec_.t1 = S_.s.time;
  rec_.mean_com = a.com;
  rec_.mean_thoracic_angle = a.pitch;
  rec_.mean_abdominal_angle = abdominal_sum_;
  res_.beats.push_back(rec_);
  beam::KinematicsChange d;
  if (P_.controller && !tethered_) d = pd_.update(a);
  ++beat_;
  last_ = current_;
  const std::size_t next = static_cast<std::size_t>(beat_);
  const Eigen::Vector4d o = next < P_.open_loop_changes.size() ? P_.open_loop_changes[next] : Eigen::Vector4d::Zero();
  current_ = BeatKinematics{baseline_.frequency + d.frequency + o(3), baseline_.stroke_plane + d.stroke_plane_angle + o(2),
                            baseline_.positional_offset + d.positional_angle + o(0),
                            baseline_.feathering_offset + d.feathering_angle + o(1)};
  log::debug("wingbeat {}: mean pitch {:.2f} deg, CoM ({:.4f}, {:.4f}) m, next f {:.3f} Hz", beat_ - 1,
             a.pitch / kDeg, a.com.x(), a.com.z(), current_.frequency);
}

FreeFlight::Snapshot FreeFlight::snapshot() const {
  Snapshot s;
  s.state = S_.s;
  s.result = res_;
  s.baseline = baseline_;
  s.current = current_;
  s.last = last_;
  s.pd_integral = pd_.integral();
  s.beat = beat_;
  s.step_in_wingbeat = i_;
  s.tethered = tethered_;
  s.released = released_;
  s.h = h_;
  s.abdominal_sum = abdominal_sum_;
  s.held_time = held_time_;
  s.averager = avg_.samples();
  s.record = rec_;
  s.poses = poses_;
  s.previous = previous_;
  s.rate_v = rate_v_;
  s.rate_w = rate_w_;
  s.mean_v = mean_v_;
  s.mean_w = mean_w_;
  return s;
}

void FreeFlight::restore(const Snapshot& s) {
  const std::size_t n = S_.body.model.nodes.size();
  if (s.state.nodes.size() != n || s.previous.force.size() != n)
    throw InputError(fmt::format("free flight: the checkpoint's body has {} nodes, this case's {}",
                                 s.state.nodes.size(), n));
  S_.s = s.state;
  res_ = s.result;
  baseline_ = s.baseline;
  current_ = s.current;
  last_ = s.last;
  pd_.set_integral(s.pd_integral);
  beat_ = s.beat;
  i_ = s.step_in_wingbeat;
  tethered_ = s.tethered;
  released_ = s.released;
  h_ = s.h;
  abdominal_sum_ = s.abdominal_sum;
  held_time_ = s.held_time;
  avg_.reset();
  for (const beam::FlightSample& f : s.averager) avg_.add(f);
  rec_ = s.record;
  poses_ = s.poses;
  previous_ = s.previous;
  rate_v_ = s.rate_v;
  rate_w_ = s.rate_w;
  mean_v_ = s.mean_v;
  mean_w_ = s.mean_w;
  make_wingbeat_kinematics();
}

FreeFlightResult run_free_flight(const FreeFlightParams& params, const model::Planform& planform,
                                 const std::string& output_dir, std::unique_ptr<FlightAerodynamics> aerodynamics) {
  FreeFlight sim(params, planform, std::move(aerodynamics));
  run_simulation(sim, output_dir.empty() ? Observers<FreeFlight>{} : free_flight_observers(output_dir, planform));
  return sim.result();
}

}  // namespace flexfly::coupling
