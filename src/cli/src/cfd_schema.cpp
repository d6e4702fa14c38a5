#include "cfd_schema.hpp"

namespace flexfly::cli {

namespace {

// The grids: their level, the background and the wing section.
void add_cfd_grid_keys(io::Schema& s) {
  s.section("cfd", "The fluid solver on overset grids (aero = \"cfd\"; thesis 2.2.3): the revolving wing of "
                   "chapter 2 (kinematics.type = revolving; velocity U_ref = Omega R) and flapping wings, flat "
                   "or morphing (flapping, tabulated, morphing; U_ref = 2 Phi R f, Phi the stroke amplitude). "
                   "Non-dimensional units: length c_m, velocity U_ref, time c_m/U_ref.");
  s.string("cfd.grid", "coarse",
           "Grid level: coarse (wing 64x32x24 cells, background core spacing 0.15 c_m; the default "
           "run, minutes), medium (96x48x36, 0.1 c_m), fine (128x64x48, 0.07 c_m).")
      .one_of({"coarse", "medium", "fine"});
  s.string("cfd.background", "rotating",
           "rotating: the background turns with the wing, the overset connectivity is computed once "
           "(its fine core holds the wing grid only); fixed: the background stands still, its core "
           "holds the whole swept region and the assembly is redone every step (for the steady "
           "phase, where the wing meets its own wake).")
      .one_of({"rotating", "fixed"});
  s.string("cfd.background_core", "auto",
           "What the background's uniform core holds: wing (the wing grid only; the wake shed more "
           "than about a chord behind the wing goes to cells that coarsen away from it), swept (the "
           "whole region the wing grid sweeps, one turn at most: the wake of earlier revolutions "
           "stays on the fine core; more cells, and with a rotating background still one overset "
           "assembly), auto (wing for a rotating background, swept for a fixed one, which needs it).")
      .one_of({"auto", "wing", "swept"});
  s.real("cfd.background_margin", 0.3, "c_m",
         "Flapping wings: the background's uniform core reaches this far beyond the region the wings "
         "sweep in a wingbeat (and the body); a free flight's wings must stay inside it (the run stops "
         "when a wing grid leaves it): room for the flight's drift.")
      .positive()
      .at_most(100);
  s.real("cfd.core_depth", 0.0, "R",
         "The background's uniform core reaches this much further down than the grid it holds: "
         "the wake of the steady phase descends below the swept disc.")
      .at_least(0);
  s.real("cfd.wing_thickness", 0.015, "c_m",
         "Thickness of the wing's sections (a flat plate with semicircular edges of half this "
         "radius; thesis: not given). The wall-normal spacing does not change with it.")
      .range(0.002, 0.1);
}

// Time stepping, the pseudo-time solver, the overset coupling, output and restart.
void add_cfd_solver_keys(io::Schema& s) {
  s.real("cfd.dt", 0.05, "c_m/U_ref", "Physical time step (dual time stepping, BDF2).").positive();
  s.real("cfd.dt_after", 0.0, "c_m/U_ref",
         "> 0: the time step from revolution angle cfd.dt_after_angle on, reached by steps that at "
         "most double (BDF2 on a variable step, docs/fluid.md); 0: cfd.dt throughout. For the "
         "steady phase, where the flow changes slowly (docs/cfd.md).")
      .at_least(0);
  s.real("cfd.dt_after_angle", 180.0, "deg",
         "Revolution angle from which cfd.dt_after applies (180: the unsteady phase of Table 2.1 "
         "keeps cfd.dt).")
      .at_least(0);
  s.real("cfd.end_angle", 180.0, "deg",
         "Revolution angle at which the run stops: 180 covers the unsteady phase (Table 2.1), 1080 "
         "the steady phase too (Table 2.2).")
      .positive();
  s.integer("cfd.subiterations", 30, "-", "Cap on the pseudo-time sub-iterations per physical step.")
      .range(1, 100000);
  s.real("cfd.residual_drop", 1e-3, "-", "Sub-iterations stop when the residual fell by this factor.")
      .range(0, 1);
  s.integer("cfd.krylov_dim", 30, "-",
            "> 0: Newton-Krylov pseudo-time solver, GMRES of this dimension preconditioned by LU-SGS "
            "(docs/fluid.md); 0: plain LU-SGS sub-iterations.")
      .range(0, 1000);
  s.integer("cfd.coarse_levels", 0, "-",
            "With krylov_dim > 0: levels of 2x2x2-agglomerated cells in the coarse-grid correction "
            "of the GMRES preconditioner (a V-cycle before the LU-SGS sweep, docs/fluid.md); 0: the "
            "LU-SGS sweep alone.")
      .range(0, 20);
  s.boolean("cfd.line_implicit", false,
            "With krylov_dim > 0: the preconditioner's sweep solves the wing grid's lines normal to "
            "the wall (block-tridiagonal, docs/fluid.md \"Line-implicit relaxation\"), the point "
            "LU-SGS sweep in the background; false: the point sweep everywhere.");
  s.boolean("cfd.extrapolate", false,
            "Start every step's sub-iterations from the linear extrapolation 2 q(n) - q(n-1) of the "
            "two earlier steps instead of q(n). Only with well-converged steps: at 30 sub-iterations "
            "the revolving wing (coarse, AoA 40) grew an oscillation from 25 deg and diverged at "
            "107 deg (docs/cfd.md).");
  s.string("cfd.interpolation", "trilinear",
           "Donor stencils of the overset receivers: trilinear (8 cell centres, second order; the "
           "runs reported in docs/cfd.md) or triquadratic (27 centres, third order; what the "
           "rotated-block Taylor-Green check of `flexfly verify overset` needs to match the single "
           "grid).")
      .one_of({"trilinear", "triquadratic"});
  s.string("cfd.coupling", "implicit",
           "Overset coupling inside a step: implicit (the interpolated values q_f follow every "
           "residual evaluation, also inside the Newton-Krylov operator) or lagged (q_f is set "
           "once per Newton step and held; kept to measure the difference, docs/cfd.md).")
      .one_of({"implicit", "lagged"});
  s.integer("cfd.overlap_layers", 0, "-",
            "Extra overlap of the blocks' computed regions, in cells beyond the minimum that "
            "implicit hole cutting leaves (docs/cfd.md).")
      .range(0, 10);
  s.real("cfd.beta", 5.0, "-", "Artificial compressibility (lambda of Eq. 2.2).").positive();
  s.real("cfd.cfl", 1e3, "-", "Pseudo-time CFL number of the local pseudo-time step.").positive();
  s.reals("cfd.flow_vtk_angles", {90.0, 180.0}, "deg",
          "Revolution angles at which the flow field (every block: velocity, pressure, vorticity, "
          "Q-criterion) is written as VTK (flow.pvd); empty writes none.")
      .range(0, 1e6)
      .allow_empty();
  s.integer("cfd.checkpoint_steps", 50, "-",
            "Write checkpoint.chk every this many steps (and at the end); 0: at the end only.")
      .range(0, 1000000000);
  s.string("cfd.restart", "", "Checkpoint to continue from (checkpoint.chk of an earlier run); empty: from rest.");
}

// Flapping wings: which wings, the time step, the far field, output phases.
void add_cfd_flapping_keys(io::Schema& s) {
  s.string("cfd.wings", "right",
           "Flapping wings in the CFD: right (one wing), left (its mirror image), both (the left one "
           "mirrored from the right in the XZ plane, kinematics included).")
      .one_of({"right", "left", "both"});
  s.integer("cfd.steps_per_wingbeat", 200, "-",
            "Flapping wings: physical time steps per wingbeat (dual time stepping, BDF2); the run lasts "
            "flapping.wingbeats.")
      .range(8, 1000000);
  s.reals("cfd.flow_vtk_phases", {2.0, 2.25, 2.5, 2.75}, "-",
          "Flapping wings: wingbeat phases t/T at which the flow field (flow.pvd) and the wings' surfaces "
          "(surface_<wing>.pvd) are written as VTK; empty writes none.")
      .range(0, 1e6)
      .allow_empty();
  s.boolean("cfd.body", false,
            "Flapping wings: the body too, a body-fitted grid around the smoothed head, thorax and "
            "abdomen of [body] (docs/overset.md, \"Body grid\"), held fixed with its thorax centre at "
            "the origin; its loads go to forces.csv. A free flight: the body follows the beam's deformed "
            "axis and its loads go to the beam's nodes.");
  s.real("cfd.body_pitch", 40.0, "deg",
         "With cfd.body: the angle of the body axis to the horizontal, nose up (the thoracic angle; "
         "cases/freeflight.toml: 40). The outputs in the body frame use these body axes.")
      .range(-90, 90);
  s.string("cfd.far_field", "farfield",
           "Flapping wings: condition on the background's outer faces: farfield (the free-stream state "
           "in the ghost cells, Roe upwinding) or characteristic (characteristic counting, a convective "
           "outflow and, in still air, the total pressure where air is entrained: the hovering wake "
           "leaves, docs/fluid.md).")
      .one_of({"farfield", "characteristic"});
}

}  // namespace

void add_cfd_keys(io::Schema& s) {
  add_cfd_grid_keys(s);
  add_cfd_solver_keys(s);
  add_cfd_flapping_keys(s);
}

}  // namespace flexfly::cli
