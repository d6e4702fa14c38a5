#include "flexfly/beam/measures.hpp"

#include <Eigen/Cholesky>

namespace flexfly::beam {

double total_mass(const Model& m) {
  double t = 0;
  for (const Node& n : m.nodes) t += n.mass;
  return t;
}

Vec3 centre_of_mass(const Model& m, const State& s) {
  Vec3 c = Vec3::Zero();
  for (std::size_t k = 0; k < m.nodes.size(); ++k) c += m.nodes[k].mass * s.nodes[k].x;
  return c / total_mass(m);
}

Vec3 centre_of_mass_velocity(const Model& m, const State& s) {
  return linear_momentum(m, s) / total_mass(m);
}

namespace {
Mat3 spatial_inertia(const Node& n, const NodeState& s) { return s.R * n.inertia * s.R.transpose(); }
}  // namespace

Mat3 inertia_about_com(const Model& m, const State& s) {
  const Vec3 c = centre_of_mass(m, s);
  Mat3 I = Mat3::Zero();
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    const Vec3 r = s.nodes[k].x - c;
    I += m.nodes[k].mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose()) +
         spatial_inertia(m.nodes[k], s.nodes[k]);
  }
  return I;
}

Vec3 linear_momentum(const Model& m, const State& s) {
  Vec3 p = Vec3::Zero();
  for (std::size_t k = 0; k < m.nodes.size(); ++k) p += m.nodes[k].mass * s.nodes[k].v;
  return p;
}

Vec3 angular_momentum(const Model& m, const State& s) {
  Vec3 L = Vec3::Zero();
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    const NodeState& n = s.nodes[k];
    L += n.x.cross(m.nodes[k].mass * n.v) + spatial_inertia(m.nodes[k], n) * n.omega;
  }
  return L;
}

double kinetic_energy(const Model& m, const State& s) {
  double T = 0;
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    const NodeState& n = s.nodes[k];
    T += 0.5 * m.nodes[k].mass * n.v.squaredNorm() +
         0.5 * n.omega.dot(spatial_inertia(m.nodes[k], n) * n.omega);
  }
  return T;
}

Vec3 RigidMotion::point_velocity(const Vec3& x) const {
  return com_velocity + omega.cross(x - com);
}

Vec3 RigidMotion::point_acceleration(const Vec3& x) const {
  const Vec3 r = x - com;
  return com_acceleration + alpha.cross(r) + omega.cross(omega.cross(r));
}

RigidMotion rigid_motion(const Model& m, const State& s, const Loads& loads) {
  RigidMotion out;
  const double mass = total_mass(m);
  out.com = centre_of_mass(m, s);
  out.com_velocity = centre_of_mass_velocity(m, s);
  out.inertia = inertia_about_com(m, s);
  Vec3 F = Vec3::Zero(), M = Vec3::Zero(), H = Vec3::Zero();
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    const NodeState& n = s.nodes[k];
    const Vec3 r = n.x - out.com;
    Vec3 f = m.nodes[k].mass * loads.gravity;
    if (!loads.force.empty()) f += loads.force[k];
    F += f;
    M += r.cross(f);
    if (!loads.moment.empty()) M += loads.moment[k];
    H += r.cross(m.nodes[k].mass * (n.v - out.com_velocity)) +
         n.R * m.nodes[k].inertia * n.R.transpose() * n.omega;
  }
  const Eigen::LDLT<Mat3> I(out.inertia);
  out.omega = I.solve(H);
  out.alpha = I.solve(M - out.omega.cross(H));
  out.com_acceleration = F / mass;
  return out;
}

}  // namespace flexfly::beam
