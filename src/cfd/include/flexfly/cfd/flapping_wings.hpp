#pragma once
// Flapping wings computed by the fluid solver on overset grids (thesis ch. 3 and 4): one wing or
// two, each an O-H wing grid (overset/wing_grid) carried by its prescribed kinematics (model/
// kinematics: Fourier or harmonic, tabulated, FLUSI-imported, or the rigid part of a morphing
// wing), a morphing wing's grid deformed with its surface by the wall-driven deformation of the
// flexible wing (overset/deforming_grid), an optional fixed body grid, all in a fixed Cartesian
// background whose uniform core holds the region the wings sweep in a wingbeat. The wings move
// relative to the background, so the overset assembly is redone after every step. One shape
// with every simulation (core/simulation.hpp): FlappingWingsCfd::step() computes, observers
// write (flapping_output.hpp).
//
// Each wing's grid, its motion and its wall velocity are PrescribedWingMotion's (wing_motion.hpp).
#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flexfly/cfd/flow_solver_settings.hpp"
#include "flexfly/cfd/overset_flow.hpp"
#include "flexfly/cfd/wing_motion.hpp"
#include "flexfly/core/scales.hpp"
#include "flexfly/fluid/block.hpp"
#include "flexfly/fluid/forces.hpp"
#include "flexfly/model/kinematics.hpp"
#include "flexfly/model/planform.hpp"
#include "flexfly/overset/background_grid.hpp"
#include "flexfly/overset/block.hpp"
#include "flexfly/overset/deforming_grid.hpp"
#include "flexfly/overset/stencil.hpp"
#include "flexfly/overset/wing_grid.hpp"

namespace flexfly::cfd {

// The body: its grid (global coordinates, metres; wall jmin, periodic i), the body frame (body
// axes in global components, columns x_b, y_b, z_b) and the point the body's moment is taken
// about. Held fixed, or moved and bent by FlappingWingsCfd::set_body (a free flight).
struct BodyGrid {
  overset::Block grid;
  Mat3 frame = Mat3::Identity();
  Vec3 origin = Vec3::Zero();
};

// Grid sizes in units of c_m unless noted.
struct FlappingGrid {
  overset::WingGridSettings wing;
  double background_spacing = 0.15;  // uniform core spacing
  double background_ratio = 1.3;     // growth of the spacing outside the core
  double background_margin = 0.3;    // core margin around the region the wings sweep
  double far_field = 10;             // far-field faces at least this many R beyond the core
  double core_depth = 0;             // the core reaches this many R further down (the wake's way)
};

struct FlappingCfdSettings : FlowSolverSettings {
  FlappingGrid grid;
  int steps_per_wingbeat = 200;    // physical time step T / steps_per_wingbeat, >= 8
  double wingbeats = 3;            // the run ends at t = wingbeats T, > 0
  fluid::BcType far_field = fluid::BcType::farfield;  // the background's outer faces
  overset::DeformationSettings deformation;           // a morphing wing's grid
  // Given: the background (a restarted free flight keeps the one its run was built on); none:
  // flapping_background of the wings and the body at the start.
  std::optional<overset::BackgroundSettings> background;
};

// The loads on one wing (SI, global components): force, moment about its base, the power it
// gives the air P = -sum(dF . u_wall), and the rate of change of its own kinetic energy (the
// inertial power; zero for a wing without mass).
struct WingLoads {
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
  double power_aero = 0;
  double power_inertial = 0;
};

struct FlappingSample {
  double t = 0;                   // s
  double phase = 0;               // t / T
  std::vector<WingLoads> wings;   // in the order of the wings
  Vec3 body_force = Vec3::Zero(), body_moment = Vec3::Zero();  // about the body's origin
  int subiterations = 0;          // 0 for the sample of the initial (or restart) state
  double residual = 0;
  double min_volume_ratio = 1;    // smallest deformed / reference cell volume of the morphing grids
  Vec3 total_force() const;       // wings and body
  double total_power_aero() const;
  double total_power_inertial() const;
};

// Grid levels "coarse", "medium", "fine" (the revolving wing's sequence); InputError otherwise.
FlappingGrid flapping_grid_level(const std::string& name);
// The small grids of the quick flapping checks and the coupled-run tests (wing grid 24 x 10 x 8
// cells, background spacing 0.6 c_m, far field 1.5 R): they test the coupling, not the flow.
FlappingGrid flapping_check_grid();

// Peak-to-peak positional angle Phi of one wingbeat (rad) and the reference velocity of the
// fluid solver U_ref = 2 Phi R f, the mean wingtip speed (design notes 3).
double stroke_amplitude(const model::Kinematics& k);
Scales flapping_scales(const model::Planform& wing, const model::Kinematics& k, double rho, double nu);

// The fixed background of the wings (and the body): its uniform core holds every position of
// the wings over a wingbeat (every T/36, the deformation included) and the body, grown by the
// margin, `core_depth` R further down. `c`: c_m, `R`: wing length (m).
overset::BackgroundSettings flapping_background(const std::vector<PrescribedWingMotion>& wings,
                                                const std::optional<BodyGrid>& body, const FlappingGrid& grid,
                                                double c, double R);

class FlappingWingsCfd {
public:
  // `earlier`: samples of the run a restart continues (kept in history() before the
  // checkpoint's time, so that wingbeat means can span the restart).
  FlappingWingsCfd(const model::Planform& planform, std::vector<FlappingWing> wings, std::optional<BodyGrid> body,
                   double rho, double nu, const FlappingCfdSettings& settings,
                   const std::vector<FlappingSample>& earlier = {});
  FlappingWingsCfd(const FlappingWingsCfd&) = delete;  // the grid motion refers to this object
  FlappingWingsCfd& operator=(const FlappingWingsCfd&) = delete;

