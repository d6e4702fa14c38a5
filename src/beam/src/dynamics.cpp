#include "flexfly/beam/dynamics.hpp"

#include <fmt/format.h>

#include <cmath>

#include "convergence.hpp"
#include "flexfly/beam/measures.hpp"
#include "flexfly/core/error.hpp"
#include "flexfly/core/log.hpp"
#include "flexfly/core/newton.hpp"

namespace flexfly::beam {

Dynamics::Dynamics(Model model, DynamicsOptions o)
    : structure_(std::move(model), true), options_(o) {
  if (!(o.beta > 0) || !(o.gamma >= 0.5) || o.max_iterations < 1 || !(o.tolerance > 0) ||
      o.mass_damping < 0 || o.stiffness_damping < 0)
    throw InputError(fmt::format(
        "beam dynamics options: expected beta > 0, gamma >= 0.5, max_iterations >= 1, "
        "tolerance > 0, damping >= 0; found beta {}, gamma {}, max_iterations {}, tolerance {}, "
        "damping a {} b {}", o.beta, o.gamma, o.max_iterations, o.tolerance, o.mass_damping,
        o.stiffness_damping));
}

double Dynamics::strain_energy(const State& s) const {
  double u = 0;
  structure_.internal_forces(positions(s), rotations(s), &u);
  return u;
}

namespace {

// Stiffness-proportional damping forces b K_0(q) q' at a configuration.
Eigen::VectorXd stiffness_damping_forces(const Structure& st, const std::vector<Vec3>& x,
                                         const std::vector<Mat3>& R, const Eigen::VectorXd& qdot,
                                         double b) {
  if (b == 0) return Eigen::VectorXd::Zero(st.dofs());
  Triplets t;
  st.add_elastic_tangent(x, R, b, t);
  Eigen::SparseMatrix<double> K(st.dofs(), st.dofs());
  K.setFromTriplets(t.begin(), t.end());
  return K * qdot;
}

// Supports hold their DOFs: no acceleration there.
void zero_fixed_accelerations(const std::vector<bool>& fixed, int n, NodeState& ns) {
  for (int d = 0; d < 3; ++d) {
    if (fixed[6 * n + d]) ns.a(d) = 0;
    if (fixed[6 * n + 3 + d]) ns.alpha(d) = 0;
  }
}

// Coefficients of one step of either scheme: Newmark's (beta, gamma), or the midpoint scheme,
// which has no accelerations of its own.
struct StepScheme {
  bool mid = false;
  double h = 0, beta = 0, gamma = 0;
  double kscale = 0;  // d(configuration)/d(u)
  double mscale = 0;  // d(inertial force)/d(u) per unit mass
  double cscale = 0;  // d(velocity)/d(u)
};

StepScheme step_scheme(const DynamicsOptions& o, double h) {
  StepScheme c;
  c.mid = o.scheme == Scheme::midpoint;
  c.h = h;
  c.beta = c.mid ? 0.25 : o.beta;
  c.gamma = c.mid ? 0.5 : o.gamma;
  c.kscale = c.mid ? 0.5 : 1.0;
  c.mscale = c.mid ? 2 / (h * h) : 1 / (c.beta * h * h);
  c.cscale = c.mid ? 1 / h : c.gamma / (c.beta * h);
  return c;
}

// Newmark's acceleration and velocity at the step's end for the increment d (Eq. 4.17).
struct Rates {
  Vec3 a, v;
};
Rates newmark_rates(const StepScheme& c, const Vec3& d, const Vec3& v0, const Vec3& a0) {
  const double h = c.h, beta = c.beta, gamma = c.gamma;
  const Vec3 a = (d - h * v0 - h * h * (0.5 - beta) * a0) / (beta * h * h);
  return {a, v0 + h * ((1 - gamma) * a0 + gamma * a)};
}

// Unknowns: translation increments and spatial rotation increments. Predictor: Newmark's own
// accelerations (second order: a rigidly turning stiff body is not stretched by the guess); the
// midpoint scheme starts from constant velocity.
Eigen::VectorXd predictor(const StepScheme& c, const State& s, const std::vector<bool>& fixed) {
  const int ndof = static_cast<int>(fixed.size());
  const double h = c.h;
  Eigen::VectorXd u(ndof);
  for (int n = 0; n < ndof / 6; ++n) {
    const NodeState& ns = s.nodes[n];
    const double w = c.mid ? 0.0 : 0.5 * h * h;
    u.segment<3>(6 * n) = h * ns.v + w * ns.a;
    u.segment<3>(6 * n + 3) = h * ns.omega + w * ns.alpha;
  }
  for (int k = 0; k < ndof; ++k)
    if (fixed[k]) u(k) = 0;
  return u;
}

// The step's residual at the increment u and what it is made of; K its tangent.
struct StepResidual {
  std::vector<Vec3> x;  // configuration where the forces act
  std::vector<Mat3> R;
  Eigen::VectorXd qdot, inertial;  // velocities and inertial forces there
  Triplets K;
  Eigen::VectorXd r, scale;  // residual, and the largest of its terms per DOF
};

// Configuration, velocity, inertial force and inertia tangent of node n at the increment u.
void add_node_inertia(const StepScheme& c, const NodeState& ns, const Node& nd, const Vec3& pi_n,
                      const Eigen::VectorXd& u, double ca, int n, StepResidual& z) {
  const double h = c.h, mscale = c.mscale, cscale = c.cscale;
  const Vec3 dx = u.segment<3>(6 * n), th = u.segment<3>(6 * n + 3);
  const double w = c.mid ? 0.5 : 1.0;
  z.x[n] = ns.x + w * dx;
  z.R[n] = exp_so3(w * th) * ns.R;
  const Mat3 Js = z.R[n] * nd.inertia * z.R[n].transpose();
  Vec3 fin, min, v, om;
  if (c.mid) {
    v = dx / h;
    om = th / h;
    fin = mscale * nd.mass * (dx - h * ns.v);
    min = mscale * (Js * th - h * pi_n);
  } else {
    const Rates tr = newmark_rates(c, dx, ns.v, ns.a);
    v = tr.v;
    const Mat3 Rt = ns.R.transpose();
    const Rates rr = newmark_rates(c, Rt * th, Rt * ns.omega, Rt * ns.alpha);
    const Vec3 A = rr.a, W = rr.v;
    om = z.R[n] * W;
    fin = nd.mass * tr.a;
    min = z.R[n] * (nd.inertia * A + W.cross(nd.inertia * W));
  }
  z.inertial.segment<3>(6 * n) = fin + ca * nd.mass * v;
  z.inertial.segment<3>(6 * n + 3) = min + ca * Js * om;
  z.qdot.segment<3>(6 * n) = v;
  z.qdot.segment<3>(6 * n + 3) = om;
  // Rotational inertia tangent; for the midpoint scheme with the turning of J_m as well,
  // d(J_m theta) = (J_m + (J_m skew(theta) - skew(J_m theta)) / 2) d theta.
  Mat3 Jt = (mscale + cscale * ca) * Js;
  if (c.mid) Jt += mscale * 0.5 * (Js * skew(th) - skew(Js * th));
  for (int d = 0; d < 3; ++d) {
    z.K.emplace_back(6 * n + d, 6 * n + d, (mscale + cscale * ca) * nd.mass);
    for (int e = 0; e < 3; ++e) z.K.emplace_back(6 * n + 3 + d, 6 * n + 3 + e, Jt(d, e));
  }
}

// Applies the Newton correction du to the increment u. Newmark's rotations are multiplicative,
// R <- exp(dtheta) R, so that the element tangent (taken with respect to spatial spins) is
// exact; theta is then the increment from R(n).
void correct(const StepScheme& c, const State& s, const std::vector<Mat3>& R,
             const Eigen::VectorXd& du, Eigen::VectorXd& u) {
  if (c.mid) {
    u += du;
    return;
  }
  for (std::size_t n = 0; n < R.size(); ++n) {
    u.segment<3>(6 * n) += detail::left_jacobian(du.segment<3>(6 * n + 3)) * du.segment<3>(6 * n);
    const Mat3 Rk = exp_so3(du.segment<3>(6 * n + 3)) * R[n];
    u.segment<3>(6 * n + 3) = log_so3(Rk * s.nodes[n].R.transpose());
  }
}

// Moves the state to the end of the step for the converged increment u.
void accept(const StepScheme& c, const Model& m, const std::vector<Vec3>& pi_n,
            const Eigen::VectorXd& u, State& s) {
  const double h = c.h;
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    NodeState& ns = s.nodes[n];
    const Node& nd = m.nodes[n];
    const Vec3 dx = u.segment<3>(6 * n), th = u.segment<3>(6 * n + 3);
    const Mat3 Rn = ns.R;
    const Mat3 Rnew = exp_so3(th) * Rn;
    if (c.mid) {
      const Mat3 Rm = exp_so3(0.5 * th) * Rn;
      const Vec3 pi_new = 2 / h * (Rm * nd.inertia * Rm.transpose() * th) - pi_n[n];
      ns.v = 2 / h * dx - ns.v;
      ns.omega = (Rnew * nd.inertia * Rnew.transpose()).ldlt().solve(pi_new);
    } else {
      const Rates tr = newmark_rates(c, dx, ns.v, ns.a);
      ns.v = tr.v;
      ns.a = tr.a;
      const Mat3 Rt = Rn.transpose();
      const Rates rr = newmark_rates(c, Rt * th, Rt * ns.omega, Rt * ns.alpha);
      ns.omega = Rnew * rr.v;
      ns.alpha = Rnew * rr.a;
    }
    ns.x += dx;
    ns.R = Rnew;
  }
}

// The step's residual and tangent at the increment u (pi_n: angular momenta at the start).
void assemble(const Structure& st, const DynamicsOptions& o, const StepScheme& c, const State& s,
              const std::vector<Vec3>& pi_n, const Eigen::VectorXd& u,
              const Eigen::VectorXd& fext, StepResidual& z) {
  const Model& m = st.model();
  z.K.clear();
  for (int n = 0; n < st.nodes(); ++n)
    add_node_inertia(c, s.nodes[n], m.nodes[n], pi_n[n], u, o.mass_damping, n, z);
  const Eigen::VectorXd fint = st.internal_forces_and_tangent(z.x, z.R, o.tangent, c.kscale, z.K);
  Eigen::VectorXd fdamp = Eigen::VectorXd::Zero(st.dofs());
  if (o.stiffness_damping > 0) {
    fdamp = stiffness_damping_forces(st, z.x, z.R, z.qdot, o.stiffness_damping);
    st.add_elastic_tangent(z.x, z.R, o.stiffness_damping * c.cscale, z.K);
  }
  z.r = z.inertial + fdamp + fint - fext;
  if (!z.r.allFinite())
    throw SolverError(fmt::format("beam dynamics: non-finite residual in step {} (t = {:.6g} s)",
                                  s.step + 1, s.time + c.h));
  z.scale = z.inertial.cwiseAbs().cwiseMax(fint.cwiseAbs()).cwiseMax(fext.cwiseAbs()).cwiseMax(
      fdamp.cwiseAbs());
}

}  // namespace

