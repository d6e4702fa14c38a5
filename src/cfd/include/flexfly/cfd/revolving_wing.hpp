#pragma once
// The rigid revolving hawkmoth wing computed by the fluid solver on overset grids (thesis
// ch. 2, Fig. 2.3, Tables 2.1-2.2): an O-H wing grid (overset/wing_grid) in a Cartesian
// background, Eq. 2.1 kinematics (model/kinematics), C_v and C_h against revolution angle and
// their phase averages (design notes 3). One shape with every simulation (core/simulation.hpp):
// RevolvingWingCfd::step() computes, observers write.
//
// Two ways to move the grids (`rotating_background`):
//  - true (default): the background turns with the wing about the revolution axis. The whole
//    grid system moves as one rigid body, so the overset connectivity is computed once and is
//    exact at every step. Its fine core holds the wing grid only (the wake shed more than about
//    a chord behind the wing leaves it) or, with `swept_core`, the whole swept annulus.
//  - false: the background is fixed and its fine core holds the whole swept annulus
//    (`swept_core` required); the assembly is redone at every step.
// Either way with `swept_core`, the steady phase (720-1080 deg), where the wing meets the wake
// of its earlier revolutions, keeps that wake on the fine core.
#include <chrono>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "flexfly/cfd/flow_solver_settings.hpp"
#include "flexfly/cfd/overset_flow.hpp"
#include "flexfly/core/scales.hpp"
#include "flexfly/core/time_series.hpp"
#include "flexfly/model/kinematics.hpp"
#include "flexfly/model/planform.hpp"
#include "flexfly/overset/background_grid.hpp"
#include "flexfly/overset/block.hpp"
#include "flexfly/overset/stencil.hpp"
#include "flexfly/overset/wing_grid.hpp"

namespace flexfly::cfd {

// Grid sizes, in units of c_m unless noted.
struct RevolvingGrid {
  overset::WingGridSettings wing;
  double background_spacing = 0.15;  // uniform core spacing
  double background_ratio = 1.3;     // growth of the spacing outside the core
  double background_margin = 0.3;    // core margin around the wing grid (or its swept region)
  double far_field = 10;             // far-field faces at least this many R beyond the core
  double core_depth = 0;             // the core reaches this many R further down (the wake's way)
};

// "coarse" (the default `flexfly run`), "medium", "fine": the grid-convergence sequence;
// throws InputError for another name.
RevolvingGrid revolving_grid_level(const std::string& name);

struct RevolvingCfdSettings : FlowSolverSettings {
  RevolvingGrid grid;
  bool rotating_background = true;
  // The background's uniform core holds the region the wing grid sweeps (one turn at most)
  // rather than the wing grid only: the wake of earlier positions stays on fine cells. Required
  // by a fixed background; with a rotating one it costs cells, not assemblies.
  bool swept_core = false;
  double dt = 0.05;              // physical time step, c_m / U_ref
  double dt_after = 0;           // > 0: the step from dt_after_angle on (reached by at most doubling)
  double dt_after_angle = std::numbers::pi;  // rad
  double end_angle = std::numbers::pi;       // revolution angle at which the run stops (rad)
  // The wing grid follows the shape given by set_wing_shape() (a flexible wing); the overset
  // assembly is then redone after every step, since the wing moves relative to the background.
  bool deforming_wing = false;
};

// The viscous (skin-friction) part of C_v and C_h; the rest is the pressure's. NaN where unknown
// (rows of a restarted run written before the split was recorded).
struct ViscousShare {
  double cv = std::numeric_limits<double>::quiet_NaN();
  double ch = std::numeric_limits<double>::quiet_NaN();
};

// What a step leaves: the wing's loads (SI, C_v and C_h as the quasi-steady model defines them)
// and how the step converged.
struct RevolvingSample {
  ForceSample loads;
  ViscousShare viscous;
  int subiterations = 0;  // 0 for the sample of the initial (or restart) state
  double residual = 0;    // at the last sub-iteration
};

// The background around `wing_grid` (metres, at revolution angle 0, turning about global Z
// through `pivot`): its uniform core holds the wing grid, or with `s.swept_core` every position
// of it in one turn (behind the wing for a rotating background, ahead for a fixed one). `c`:
// c_m, `R`: wing length (m). Throws InputError for a fixed background without the swept core.
overset::BackgroundSettings revolving_background(const overset::Block& wing_grid, const Vec3& pivot,
                                                 const RevolvingCfdSettings& s, double c, double R);

// Scales of the fluid solver for the case: length c_m, velocity U_ref = Omega R.
Scales revolving_scales(const model::Planform& wing, const model::RevolvingParams& k, double rho, double nu);

// The rigid revolving wing in the fluid: participants are the wing and background grids in the
// overset flow and the Eq. 2.1 kinematics that turn them. Construction builds the grids, the
// overset assembly and the state at rest (or the checkpoint's, `settings.restart`). Output is
// written by observers (revolving_output.hpp); nothing here writes a file.
class RevolvingWingCfd {
public:
  // `earlier`: the samples of the run a restart continues (those before the checkpoint's time
  // are kept in history(), so that phase averages can span the restart).
  RevolvingWingCfd(const model::Planform& wing, const model::RevolvingParams& kinematics, double rho, double nu,
                   const RevolvingCfdSettings& settings, const std::vector<RevolvingSample>& earlier = {});
  RevolvingWingCfd(const RevolvingWingCfd&) = delete;  // the grid motion refers to this object
  RevolvingWingCfd& operator=(const RevolvingWingCfd&) = delete;

