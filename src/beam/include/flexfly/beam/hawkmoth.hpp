#pragma once
// Beam model of a hawkmoth body (thesis 4.2.3, Fig. 4.5, Table 4.1): 43 nodes, a chain of beam
// elements along the body axis through head, thorax, three joint elements and abdomen, and two
// wing-base nodes tied to the thorax by stiff elements.
//
// Frames: global X forward, Y left, Z up (gravity -Z). Body frame: x_b forward along the thorax
// axis, y_b to the left, z_b dorsal. The built body is pitched nose-up by the thoracic angle
// (rotation about -Y) and placed with its centre of mass at `com_position`.
//
// Lengths and radii: the thesis gives none. The defaults are ASSUMED values for an adult Manduca
// sexta of about 45 mm body length, the same as model/body.hpp (head 6, thorax 13, abdomen 26 mm
// with the joint; diameters 6, 10, 9 mm); they are NOT taken from a measured table and should be
// replaced by measured values (every one is an input).
#include <array>

#include "flexfly/beam/state.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::beam {

struct HawkmothBodyParams {
  // Masses, kg (Table 4.1 as decoded in the design notes: measurements of Hedrick & Daniel 2006).
  double head_mass = 107e-6;
  double thorax_mass = 596e-6;
  double abdomen_mass = 818e-6;   // includes the joint region
  double wing_mass = 35e-6;       // each wing, lumped at its wing-base node

  // Lengths along the body axis, m (estimates, see above).
  double head_length = 6e-3;
  double thorax_length = 13e-3;
  double joint_length = 3e-3;     // the three joint elements between thorax and abdomen
  double abdomen_length = 23e-3;  // behind the joint

  // Radii of the (circular) body sections, m: stiffness of the joint elements and rotary inertia
  // of the nodal masses (solid cylinder slices).
  double head_radius = 3.0e-3;
  double thorax_radius = 5.0e-3;
  double joint_radius = 2.5e-3;
  double abdomen_radius = 4.5e-3;

  // Elements per part. Defaults give the thesis's 43 nodes: 4 + 12 + 3 + 21 = 40 axis elements,
  // 41 axis nodes, and the two wing-base nodes.
  int head_elements = 4;
  int thorax_elements = 12;
  int abdomen_elements = 21;

  // Young's moduli, Pa: E_j0 (middle joint element), E_j1 = 2 E_j0 (its neighbours), E_j2 every
  // other element. The thesis's rigid body is E_j0 = E_j2 = 1.0e5 MPa; flexible bodies use
  // E_j0 in {0.025, 0.030, 0.045, 0.1} MPa.
  double E_j0 = 1.0e11;
  double E_j2 = 1.0e11;
  double poisson = 0.3;           // G = E / (2 (1 + nu))

  // Wing-base (pivot) nodes in the body frame relative to the thorax's front node, m:
  // x back from the front (positive = behind), y half-span offset (left +, right -), z dorsal.
  double wing_base_back = 4.0e-3;
  double wing_base_lateral = 3.5e-3;
  double wing_base_dorsal = 2.5e-3;
  double wing_link_radius = 1.5e-3;  // section of the stiff elements tying them to the thorax

  // Pose: thoracic angle from the horizon (nose up), static abdominal flexion (active flexion,
  // +-15 deg in the thesis; + raises the abdomen tip dorsally), centre-of-mass position.
  double thoracic_angle = 40.0 * kDeg;
  double abdominal_flexion = 0;
  Vec3 com_position = Vec3::Zero();
};

struct HawkmothBody {
  Model model;
  HawkmothBodyParams params;
  int head_front = 0;
  int thorax_front = 0, thorax_rear = 0;    // thorax axis: rear -> front
  int abdomen_front = 0, abdomen_tip = 0;   // abdomen axis: front -> tip
  std::array<int, 2> wing_base{};           // left (+y_b), right (-y_b)
  std::array<int, 2> wing_anchor{};         // thorax nodes they are tied to
  std::array<int, 3> joint_elements{};      // E_j1, E_j0, E_j1
  Mat3 body_rotation = Mat3::Identity();    // body frame -> global at build time
};

// Throws InputError naming the parameter (e.g. E_j0 <= 0, a non-positive mass or length).
HawkmothBody build_hawkmoth_body(const HawkmothBodyParams& params);

// Outputs (Fig. 4.5C): thoracic angle of the thorax axis from the horizontal plane (nose up
// positive), abdominal angle between abdomen and thorax axes (positive = abdomen tip dorsal, the
// sign taken about the thorax node's lateral axis), centre of mass (Eq. 4.4).
double thoracic_angle(const HawkmothBody& body, const State& s);
double abdominal_angle(const HawkmothBody& body, const State& s);
Vec3 body_com(const HawkmothBody& body, const State& s);
// Body frame now: x_b along the thorax axis, y_b the thorax node's lateral axis made normal.
Mat3 body_frame(const HawkmothBody& body, const State& s);
double body_length(const HawkmothBodyParams& p);

}  // namespace flexfly::beam
