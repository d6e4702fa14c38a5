#pragma once
// The fluid solver on overset grids (thesis 2.2.3, Eq. 2.3): the fortified Navier-Stokes method.
// Blocks overlap; the overset layer (flexfly/overset) decides which cells each block computes
// (iblank 1), which take values interpolated from another block (fringe, -1) and which lie
// under another block or inside a wall (hole, 0). On fringe and hole cells the forcing
// sigma (q_f - q), sigma large, enters the residual and the implicit diagonal of the LU-SGS
// relaxation (flexfly/fluid), so that q = q_f there to round-off, implicitly. q_f is
// re-interpolated from the donors' current values before every residual evaluation, those of
// the Jacobian-free Newton-Krylov operator included, so the blocks are coupled inside the
// Newton linearisation and converge together (the thesis solved each block twice per step
// with q_f of the previous step; this is the converged limit of that).
//
// This layer only joins two libraries that do not know each other: fluid gets plain arrays
// (iblank, sigma, q_f), overset gets plain node boxes.
#include <array>
#include <string>
#include <vector>

#include "flexfly/fluid/solver.hpp"
#include "flexfly/overset/assembly.hpp"

namespace flexfly::cfd {

struct OversetFlowSettings {
  overset::OversetSettings assembly;
  // Fortified forcing on fringe and hole cells, non-dimensional (per unit time). With the
  // residual of a cell R/V <= ~1e4 this keeps |q - q_f| below ~1e-8.
  double sigma = 1e12;
  // Redo hole cutting and donors after every grid motion. False is exact only when all blocks
  // move together as one rigid body (their relative positions never change).
  bool reassemble = true;
  // True: q_f follows every residual evaluation (above). False: q_f is set once per Newton
  // step (per LU-SGS sweep without Krylov) and held within it, a lagged coupling kept to
  // measure what the implicit one buys (docs/cfd.md).
  bool implicit_coupling = true;
};

struct OversetTimings {
  int assemblies = 0;
  double assembly_seconds = 0;       // wall time in the overset assembly (all of them)
  double interpolation_seconds = 0;  // wall time spent setting q_f
};

// Where a physical step starts, for a coupling that repeats the step with its grids placed anew
// (strong coupling): the fluid state and grids, and the simulation's sample and step counts.
struct StepStart {
  fluid::FluidSolver::Snapshot fluid;
  std::size_t history = 0;
  int steps = 0;
};

class OversetFlow {
public:
  explicit OversetFlow(fluid::FluidSettings fluid, OversetFlowSettings s = {});

  // A block from its nodes, and what each face is for the assembly (imin..kmax). The fluid
  // boundary conditions are set on solver() as usual (overset faces: far field is fine, their
  // cells are fringe); an O-grid's periodic i faces need solver().set_periodic(b, 0) too.
  int add_block(const fluid::NodeBox& grid, const std::string& name,
                const std::array<overset::FaceKind, 6>& faces);
  void set_motion(fluid::MotionFunction f);

  // Assembles the grids at t = 0 and sets the state (q0 everywhere, then q_f on fringe cells).
  void initialise(const std::function<fluid::State(const Vec3& x)>& q0);
  fluid::StepReport step();
  // Restart: the solver's checkpoint, then (with reassembly) the assembly for the grids'
  // positions there; without it, the connectivity of initialise() stays, as in the straight run.
  void read_checkpoint(const std::string& path);
  fluid::StepReport solve_steady(int max_iterations);

  fluid::FluidSolver& solver() { return solver_; }
  const fluid::FluidSolver& solver() const { return solver_; }
  const overset::Assembly& assembly() const { return assembly_; }
  const OversetTimings& timings() const { return timings_; }
  // Largest |q - q_f| over the fringe cells (all four variables), q_f interpolated from the
  // donors' values at the start of the last sub-iteration: the iteration error of the coupling
  // between the blocks (large sigma forces q to the q_f it is given to round-off).
  double max_fringe_defect() const;
  // Interpolation error of the donor stencils for a given field f: the RMS and the largest
  // |sum_a w_a f(x_a) - f(x_receiver)| over the fringe cells (velocity components): the
  // overset method's own discretisation error, O(h^2) for trilinear weights, O(h^3) for
  // tri-quadratic ones.
  std::pair<double, double> interpolation_error(const std::function<fluid::State(const Vec3& x)>& f) const;

private:
  struct Stencil {
    int block = 0;
    std::size_t cell = 0;                  // fluid cell index of the receiver
    int count = 0;                         // donors used (8 trilinear, up to 27 tri-quadratic)
    std::array<std::size_t, 27> donors{};  // fluid cell indices in the donor block
    std::array<double, 27> weights{};
    int donor_block = -1;                  // -1: a hole without donor, frozen at its value
  };
  void assemble();
  void update_fortified();
  overset::Block overset_block(int b) const;

  OversetFlowSettings s_;
  fluid::FluidSolver solver_;
  std::vector<std::array<overset::FaceKind, 6>> faces_;
  overset::OversetAssembler assembler_;
  std::vector<std::vector<Vec3>> assembled_nodes_;  // per block, nodes of the last assembly
  overset::Assembly assembly_;
  std::vector<Stencil> stencils_;
  OversetTimings timings_;
  bool moved_ = false;
  bool assembled_once_ = false;
};

}  // namespace flexfly::cfd