  bool finished() const;
  // One physical step: the time step's schedule, the grids turned to t(n+1) and the fluid's
  // dual-time sub-iterations (OversetFlow::step), then the wall loads sampled.
  void step();
  // The length of the next step (solver units), as step() will set it.
  double upcoming_time_step() const;

  // The wing grid as generated: wing frame (x' span, y' chord, z' normal), metres, pivot at
  // the origin; its wall is j = 0.
  const overset::Block& wing_grid() const { return wing_grid_; }
  // Nodes of the wing grid (layout of wing_grid(), wing frame, metres) for the steps to come;
  // the revolution (and the AoA) turn them as they turn the rigid grid. Needs deforming_wing.
  void set_wing_shape(const std::vector<Vec3>& nodes);
  // The wing's rotation from its frame to the global frame at time t (s): Eq. 2.1 and the AoA.
  Mat3 wing_rotation(double t) const;

  // Where a step starts, for a coupling that repeats it with another wing shape; repeat_step()
  // returns there (fluid state, grids, history), so that step() can be taken again.
  using StepStart = cfd::StepStart;
  StepStart step_start() const { return {solver().snapshot(), history_.size(), steps_}; }
  void repeat_step(const StepStart& start);

  const std::vector<RevolvingSample>& history() const { return history_; }
  const RevolvingSample& latest() const { return history_.back(); }
  double angle() const { return history_.back().loads.revolution_angle; }  // rad
  const fluid::FluidSolver& solver() const { return flow_.solver(); }
  const OversetFlow& flow() const { return flow_; }
  int wing_block() const { return wing_block_; }
  int background_block() const { return background_block_; }
  const Scales& scales() const { return scales_; }
  const model::RevolvingParams& kinematics() const { return kin_; }
  const RevolvingCfdSettings& settings() const { return s_; }
  double wing_length() const { return R_; }   // m
  int steps() const { return steps_; }        // taken by this run (a restart counts from 0)
  double step_seconds() const { return step_seconds_; }  // wall time in the physical steps only
  double wall_seconds() const;                // since construction began

private:
  void build_grids(const model::Planform& wing);
  void restart(const std::vector<RevolvingSample>& earlier);
  void grow_time_step();
  RevolvingSample sample(int subiterations, double residual) const;

  std::chrono::steady_clock::time_point start_;
  model::RevolvingParams kin_;
  RevolvingCfdSettings s_;
  Scales scales_;
  double rho_, R_, S2_, S3_;
  OversetFlow flow_;
  overset::Block wing_grid_;
  std::vector<Vec3> wing_shape_;  // solver units at revolution angle 0 (empty: the rigid grid)
  int wing_block_ = 0;
  int background_block_ = 0;
  std::vector<RevolvingSample> history_;
  int steps_ = 0;
  double step_seconds_ = 0;
};

// The phase averages of a run (docs/cfd.md): the unsteady phase 0-180 deg and the steady phase
// 720-1080 deg, each only where the history covers all of it, with their viscous shares.
struct RevolvingAverages {
  std::optional<PhaseAverage> unsteady, steady;
  std::optional<ViscousShare> unsteady_viscous, steady_viscous;
};
RevolvingAverages phase_averages(const std::vector<RevolvingSample>& history);

// What a run cost. A revolution at the steady rate Omega takes 2 pi / (Omega dt t_ref) steps of
// the final step size: the wall time per step times that (a run that covers only the
// acceleration would otherwise extrapolate from its slow start).
struct RevolvingRunCost {
  int steps = 0;
  double subiterations_per_step = 0;
  double wall_seconds = 0, wall_seconds_per_step = 0;
  double steps_per_revolution = 0, wall_seconds_per_revolution = 0;
  int assemblies = 0;
  double assembly_seconds = 0;
  std::size_t orphans = 0;  // at the last assembly
};
RevolvingRunCost run_cost(const RevolvingWingCfd& sim);

}  // namespace flexfly::cfd
