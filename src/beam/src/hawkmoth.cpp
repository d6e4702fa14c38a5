#include "flexfly/beam/hawkmoth.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "flexfly/beam/measures.hpp"
#include "flexfly/core/error.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::beam {

double body_length(const HawkmothBodyParams& p) {
  return p.head_length + p.thorax_length + p.joint_length + p.abdomen_length;
}

namespace {

void require_positive(double v, const char* key) {
  if (!(v > 0) || !std::isfinite(v))
    throw InputError(fmt::format("hawkmoth body: {} must be > 0, found {}", key, v));
}

// Rotary inertia about a node of a solid cylinder slice (radius r, length l, mass m) that ends
// at the node, axis along unit vector a.
Mat3 slice_inertia(double m, double r, double l, const Vec3& a) {
  const Mat3 P = Mat3::Identity() - a * a.transpose();
  return 0.5 * m * r * r * a * a.transpose() + m * (r * r / 4 + l * l / 3) * P;
}

// Every input is checked before anything is built.
void validate_params(const HawkmothBodyParams& p) {
  require_positive(p.head_mass, "head_mass");
  require_positive(p.thorax_mass, "thorax_mass");
  require_positive(p.abdomen_mass, "abdomen_mass");
  require_positive(p.wing_mass, "wing_mass");
  require_positive(p.head_length, "head_length");
  require_positive(p.thorax_length, "thorax_length");
  require_positive(p.joint_length, "joint_length");
  require_positive(p.abdomen_length, "abdomen_length");
  require_positive(p.head_radius, "head_radius");
  require_positive(p.thorax_radius, "thorax_radius");
  require_positive(p.joint_radius, "joint_radius");
  require_positive(p.abdomen_radius, "abdomen_radius");
  require_positive(p.wing_link_radius, "wing_link_radius");
  require_positive(p.E_j0, "E_j0 (joint Young's modulus, Pa)");
  require_positive(p.E_j2, "E_j2 (Young's modulus of the other elements, Pa)");
  if (!(p.poisson > -1 && p.poisson < 0.5))
    throw InputError(fmt::format("hawkmoth body: poisson must be in (-1, 0.5), found {}", p.poisson));
  if (p.head_elements < 1 || p.thorax_elements < 2 || p.abdomen_elements < 1)
    throw InputError(fmt::format("hawkmoth body: element counts must be head >= 1, thorax >= 2, "
                                 "abdomen >= 1, found {}, {}, {}", p.head_elements,
                                 p.thorax_elements, p.abdomen_elements));
  if (!(std::abs(p.abdominal_flexion) < std::numbers::pi / 2))
    throw InputError(fmt::format("hawkmoth body: abdominal_flexion must be within +-90 deg, found "
                                 "{} deg", p.abdominal_flexion / kDeg));
  if (!(p.wing_base_back >= 0 && p.wing_base_back <= p.thorax_length))
    throw InputError(fmt::format("hawkmoth body: wing_base_back must lie on the thorax [0, {}] m, "
                                 "found {}", p.thorax_length, p.wing_base_back));
}

double shear_modulus(const HawkmothBodyParams& p, double E) { return E / (2 * (1 + p.poisson)); }

// A part of the body axis: a solid cylinder divided into equal elements.
struct Part {
  double length, mass, radius;
  int elements;
  const char* name;
};
constexpr int kJointElements = 3;

std::array<Part, 4> body_parts(const HawkmothBodyParams& p) {
  const double abdomen_total = p.joint_length + p.abdomen_length;
  return {{{p.head_length, p.head_mass, p.head_radius, p.head_elements, "head"},
           {p.thorax_length, p.thorax_mass, p.thorax_radius, p.thorax_elements, "thorax"},
           {p.joint_length, p.abdomen_mass * p.joint_length / abdomen_total, p.joint_radius,
            kJointElements, "joint"},
           {p.abdomen_length, p.abdomen_mass * p.abdomen_length / abdomen_total, p.abdomen_radius,
            p.abdomen_elements, "abdomen"}}};
}

// The body while it is built: nodes in the body frame with their lumped masses and inertias.
struct Lumped {
  std::vector<Vec3> x{Vec3::Zero()};
  std::vector<double> mass;
  std::vector<Mat3> inertia;
};

// Axis nodes in the body frame, from the head's front (x_b = 0) backwards, then the static
// abdominal flexion: everything behind the middle of the middle joint element turns about y_b
// (positive lifts the tip dorsally). Returns the part of each axis element.
std::vector<int> place_axis(const HawkmothBodyParams& p, const std::array<Part, 4>& parts,
                            HawkmothBody& body, Lumped& b) {
  std::vector<Vec3>& x = b.x;
  std::vector<int> part_of_element;
  double s = 0;
  for (int k = 0; k < 4; ++k) {
    for (int e = 1; e <= parts[k].elements; ++e) {
      x.push_back(Vec3(-(s + parts[k].length * e / parts[k].elements), 0, 0));
      part_of_element.push_back(k);
    }
    s += parts[k].length;
  }
  body.head_front = 0;
  body.thorax_front = p.head_elements;
  body.thorax_rear = p.head_elements + p.thorax_elements;
  body.abdomen_front = body.thorax_rear + kJointElements;
  body.abdomen_tip = static_cast<int>(x.size()) - 1;

  const int j1 = body.thorax_rear + 1, j2 = body.thorax_rear + 2;
  const Vec3 pivot = 0.5 * (x[j1] + x[j2]);
  const Mat3 flex = rot_y(p.abdominal_flexion);
  for (std::size_t k = j2; k < x.size(); ++k) x[k] = pivot + flex * (x[k] - pivot);
  return part_of_element;
}

// Elements and lumped masses: each element carries its part's line density; half its mass (and
// the rotary inertia of that half as a solid cylinder slice) goes to each end.
void add_axis_elements(const HawkmothBodyParams& p, const std::array<Part, 4>& parts,
                       const std::vector<int>& part_of_element, HawkmothBody& body, Lumped& b) {
  const std::vector<Vec3>& x = b.x;
  const int n_axis = static_cast<int>(x.size());
  b.mass.assign(n_axis + 2, 0.0);
  b.inertia.assign(n_axis + 2, Mat3::Zero());
  for (int e = 0; e + 1 < n_axis; ++e) {
    const Part& part = parts[part_of_element[e]];
    const Vec3 d = x[e + 1] - x[e];
    const double l = d.norm();
    const double half = 0.5 * part.mass / part.elements;
    for (int node : {e, e + 1}) {
      b.mass[node] += half;
      b.inertia[node] += slice_inertia(half, part.radius, l / 2, d / l);
    }
    Element el;
    el.i = e;
    el.j = e + 1;
    double E = p.E_j2;
    std::string name = part.name;
    const int joint_index = e - body.thorax_rear;
    if (joint_index >= 0 && joint_index < kJointElements) {
      E = joint_index == 1 ? p.E_j0 : 2 * p.E_j0;
      name = joint_index == 1 ? "joint E_j0" : "joint E_j1";
      body.joint_elements[joint_index] = e;
    }
    el.section = circular_section(E, shear_modulus(p, E), part.radius);
    el.x_axis = Vec3::UnitY();
    el.name = name;
    body.model.elements.push_back(el);
  }
}

// Wing-base nodes, tied to the nearest thorax node by stiff elements.
void add_wing_bases(const HawkmothBodyParams& p, HawkmothBody& body, Lumped& b) {
  std::vector<Vec3>& x = b.x;
  const double xw = x[body.thorax_front].x() - p.wing_base_back;
  int anchor = body.thorax_front;
  for (int k = body.thorax_front; k <= body.thorax_rear; ++k)
    if (std::abs(x[k].x() - xw) < std::abs(x[anchor].x() - xw)) anchor = k;
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? p.wing_base_lateral : -p.wing_base_lateral;
    x.push_back(Vec3(xw, y, p.wing_base_dorsal));
    const int node = static_cast<int>(x.size()) - 1;
    body.wing_base[side] = node;
    body.wing_anchor[side] = anchor;
    b.mass[node] = p.wing_mass;
    // A small regularising rotary inertia (a 1 mm sphere of the wing's mass): the wing's own
    // inertia enters through its inertial reaction (wing_loads.hpp).
    b.inertia[node] = 0.4 * p.wing_mass * 1e-6 * Mat3::Identity();
    Element el;
    el.i = anchor;
    el.j = node;
    el.section = circular_section(p.E_j2, shear_modulus(p, p.E_j2), p.wing_link_radius);
    el.x_axis = Vec3::UnitX();
    el.name = side == 0 ? "left wing-base link" : "right wing-base link";
    body.model.elements.push_back(el);
  }
}

