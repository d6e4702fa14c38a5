#pragma once
// Element-independent co-rotational kinematics of the flat triangle (Rankin & Nour-Omid 1988;
// Felippa & Haugen 2005): a frame that follows the element (origin at the centroid, x along edge
// 1-2, z along the normal) takes out the rigid motion, leaving small deformational DOFs on which
// the linear AT/DKT element acts. The internal force is the exact gradient of the element
// strain energy E = d^T K d / 2, so large rotations are exact and the incremental
// (updated) equilibrium of Eqs. 2.6-2.9 is met in the current configuration.
//
// Global DOFs per node: translation (3) and spatial spin (3): a node's rotation is updated as
// R <- exp(dw) R.
#include <array>

#include "flexfly/shell/element.hpp"

namespace flexfly::shell {

// What the co-rotational element keeps of its reference state.
struct CrReference {
  Mat3 frame0;                   // columns e1, e2, e3 of the reference element frame
  std::array<Vec3, 3> local0;    // reference node coordinates in that frame, about the centroid
  Mat18 stiffness;               // linear AT/DKT stiffness in local DOFs
};

// Frame of a triangle: e1 along x2 - x1, e3 along (x2 - x1) x (x3 - x1), e2 = e3 x e1.
Mat3 element_frame(const std::array<Vec3, 3>& x);

// Sets the reference frame and node coordinates of r for the triangle x; returns the nodes'
// in-plane coordinates, on which the linear element is built.
Tri2 set_reference_geometry(CrReference& r, const std::array<Vec3, 3>& x);

// Inverse of the left Jacobian of SO(3): d(log R) = J_l^{-1}(theta) * (spatial spin of dR).
Mat3 so3_left_jacobian_inverse(const Vec3& theta);

// Deformational DOFs d (local u v w tx ty tz per node) of the current configuration (positions
// x, node rotations R relative to the reference triads); J = dd/d(dx, dw) when asked.
void cr_deformation(const CrReference& ref, const std::array<Vec3, 3>& x,
                    const std::array<Mat3, 3>& rot, Vec18& d, Mat18* jac);

// Internal force (global components, 18) and, when tangent != nullptr, the consistent tangent:
// J^T K J plus the geometric part d(J^T)/dq * (K d), the latter analytic (derivatives of the
// element frame's spin matrix and of J_l^{-1}; see docs/shell.md, section 2).
void cr_internal_force(const CrReference& ref, const std::array<Vec3, 3>& x,
                       const std::array<Mat3, 3>& rot, Vec18& force, Mat18* tangent,
                       double* energy = nullptr);

// The same tangent with the geometric part by central differences of the analytic J (relative
// step 1e-5, truncation ~1e-10): the reference the analytic one is tested against
// (tests/corotational_test.cpp) and compared with in the benchmark.
void cr_internal_force_fd(const CrReference& ref, const std::array<Vec3, 3>& x,
                          const std::array<Mat3, 3>& rot, Vec18& force, Mat18* tangent);

}  // namespace flexfly::shell
