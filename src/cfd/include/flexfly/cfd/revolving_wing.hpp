#pragma once
// The rigid revolving hawkmoth wing computed by the fluid solver on overset grids (thesis
// ch. 2, Fig. 2.3, Tables 2.1-2.2): an O-H wing grid (overset/wing_grid) in a Cartesian
// background, Eq. 2.1 kinematics (model/kinematics), C_v and C_h against revolution angle and
// their phase averages (DESIGN.md 3).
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
#include <atomic>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "flexfly/core/scales.hpp"
#include "flexfly/model/kinematics.hpp"
#include "flexfly/model/planform.hpp"
#include "flexfly/overset/background_grid.hpp"
#include "flexfly/overset/block.hpp"
#include "flexfly/overset/stencil.hpp"
#include "flexfly/overset/wing_grid.hpp"
#include "flexfly/quasisteady/simulate.hpp"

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

struct RevolvingCfdSettings {
  RevolvingGrid grid;
  bool rotating_background = true;
  // The background's uniform core holds the region the wing grid sweeps (one turn at most)
  // rather than the wing grid only: the wake of earlier positions stays on fine cells. Required
  // by a fixed background; with a rotating one it costs cells, not assemblies.
  bool swept_core = false;
  double dt = 0.05;              // physical time step, c_m / U_ref
  double dt_after = 0;           // > 0: the step from dt_after_angle on (reached by at most doubling)
  double dt_after_angle = M_PI;  // rad
  double end_angle = M_PI;       // revolution angle at which the run stops (rad)
  double beta = 5;               // artificial compressibility
  double cfl = 1e3;              // pseudo-time CFL
  int max_subiterations = 30;    // per physical step
  double residual_drop = 1e-3;   // sub-iterations stop at this drop of the residual
  int krylov_dim = 30;           // > 0: Newton-Krylov pseudo-time solver (GMRES dimension)
  int coarse_levels = 0;         // coarse-grid correction of the preconditioner (FluidSettings)
  overset::Interpolation interpolation = overset::Interpolation::trilinear;  // donor stencils
  int overlap_layers = 0;        // extra overlap of the computed regions (OversetSettings)
  bool implicit_coupling = true; // q_f at every residual evaluation (OversetFlowSettings)
  bool extrapolate = false;      // first guess of a step 2 q(n) - q(n-1) (FluidSettings)
  std::string output_dir;        // "" writes nothing
  std::vector<double> flow_vtk_angles;  // revolution angles (rad) at which to write the flow
  int checkpoint_steps = 0;      // write a checkpoint every this many steps (0: at the end only)
  std::string restart;           // checkpoint file to start from ("" = from rest)
  // Set (from a signal handler, say) to stop early: the run ends after the step in progress,
  // writes its checkpoint and returns with `stopped`.
  const std::atomic<bool>* stop = nullptr;
};

// The viscous (skin-friction) part of C_v and C_h; the rest is the pressure's. NaN where unknown
// (rows of a restarted run written before the split was recorded).
struct ViscousShare {
  double cv = std::numeric_limits<double>::quiet_NaN();
  double ch = std::numeric_limits<double>::quiet_NaN();
};

struct RevolvingCfdResult {
  quasisteady::TimeSeries series;  // per step: forces (SI), C_v, C_h (same definitions as QS)
  std::vector<ViscousShare> viscous;  // per step, beside `series`
  std::optional<ViscousShare> unsteady_viscous, steady_viscous;  // phase averages, as below
  std::vector<int> subiterations;  // per step
  std::vector<double> residual;    // per step, at the last sub-iteration
  std::optional<quasisteady::PhaseAverage> unsteady, steady;  // 0-180 and 720-1080 deg
  std::size_t wing_cells = 0, background_cells = 0;
  double wall_seconds = 0, assembly_seconds = 0;
  double step_seconds = 0;     // wall time in the physical steps only (no setup, no output)
  int assemblies = 0, steps = 0;
  std::size_t orphans = 0;     // at the last assembly
  std::string assembly_summary;
  bool stopped = false;        // ended by `stop` before end_angle
};

// The background around `wing_grid` (metres, at revolution angle 0, turning about global Z
// through `pivot`): its uniform core holds the wing grid, or with `s.swept_core` every position
// of it in one turn (behind the wing for a rotating background, ahead for a fixed one). `c`:
// c_m, `R`: wing length (m). Throws InputError for a fixed background without the swept core.
overset::BackgroundSettings revolving_background(const overset::Block& wing_grid, const Vec3& pivot,
                                                 const RevolvingCfdSettings& s, double c, double R);

// Scales of the fluid solver for the case: length c_m, velocity U_ref = Omega R.
Scales revolving_scales(const model::Planform& wing, const model::RevolvingParams& k, double rho, double nu);

// Called after every step with the new sample, its viscous share, the step number and the
// sub-iterations it took.
using RevolvingStepCallback = std::function<void(const quasisteady::Sample& sample, const ViscousShare& viscous,
                                                 int step, int subiterations, double residual)>;

// Runs the case. `earlier`: samples of the run a restart continues (kept in the result's series,
// so that phase averages can span the restart), with their viscous shares (`earlier_viscous`:
// as many, or empty for unknown).
RevolvingCfdResult run_revolving_cfd(const model::Planform& wing, const model::RevolvingParams& kinematics,
                                     double rho, double nu, const RevolvingCfdSettings& s,
                                     const RevolvingStepCallback& on_step = {},
                                     const std::vector<quasisteady::Sample>& earlier = {},
                                     const std::vector<ViscousShare>& earlier_viscous = {});

}  // namespace flexfly::cfd