// Pitches the body up by the thoracic angle and puts its centre of mass where asked.
void place_body(const HawkmothBodyParams& p, const Lumped& b, HawkmothBody& body) {
  const std::vector<Vec3>& x = b.x;
  Model& m = body.model;
  body.body_rotation = rot_y(-p.thoracic_angle);
  double total = 0;
  Vec3 com = Vec3::Zero();
  for (std::size_t k = 0; k < x.size(); ++k) {
    total += b.mass[k];
    com += b.mass[k] * (body.body_rotation * x[k]);
  }
  com /= total;
  for (std::size_t k = 0; k < x.size(); ++k) {
    Node node;
    node.position = body.body_rotation * x[k] - com + p.com_position;
    node.mass = b.mass[k];
    node.inertia = body.body_rotation * b.inertia[k] * body.body_rotation.transpose();
    m.nodes.push_back(node);
  }
  for (Element& el : m.elements) el.x_axis = body.body_rotation * el.x_axis;
}

}  // namespace

HawkmothBody build_hawkmoth_body(const HawkmothBodyParams& p) {
  validate_params(p);
  HawkmothBody body;
  body.params = p;
  const std::array<Part, 4> parts = body_parts(p);
  Lumped b;
  const std::vector<int> part_of_element = place_axis(p, parts, body, b);
  add_axis_elements(p, parts, part_of_element, body, b);
  add_wing_bases(p, body, b);
  place_body(p, b, body);
  validate(body.model, true);
  return body;
}

