#include "flexfly/beam/model.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "flexfly/core/error.hpp"

namespace flexfly::beam {

Section circular_section(double E, double G, double r) {
  Section s;
  s.E = E;
  s.G = G;
  s.A = std::numbers::pi * r * r;
  s.Ix = s.Iy = std::numbers::pi * std::pow(r, 4) / 4;
  s.J = 2 * s.Ix;
  return s;
}

Section rectangular_section(double E, double G, double b, double h) {
  Section s;
  s.E = E;
  s.G = G;
  s.A = b * h;
  s.Ix = b * h * h * h / 12;  // bending about x: depth h along y
  s.Iy = h * b * b * b / 12;
  const double w = std::max(b, h), t = std::min(b, h);
  s.J = w * t * t * t * (1.0 / 3 - 0.21 * (t / w) * (1 - std::pow(t / w, 4) / 12));
  return s;
}

void validate(const Model& m, bool dynamic) {
  const int n = static_cast<int>(m.nodes.size());
  if (n < 2) throw InputError(fmt::format("beam model: needs at least 2 nodes, found {}", n));
  for (std::size_t k = 0; k < m.elements.size(); ++k) {
    const Element& e = m.elements[k];
    const std::string name = e.name.empty() ? "" : " (" + e.name + ")";
    if (e.i < 0 || e.i >= n || e.j < 0 || e.j >= n || e.i == e.j)
      throw InputError(fmt::format("beam model: element {}{}: node indices must be two distinct "
                                   "nodes in [0, {}), found {} and {}", k, name, n, e.i, e.j));
    const double l = (m.nodes[e.j].position - m.nodes[e.i].position).norm();
    if (!(l > 0))
      throw InputError(fmt::format("beam model: element {}{} (nodes {}-{}): zero length; "
                                   "expected nodes at distinct positions", k, name, e.i, e.j));
    const Section& s = e.section;
    auto positive = [&](double v, const char* what) {
      if (!(v > 0) || !std::isfinite(v))
        throw InputError(fmt::format("beam model: element {}{} (nodes {}-{}): {} must be > 0, "
                                     "found {}", k, name, e.i, e.j, what, v));
    };
    positive(s.E, "Young's modulus E");
    positive(s.G, "shear modulus G");
    positive(s.A, "area A");
    positive(s.Ix, "second moment Ix");
    positive(s.Iy, "second moment Iy");
    positive(s.J, "torsion constant J");
  }
  for (const Support& s : m.supports)
    if (s.node < 0 || s.node >= n)
      throw InputError(fmt::format("beam model: support on node {}: no such node (0..{})", s.node,
                                   n - 1));
  if (!dynamic) return;
  for (int k = 0; k < n; ++k) {
    const Node& node = m.nodes[k];
    if (!(node.mass > 0) || !std::isfinite(node.mass))
      throw InputError(fmt::format("beam model: node {}: mass must be > 0 kg for dynamics, found "
                                   "{} (a massless node has no equation of motion)", k, node.mass));
    const Mat3& J = node.inertia;
    const bool symmetric = (J - J.transpose()).norm() <= 1e-12 * J.norm();
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (J + J.transpose()));
    if (!symmetric || !(eig.eigenvalues().minCoeff() > 0))
      throw InputError(fmt::format("beam model: node {}: rotary inertia must be symmetric positive "
                                   "definite, found eigenvalues ({:.3g}, {:.3g}, {:.3g}) kg m^2", k,
                                   eig.eigenvalues()(0), eig.eigenvalues()(1),
                                   eig.eigenvalues()(2)));
  }
}

void lump_element_masses(Model& m, double rho) {
  for (const Element& e : m.elements) {
    const Vec3 d = m.nodes[e.j].position - m.nodes[e.i].position;
    const double l = d.norm();
    const Vec3 z = d / l;
    const double half = rho * e.section.A * l / 2;
    // Half an element (length l/2) as a prism: sectional inertia rho I (l/2) about the axis
    // directions, plus m (l/2)^2 / 3 about axes normal to it through its end (the node).
    const Mat3 P = Mat3::Identity() - z * z.transpose();
    const double polar = rho * (e.section.Ix + e.section.Iy) * l / 2;
    const double transverse = 0.5 * polar + half * l * l / 12;
    const Mat3 J = polar * z * z.transpose() + transverse * P;
    for (int node : {e.i, e.j}) {
      m.nodes[node].mass += half;
      m.nodes[node].inertia += J;
    }
  }
}

int add_line(Model& m, const Vec3& a, const Vec3& b, int n, const Section& s, const Vec3& x_axis) {
  const int first = static_cast<int>(m.nodes.size());
  for (int k = 0; k <= n; ++k) {
    Node node;
    node.position = a + (b - a) * (static_cast<double>(k) / n);
    m.nodes.push_back(node);
  }
  for (int k = 0; k < n; ++k) {
    Element e;
    e.i = first + k;
    e.j = first + k + 1;
    e.section = s;
    e.x_axis = x_axis;
    m.elements.push_back(e);
  }
  return first;
}

}  // namespace flexfly::beam