void Dynamics::initialize(State& s, const Loads& loads) const {
  const Model& m = model();
  const std::vector<Vec3> x = positions(s);
  const std::vector<Mat3> R = rotations(s);
  Eigen::VectorXd qdot(structure_.dofs());
  for (int n = 0; n < structure_.nodes(); ++n) {
    qdot.segment<3>(6 * n) = s.nodes[n].v;
    qdot.segment<3>(6 * n + 3) = s.nodes[n].omega;
  }
  const Eigen::VectorXd rhs = structure_.external_forces(loads) -
                              structure_.internal_forces(x, R) -
                              stiffness_damping_forces(structure_, x, R, qdot,
                                                       options_.stiffness_damping);
  const double a = options_.mass_damping;
  for (int n = 0; n < structure_.nodes(); ++n) {
    NodeState& ns = s.nodes[n];
    const Mat3 Js = ns.R * m.nodes[n].inertia * ns.R.transpose();
    ns.a = (rhs.segment<3>(6 * n) - a * m.nodes[n].mass * ns.v) / m.nodes[n].mass;
    ns.alpha = Js.ldlt().solve(rhs.segment<3>(6 * n + 3) - a * Js * ns.omega -
                               ns.omega.cross(Js * ns.omega));
    zero_fixed_accelerations(structure_.fixed(), n, ns);
  }
}