Mat3 body_frame(const HawkmothBody& b, const State& s) {
  const Vec3 xb = (s.nodes[b.thorax_front].x - s.nodes[b.thorax_rear].x).normalized();
  const Vec3 lateral = s.nodes[b.thorax_front].R * (b.body_rotation * Vec3::UnitY());
  const Vec3 yb = (lateral - lateral.dot(xb) * xb).normalized();
  Mat3 F;
  F.col(0) = xb;
  F.col(1) = yb;
  F.col(2) = xb.cross(yb);
  return F;
}

double thoracic_angle(const HawkmothBody& b, const State& s) {
  const Vec3 a = s.nodes[b.thorax_front].x - s.nodes[b.thorax_rear].x;
  return std::atan2(a.z(), std::hypot(a.x(), a.y()));
}

double abdominal_angle(const HawkmothBody& b, const State& s) {
  const Vec3 t = (s.nodes[b.thorax_rear].x - s.nodes[b.thorax_front].x).normalized();
  const Vec3 a = (s.nodes[b.abdomen_tip].x - s.nodes[b.abdomen_front].x).normalized();
  const Vec3 y = body_frame(b, s).col(1);
  return std::atan2(t.cross(a).dot(y), t.dot(a));
}

Vec3 body_com(const HawkmothBody& b, const State& s) { return centre_of_mass(b.model, s); }

}  // namespace flexfly::beam
