#pragma once
// The free flight of the hawkmoth body under the PD controller as one simulation: its parameters
// are free_flight_params.hpp's, the wings on the body wingbeat.hpp's.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "flexfly/beam/dynamics.hpp"
#include "flexfly/beam/pd_controller.hpp"
#include "flexfly/coupling/flight_aerodynamics.hpp"
#include "flexfly/coupling/free_flight_params.hpp"
#include "flexfly/coupling/wingbeat.hpp"
#include "flexfly/model/kinematics.hpp"
#include "flexfly/model/planform.hpp"

namespace flexfly::coupling {

struct StepRecord {
  double t = 0;
  Vec3 com = Vec3::Zero();
  Vec3 com_velocity = Vec3::Zero();
  double thoracic_angle = 0, abdominal_angle = 0;  // rad
  Vec3 aero_force = Vec3::Zero();                  // wings and body, N
  Vec3 aero_moment = Vec3::Zero();                 // wings and body, about the CoM, N m
  Vec3 body_aero_moment = Vec3::Zero();            // the body's own share of it
  int coupling_iterations = 1;                     // aerodynamic evaluations (1: staggered)
  double coupling_residual = 0;                    // the strong coupling's last load residual
};

struct WingbeatRecord {
  int index = 0;
  bool tethered = false;
  double t0 = 0, t1 = 0;
  double frequency = 0, stroke_plane = 0, positional_offset = 0, feathering_offset = 0;
  Vec3 mean_aero_force = Vec3::Zero();   // N
  Vec3 mean_aero_moment = Vec3::Zero();       // wings and body, about the CoM, N m
  Vec3 mean_body_aero_moment = Vec3::Zero();  // the body's own share of it
  Vec3 mean_com = Vec3::Zero();
  double mean_thoracic_angle = 0, mean_abdominal_angle = 0;
};

struct FreeFlightResult {
  std::vector<StepRecord> steps;
  std::vector<WingbeatRecord> beats;
  double body_length = 0;
  double weight = 0;  // N
  Vec3 com0 = Vec3::Zero();
  double thoracic0 = 0;
};

// The free flight as one simulation (core/simulation.hpp). Construction builds the body and the
// wings and trims the baseline kinematics (the free trim runs open-loop FreeFlights that write
// nothing); step() is one time step of the staggered coupling above; at the end of a wingbeat it
// closes the wingbeat's record and lets the controller set the next one. Output is observers'
// (free_flight_output.hpp).
class FreeFlight {
public:
  // `planform`: the wing (wing frame, R and c_m already scaled); `aerodynamics`: the loads of
  // the air (flight_aerodynamics.hpp; null: the quasi-steady model of params.aero). Throws
  // InputError for bad parameters and SolverError (naming step and time) when a solver fails.
  FreeFlight(const FreeFlightParams& params, const model::Planform& planform,
             std::unique_ptr<FlightAerodynamics> aerodynamics = nullptr);
  FreeFlight(const FreeFlight&) = delete;
  FreeFlight& operator=(const FreeFlight&) = delete;

  bool finished() const { return beat_ >= P_.wingbeats; }
  void step();

  // Everything a step changes: a checkpoint (flight_checkpoint.hpp) keeps it, and a run that
  // restores it continues as the straight run would, bit for bit.
  struct Snapshot {
    beam::State state;
    FreeFlightResult result;
    detail::BeatKinematics baseline{}, current{}, last{};
    Eigen::Vector3d pd_integral = Eigen::Vector3d::Zero();
    int beat = 0, step_in_wingbeat = 0;
    bool tethered = false, released = false;
    double h = 0, abdominal_sum = 0, held_time = 0;
    std::vector<beam::FlightSample> averager;
    WingbeatRecord record;
    std::array<Pose, 2> poses;
    beam::Loads previous;
    Vec3 rate_v = Vec3::Zero(), rate_w = Vec3::Zero(), mean_v = Vec3::Zero(), mean_w = Vec3::Zero();
  };
  Snapshot snapshot() const;
  // Throws InputError when the snapshot's body has another node count.
  void restore(const Snapshot& s);

  const FreeFlightParams& params() const { return P_; }
  const beam::HawkmothBody& body() const { return S_.body; }
  const beam::State& state() const { return S_.s; }
  const FreeFlightResult& result() const { return res_; }
  const StepRecord& latest() const { return res_.steps.back(); }
  const std::array<Pose, 2>& wing_poses() const { return poses_; }  // left, right, at the last step
  int step_in_wingbeat() const { return i_; }                      // 1 .. steps_per_wingbeat
  const FlightAerodynamics& aerodynamics() const { return *aero_; }
  double baseline_frequency() const { return baseline_.frequency; }  // Hz, after the trim
  // The loads of the last step on the beam's nodes (aerodynamic, the wings' inertial reactions,
  // gravity): what the body's step integrated.
  const beam::Loads& applied_loads() const { return previous_; }
  bool wingbeat_ended() const { return i_ == P_.steps_per_wingbeat; }
  bool tethered() const { return tethered_; }  // the wingbeat of the last step

private:
  void begin_wingbeat();
  void make_wingbeat_kinematics();
  struct AeroShare {
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero(), body_moment = Vec3::Zero();
  };
  FlightStep predicted_step(double t_local, const beam::RigidMotion& rm);
  FlightStep placed_step(double t_local, const std::array<detail::BaseState, 2>& bases,
                         std::vector<beam::NodeState> body);
  beam::Loads loads_of(const FlightStep& st, const FlightAeroLoads& aero, AeroShare& share) const;
  beam::Loads coupled_body_step(double t_local, beam::Loads loads, AeroShare& share);
  void advance_body(const beam::Loads& loads);
  void release_once(const beam::Loads& loads);
  void record_step(const AeroShare& share);
  void end_wingbeat();

  FreeFlightParams P_;
  detail::FlightSetup S_;
  beam::Dynamics dyn_;
  FreeFlightResult res_;
  detail::BeatKinematics baseline_, current_;
  detail::BeatKinematics last_{};  // the wingbeat before the current one
  beam::PdController pd_;
  // The wingbeat in progress.
  int beat_ = 0, i_ = 0;
  bool tethered_ = false;
  double h_ = 0;
  std::array<std::shared_ptr<const model::Kinematics>, 2> kin_;
  beam::PeriodAverager avg_;
  WingbeatRecord rec_;
  double abdominal_sum_ = 0;
  std::array<Pose, 2> poses_;
  beam::Loads previous_;
  std::unique_ptr<FlightAerodynamics> aero_;
  FlightStart start_;
  int iterations_ = 1;    // aerodynamic evaluations of the last step
  double residual_ = 0;   // its strong coupling's last load residual
  // The release after the tethered wingbeats (FreeFlightParams::periodic_release).
  bool released_ = false;
  Vec3 rate_v_ = Vec3::Zero(), rate_w_ = Vec3::Zero(), mean_v_ = Vec3::Zero(), mean_w_ = Vec3::Zero();
  double held_time_ = 0;
};

// Runs the case to its end; with `output_dir`, the observers of free_flight_output.hpp write
// there. Throws as FreeFlight does.
FreeFlightResult run_free_flight(const FreeFlightParams& params, const model::Planform& planform,
                                 const std::string& output_dir = "",
                                 std::unique_ptr<FlightAerodynamics> aerodynamics = nullptr);

// The Table 4.1 hawkmoth wing: data/hawkmoth_wing.toml section "hawkmoth2" scaled to
// R = 48.8 mm, c_m = 18.6 mm.
model::Planform table41_planform(const std::string& data_dir = "data");

}  // namespace flexfly::coupling
