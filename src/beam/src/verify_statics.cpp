// Large-rotation statics of a cantilever.
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "flexfly/beam/static_solver.hpp"
#include "flexfly/beam/verify.hpp"

namespace flexfly::beam {

std::vector<CheckResult> verify_circle(bool full) {
  // A straight cantilever under the end moment M = 2 pi EI / L bends into a full circle: the
  // curvature M / EI = 2 pi / L closes the beam onto its root (Euler's elastica; e.g. Simo &
  // Vu-Quoc 1986, CMAME 58:79-116, Sect. 7.1; Bathe, Finite Element Procedures, 2014, Ex. 6.x).
  const int n = full ? 40 : 20;
  const double L = 1.0, b = 0.01;
  Model m;
  const Section s = rectangular_section(1e7, 5e6, b, b);
  add_line(m, Vec3::Zero(), Vec3(L, 0, 0), n, s, Vec3::UnitZ());
  m.supports.push_back(Support{0});
  const Structure st(m, false);
  State state = initial_state(st.model());
  Loads loads = Loads::none(m.nodes.size());
  const double EI = s.E * s.Iy;
  loads.moment[n] = Vec3(0, -2 * std::numbers::pi * EI / L, 0);
  StaticOptions o;
  o.load_steps = full ? 40 : 20;
  const StaticReport rep = solve_static(st, state, loads, o);
  const double gap = (state.nodes[n].x - state.nodes[0].x).norm() / L;
  // The tip's rotation must be one full turn about y.
  const double tip_turn = (state.nodes[n].R - Mat3::Identity()).norm();
  const std::string note = fmt::format("{} elements, {} load steps, {} Newton iterations", n,
                                       o.load_steps, rep.iterations);
  return {check_max("beam.circle.tip_gap_over_L", gap, 0.01,
                    "Euler elastica: end moment 2 pi EI/L closes a cantilever into a circle "
                    "(Simo & Vu-Quoc 1986, CMAME 58:79)", note),
          check_max("beam.circle.tip_rotation_defect", tip_turn, 1e-6,
                    "exact: the tip triad turns by 2 pi, back to the identity", note)};
}

std::vector<CheckResult> verify_bend45(bool full) {
  // Bathe & Bolourchi (1979), IJNME 14:961-986: a 45-degree bend of radius 100 in the X-Y plane,
  // clamped at one end, tip load 600 out of plane; E = 1e7, nu = 0, 1 x 1 section, GJ = 8.333e5.
  // Converged reference tip displacement (tangent X, in-plane normal Y, load direction Z):
  // (-23.7, -13.5, 53.4), BeamDyn, Wang, Sprague, Jonkman & Johnson 2015, NREL/CP-5000-63165
  // (Bathe & Bolourchi's 8-element result: (-23.5, -13.4, 53.4)).
  const int n = full ? 32 : 16;
  const double Rb = 100;
  Section s = rectangular_section(1e7, 5e6, 1, 1);
  s.J = 1.0 / 6;  // GJ = 8.333e5 as in the reference data set
  Model m;
  for (int k = 0; k <= n; ++k) {
    const double phi = std::numbers::pi / 4 * k / n;
    Node node;
    node.position = Vec3(Rb * std::sin(phi), Rb * (1 - std::cos(phi)), 0);
    m.nodes.push_back(node);
  }
  for (int k = 0; k < n; ++k) {
    Element e;
    e.i = k;
    e.j = k + 1;
    e.section = s;
    e.x_axis = Vec3::UnitZ();
    m.elements.push_back(e);
  }
  m.supports.push_back(Support{0});
  const Structure st(m, false);
  State state = initial_state(st.model());
  Loads loads = Loads::none(m.nodes.size());
  loads.force[n] = Vec3(0, 0, 600);
  StaticOptions o;
  o.load_steps = full ? 20 : 10;
  const StaticReport rep = solve_static(st, state, loads, o);
  const Vec3 u = state.nodes[n].x - m.nodes[n].position;
  const Vec3 ref(-23.7, -13.5, 53.4);
  const std::string src =
      "Bathe & Bolourchi 1979 (IJNME 14:961) 45-deg bend, converged tip displacement "
      "(-23.7,-13.5,53.4) of Wang et al. 2015 (BeamDyn, NREL/CP-5000-63165)";
  const std::string note = fmt::format("{} elements, {} load steps, {} iterations; u = ({:.2f}, "
                                       "{:.2f}, {:.2f})", n, o.load_steps, rep.iterations, u.x(),
                                       u.y(), u.z());
  return {check_max("beam.bend45.tip_displacement_error", (u - ref).norm() / ref.norm(), 0.02, src,
                    note),
          check_rel("beam.bend45.tip_u_z", u.z(), ref.z(), 0.02, src, note),
          check_rel("beam.bend45.tip_u_x", u.x(), ref.x(), 0.02, src, note),
          check_rel("beam.bend45.tip_u_y", u.y(), ref.y(), 0.02, src, note)};
}

}  // namespace flexfly::beam
