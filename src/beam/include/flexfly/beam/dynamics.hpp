#pragma once
// Time integration of M q'' + C q' + f_int(q) = f_ext (Eq. 4.1) for a free or supported beam
// model, by Newmark-beta with Newton-Raphson (Eqs. 4.15-4.23).
//
// Translations follow Eq. 4.17 directly. Rotations cannot be added: a node's rotation is updated
// multiplicatively, R(n+1) = exp(theta) R(n), and Eq. 4.17 is applied to the rotation increment
// in the node's own (material) axes, where the rotary inertia J is constant (Simo & Vu-Quoc
// 1988, "On the dynamics in space of rods undergoing large motions", CMAME 66:125-161). The
// rotational equation is Euler's, R (J A + W x J W) + m_int = m_ext.
//
// Scheme::midpoint is the same average-acceleration family (beta = 1/4, gamma = 1/2 for linear
// problems) with forces taken at the mid-step configuration and the angular momentum updated as
// pi(n+1) = pi(n) + h m(n+1/2): linear and angular momentum of a free body are then conserved to
// the Newton tolerance (Simo & Wong 1991, IJNME 31:19-52; Simo & Tarnow 1992, ZAMP 43:757-792).
// The thesis's scheme (forces at t(n+1)) keeps linear momentum but lets angular momentum drift by
// O(h^3) per step.
#include "flexfly/beam/structure.hpp"

namespace flexfly::beam {

enum class Scheme { newmark, midpoint };

struct DynamicsOptions {
  Scheme scheme = Scheme::newmark;
  double beta = 0.25;              // Newmark beta (Scheme::newmark)
  double gamma = 0.5;              // Newmark gamma (Scheme::newmark)
  double mass_damping = 0;         // a in C = a M + b K_0, 1/s (damps rigid motion too)
  double stiffness_damping = 0;    // b in C = a M + b K_0, s (deformation only)
  int max_iterations = 30;         // Newton iterations per step
  double tolerance = 1e-10;        // largest residual relative to the balanced forces
  Tangent tangent = Tangent::analytic;
};

struct StepReport {
  int iterations = 0;
  double residual = 0;
};

class Dynamics {
public:
  // Validates the model for dynamics (every node needs mass and rotary inertia).
  explicit Dynamics(Model model, DynamicsOptions options = {});

  const Model& model() const { return structure_.model(); }

  // Accelerations consistent with the equations of motion for the given loads (call once
  // before the first step, and after changing velocities by hand).
  void initialize(State& s, const Loads& loads) const;
  // Accelerations of the body moving rigidly under the resultant of the loads (about the centre
  // of mass, with the gyroscopic term), the internal forces taken as balanced. For a stiff body
  // released under load (a tethered start) this is the physical start: `initialize` would give
  // a lightly-inertial node loaded by a moment its own, huge, local acceleration, which the
  // non-dissipative Newmark scheme then carries as a high-frequency oscillation.
  void initialize_rigid(State& s, const Loads& loads) const;
  // Advances the state by h with loads held constant over the step (for Scheme::midpoint they
  // act at the mid-step, for Scheme::newmark at the end). Throws SolverError naming the step,
  // the time and the node with the largest residual when Newton does not converge.
  StepReport step(State& s, double h, const Loads& loads) const;

  double strain_energy(const State& s) const;

private:
  Structure structure_;
  DynamicsOptions options_;
};

}  // namespace flexfly::beam