void Dynamics::initialize_rigid(State& s, const Loads& loads) const {
  const RigidMotion rm = rigid_motion(model(), s, loads);
  for (int n = 0; n < structure_.nodes(); ++n) {
    NodeState& ns = s.nodes[n];
    ns.a = rm.point_acceleration(ns.x);
    ns.alpha = rm.alpha;
    zero_fixed_accelerations(structure_.fixed(), n, ns);
  }
}

StepReport Dynamics::step(State& s, double h, const Loads& loads) const {
  if (!(h > 0) || !std::isfinite(h))
    throw InputError(fmt::format("beam dynamics: time step must be > 0 s, found {}", h));
  const Model& m = model();
  const int N = structure_.nodes();
  const DynamicsOptions& o = options_;
  const StepScheme c = step_scheme(o, h);
  const Eigen::VectorXd fext = structure_.external_forces(loads);
  const double L = structure_.length_scale();
  Eigen::VectorXd u = predictor(c, s, structure_.fixed());
  std::vector<Vec3> pi_n(N);
  for (int n = 0; n < N; ++n)
    pi_n[n] = s.nodes[n].R * m.nodes[n].inertia * s.nodes[n].R.transpose() * s.nodes[n].omega;

  StepResidual z;
  z.x.resize(N);
  z.R.resize(N);
  z.qdot.resize(structure_.dofs());
  z.inertial.resize(structure_.dofs());
  detail::Convergence conv;
  double previous = HUGE_VAL;
  const newton::Result result = newton::iterate(
      {1, o.max_iterations, true}, [&](int) { assemble(structure_, o, c, s, pi_n, u, fext, z); },
      [&](int it) {
        conv = detail::test(z.r, z.scale, structure_.fixed(), L, o.tolerance);
        log::debug("beam dynamics step {} iteration {}: residual {:.3e} at dof {}", s.step + 1,
                   it, conv.residual, conv.worst_dof);
        return detail::verdict(conv, previous);
      },
      [&](int) {
        return structure_.solve(z.K, -z.r, fmt::format("beam dynamics, step {} (t = {:.6g} s)",
                                                       s.step + 1, s.time + h));
      },
      [&](int, const Eigen::VectorXd& du) {
        correct(c, s, z.R, du, u);
        return detail::increment_verdict(du, L, 1e-15);
      });
  if (!result.converged)
    throw SolverError(fmt::format(
        "beam dynamics: Newton did not converge in step {} (t = {:.6g} s, h = {:.3g} s) after {} "
        "iterations; {}; reduce the time step", s.step + 1, s.time + h, h, o.max_iterations,
        detail::worst_residual(conv)));

  accept(c, m, pi_n, u, s);
  s.time += h;
  ++s.step;
  // The midpoint scheme carries no accelerations; evaluate them from the equations of motion at
  // the new state (used by predictors and by coupled codes).
  if (c.mid) initialize(s, loads);
  StepReport rep;
  rep.iterations = result.iterations;
  rep.residual = conv.residual;
  return rep;
}

}  // namespace flexfly::beam