  bool finished() const;
  // One physical step: the wings' grids moved (and deformed) to t(n+1) with their wall
  // velocities, the assembly redone, the fluid's dual-time sub-iterations, the loads sampled.
  void step();

  // A free flight moves the grids from outside between steps: the wings through their
  // kinematics (a wing carried by a moving body), the body with set_body(): its grid's nodes
  // (global, metres, the layout of BodyGrid::grid), frame and origin at the end of the next
  // step. Its wall then moves with its grid (no-slip at the grid's BDF velocity). Throws
  // InputError without a body or for a wrong node count.
  void set_body(std::vector<Vec3> nodes, const Mat3& frame, const Vec3& origin);
  // The physical time step of the steps to come (s): BDF2 on a variable step, the ratio to the
  // last step below 2.414. The wingbeat period of a controlled flight changes per wingbeat.
  void set_time_step(double seconds);
  // The fluid's force on each wall face of the body (N, global) with the face centres (m):
  // the face loads that wall_loads sums, for a load transfer to the body's structure.
  fluid::WallFaceForces body_face_forces() const;
  // The background's uniform core (m, global): where the wings may move at the core's spacing.
  const overset::BackgroundSettings& background() const { return background_; }

  // Where a step starts, for a coupling that repeats it with the grids placed anew (strong
  // coupling); repeat_step() returns there (fluid state, grids, history), so that step() can be
  // taken again.
  using StepStart = cfd::StepStart;
  StepStart step_start() const { return {solver().snapshot(), history_.size(), steps_}; }
  void repeat_step(const StepStart& start);

  const std::vector<FlappingSample>& history() const { return history_; }
  const FlappingSample& latest() const { return history_.back(); }
  const std::vector<PrescribedWingMotion>& wings() const { return wings_; }
  const std::optional<BodyGrid>& body() const { return body_; }
  int wing_block(int w) const { return wing_blocks_.at(std::size_t(w)); }
  int body_block() const { return body_block_; }  // -1 without a body
  Mat3 body_frame() const { return body_ ? body_->frame : Mat3::Identity(); }
  int background_block() const { return background_block_; }
  double period() const { return period_; }       // s
  double time_step() const { return solver().settings().dt * scales_.time(); }  // s, of the next step
  const fluid::FluidSolver& solver() const { return flow_.solver(); }
  const OversetFlow& flow() const { return flow_; }
  const Scales& scales() const { return scales_; }
  const FlappingCfdSettings& settings() const { return s_; }
  double wing_length() const { return R_; }  // m
  int steps() const { return steps_; }        // taken by this run (a restart counts from 0)
  double step_seconds() const { return step_seconds_; }
  double wall_seconds() const;

private:
  void build_grids();
  void move_block(double t_solver, int block, std::vector<Vec3>& current);
  void set_face_velocities(double t);
  void restart(const std::vector<FlappingSample>& earlier);
  FlappingSample sample(int subiterations, double residual) const;

  std::chrono::steady_clock::time_point start_;
  std::vector<PrescribedWingMotion> wings_;
  std::optional<BodyGrid> body_;
  std::vector<Vec3> body_nodes_;  // set_body's nodes (solver units); empty: the body stays
  FlappingCfdSettings s_;
  overset::BackgroundSettings background_;
  Scales scales_;
  double rho_ = 0, R_ = 0, period_ = 0;
  OversetFlow flow_;
  std::vector<int> wing_blocks_;
  int body_block_ = -1, background_block_ = 0;
  double min_volume_ratio_ = 1;
  std::vector<FlappingSample> history_;
  int steps_ = 0;
  double step_seconds_ = 0;
};

// Means over each complete wingbeat in the history (trapezoidal in time): vertical force F_v
// (global Z), horizontal force F_h (global X), aerodynamic and inertial power of all wings, and
// F_v / P_aero.
struct WingbeatMean {
  int wingbeat = 0;  // 1 for [0, T)
  double vertical_force = 0, horizontal_force = 0;
  double power_aero = 0, power_inertial = 0;
  double efficiency = std::numeric_limits<double>::quiet_NaN();  // F_v / P_aero (N/W)
};
std::vector<WingbeatMean> wingbeat_means(const std::vector<FlappingSample>& history, double period);

}  // namespace flexfly::cfd
