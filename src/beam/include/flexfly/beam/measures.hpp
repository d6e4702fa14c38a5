#pragma once
// Whole-body quantities of a beam model in a state: mass, centre of mass (Eq. 4.4), inertia
// tensor, momenta and energies.
#include "flexfly/beam/state.hpp"

namespace flexfly::beam {

double total_mass(const Model& m);
// Eq. 4.4: x_G = sum m_i x_i / sum m_i.
Vec3 centre_of_mass(const Model& m, const State& s);
Vec3 centre_of_mass_velocity(const Model& m, const State& s);
// Inertia tensor about the centre of mass, global axes: point masses plus the nodal rotary
// inertia carried by each node's rotation.
Mat3 inertia_about_com(const Model& m, const State& s);
Vec3 linear_momentum(const Model& m, const State& s);
// About the global origin: sum x_i x m_i v_i + R_i J_i R_i^T omega_i.
Vec3 angular_momentum(const Model& m, const State& s);
double kinetic_energy(const Model& m, const State& s);

// The body's motion seen as rigid: centre of mass, its velocity, angular velocity from the
// angular momentum about the CoM (omega = I^-1 H), and, from the resultant of `loads` (external
// forces, moments and gravity; internal forces cancel), the CoM acceleration F/m (exact) and
// the angular acceleration I^-1 (M - omega x H) (exact for a rigid body).
struct RigidMotion {
  Vec3 com = Vec3::Zero(), com_velocity = Vec3::Zero(), com_acceleration = Vec3::Zero();
  Vec3 omega = Vec3::Zero(), alpha = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();  // about the CoM, global axes
  // Velocity and acceleration of the body point now at x.
  Vec3 point_velocity(const Vec3& x) const;
  Vec3 point_acceleration(const Vec3& x) const;
};
RigidMotion rigid_motion(const Model& m, const State& s, const Loads& loads);

}  // namespace flexfly::beam
