#pragma once
// Rigid body of the hawkmoth: head, thorax and abdomen as solid ellipsoids of revolution along
// the body axis x_b (x_b forward, y_b left, z_b up), touching end to end, origin at the thorax
// centre. Masses from Table 4.1 as decoded in design notes 3 (1591 mg in all = head 107 + thorax
// 596 + abdomen 818 + two wings of 35 mg).
//
// Segment lengths and diameters: the thesis does not give them (design notes 3). The defaults are
// ASSUMED values of an adult Manduca sexta of about 45 mm body length (head 6, thorax 13,
// abdomen 26 mm); they give densities of 0.7-1.0 mg/mm^3. They are inputs: replace them with
// measured values when a cited source is at hand.
#include <string>
#include <vector>

#include "flexfly/core/rotation.hpp"

namespace flexfly::model {

struct SegmentParams {
  std::string name;
  double mass = 0;      // kg, > 0
  double length = 0;    // m, > 0: extent along x_b
  double diameter = 0;  // m, > 0: extent across x_b
};

struct BodyParams {
  SegmentParams head{"head", 107e-6, 6.0e-3, 6.0e-3};
  SegmentParams thorax{"thorax", 596e-6, 13.0e-3, 10.0e-3};
  SegmentParams abdomen{"abdomen", 818e-6, 26.0e-3, 9.0e-3};
  double wing_mass = 35e-6;  // kg per wing, >= 0 (carried by the wings, not the body segments)
};

struct Segment {
  std::string name;
  double mass = 0;         // kg
  double length = 0, diameter = 0;  // m
  Vec3 centre = Vec3::Zero();       // body frame (m)
  Mat3 inertia = Mat3::Zero();      // about its own centre, body axes (kg m^2)
};

struct BodyModel {
  std::vector<Segment> segments;  // head, thorax, abdomen
  double mass = 0;                // body segments only (kg)
  double total_mass = 0;          // body + two wings (kg)
  Vec3 com = Vec3::Zero();        // centre of mass of the segments, body frame (m)
  Mat3 inertia = Mat3::Zero();    // segments' inertia tensor about com, body axes (kg m^2)
  double length = 0;              // head tip to abdomen tip (m)
};

// Throws InputError naming the segment and quantity when a mass or size is not positive.
BodyModel make_body(const BodyParams& p = {});

// Solid ellipsoid of revolution about x: I_xx = m d^2/10, I_yy = I_zz = m (l^2 + d^2)/20.
Mat3 ellipsoid_inertia(double mass, double length, double diameter);

}  // namespace flexfly::model
