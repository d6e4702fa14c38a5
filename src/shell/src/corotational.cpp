#include "flexfly/shell/corotational.hpp"

#include <cmath>

namespace flexfly::shell {

Mat3 element_frame(const std::array<Vec3, 3>& x) {
  const Vec3 e1 = (x[1] - x[0]).normalized();
  const Vec3 e3 = (x[1] - x[0]).cross(x[2] - x[0]).normalized();
  Mat3 t;
  t.col(0) = e1;
  t.col(1) = e3.cross(e1);
  t.col(2) = e3;
  return t;
}

Tri2 set_reference_geometry(CrReference& r, const std::array<Vec3, 3>& x) {
  r.frame0 = element_frame(x);
  const Vec3 xc = (x[0] + x[1] + x[2]) / 3;
  Tri2 xy;
  for (int i = 0; i < 3; ++i) {
    r.local0[i] = r.frame0.transpose() * (x[i] - xc);
    xy[i] = r.local0[i].head<2>();
  }
  return xy;
}

Mat3 so3_left_jacobian_inverse(const Vec3& theta) {
  const double a = theta.norm();
  const Mat3 k = skew(theta);
  // (1 - (a/2) cot(a/2)) / a^2, with its series 1/12 + a^2/720 near zero.
  const double c = a < 1e-4 ? 1.0 / 12 + a * a / 720
                            : (1 - 0.5 * a * std::cos(0.5 * a) / std::sin(0.5 * a)) / (a * a);
  return Mat3::Identity() - 0.5 * k + c * k * k;
}

namespace {

using Mat39 = Eigen::Matrix<double, 3, 9>;

// Everything J is made of, for the current configuration.
struct Kinematics {
  Mat3 t;                       // element frame (columns e1, e2, e3)
  std::array<Vec3, 3> rl, th;   // local node coordinates about the centroid, local rotations
  std::array<Mat3, 3> jinv;     // J_l^{-1}(th_i)
  Mat39 g;                      // spin of the frame, local components, per node translation
};

// The layout of the spin matrix (and of its derivatives) from its pieces: rows 1 and 2 from
// the coefficients of x31 and x21, row 3 from e2 / l12.
Mat39 spin_layout(const Vec3& pa, const Vec3& qa, const Vec3& pb, const Vec3& qb,
                  const Vec3& e2l) {
  Mat39 g = Mat39::Zero();
  g.block<1, 3>(0, 0) = (pa + qa).transpose();
  g.block<1, 3>(0, 3) = -pa.transpose();
  g.block<1, 3>(0, 6) = -qa.transpose();
  g.block<1, 3>(1, 0) = -(pb + qb).transpose();
  g.block<1, 3>(1, 3) = pb.transpose();
  g.block<1, 3>(1, 6) = qb.transpose();
  g.block<1, 3>(2, 0) = -e2l.transpose();
  g.block<1, 3>(2, 3) = e2l.transpose();
  return g;
}

// Spin matrix g: (local) angular velocity of the element frame = g * (dx1, dx2, dx3).
Mat39 spin_matrix(const std::array<Vec3, 3>& x, const Mat3& t) {
  const Vec3 e1 = t.col(0), e2 = t.col(1);
  const Vec3 x21 = x[1] - x[0], x31 = x[2] - x[0];
  const double twoa = x21.cross(x31).norm(), l12 = x21.norm();
  const Vec3 pa = x31.cross(e2) / twoa, qa = e2.cross(x21) / twoa;
  const Vec3 pb = x31.cross(e1) / twoa, qb = e1.cross(x21) / twoa;
  return spin_layout(pa, qa, pb, qb, e2 / l12);
}

// Derivative of the spin matrix along a unit translation of node n in direction k: the
// product rule through e1 = x21/|x21|, e3 = n/|n| (n = x21 x x31, |n| = 2A), e2 = e3 x e1.
Mat39 spin_matrix_derivative(const std::array<Vec3, 3>& x, const Mat3& t, int n, int k) {
  std::array<Vec3, 3> dx = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  dx[n](k) = 1;
  const Vec3 e1 = t.col(0), e2 = t.col(1), e3 = t.col(2);
  const Vec3 x21 = x[1] - x[0], x31 = x[2] - x[0];
  const Vec3 d21 = dx[1] - dx[0], d31 = dx[2] - dx[0];
  const double twoa = x21.cross(x31).norm(), l12 = x21.norm();
  const double dl = e1.dot(d21);
  const Vec3 de1 = (d21 - e1 * dl) / l12;
  const Vec3 dn = d21.cross(x31) + x21.cross(d31);
  const double dtwoa = e3.dot(dn);
  const Vec3 de3 = (dn - e3 * dtwoa) / twoa;
  const Vec3 de2 = de3.cross(e1) + e3.cross(de1);
  const double r = dtwoa / twoa;
  const Vec3 pa = x31.cross(e2) / twoa, qa = e2.cross(x21) / twoa;
  const Vec3 pb = x31.cross(e1) / twoa, qb = e1.cross(x21) / twoa;
  const Vec3 dpa = (d31.cross(e2) + x31.cross(de2)) / twoa - r * pa;
  const Vec3 dqa = (de2.cross(x21) + e2.cross(d21)) / twoa - r * qa;
  const Vec3 dpb = (d31.cross(e1) + x31.cross(de1)) / twoa - r * pb;
  const Vec3 dqb = (de1.cross(x21) + e1.cross(d21)) / twoa - r * qb;
  const Vec3 de2l = de2 / l12 - e2 * (dl / (l12 * l12));
  return spin_layout(dpa, dqa, dpb, dqb, de2l);
}

// Directional derivative of J_l^{-1}(theta) = I - K/2 + c(a) K^2 (K = [theta]x, a = |theta|)
// along dtheta: -dK/2 + (c'(a)/a)(theta . dtheta) K^2 + c (dK K + K dK).
Mat3 jinv_derivative(const Vec3& th, const Vec3& dth) {
  const double a = th.norm();
  const Mat3 k = skew(th), dk = skew(dth);
  double c, cpa;  // c(a) and c'(a)/a
  if (a < 1e-2) {
    // Series of c = (1 - (a/2) cot(a/2)) / a^2 = 1/12 + a^2/720 + a^4/30240 + ...
    c = 1.0 / 12 + a * a / 720 + a * a * a * a / 30240;
    cpa = 1.0 / 360 + a * a / 7560;
  } else {
    const double s = std::sin(0.5 * a), co = std::cos(0.5 * a);
    const double h = 1 - 0.5 * a * co / s;       // c = h / a^2
    const double hp = -0.5 * co / s + 0.25 * a / (s * s);
    c = h / (a * a);
    cpa = hp / (a * a * a) - 2 * h / (a * a * a * a);
  }
  return -0.5 * dk + cpa * th.dot(dth) * k * k + c * (dk * k + k * dk);
}

Kinematics kinematics(const CrReference& ref, const std::array<Vec3, 3>& x,
                      const std::array<Mat3, 3>& rot) {
  Kinematics kin;
  kin.t = element_frame(x);
  const Vec3 xc = (x[0] + x[1] + x[2]) / 3;
  for (int i = 0; i < 3; ++i) {
    kin.rl[i] = kin.t.transpose() * (x[i] - xc);
    kin.th[i] = log_so3(kin.t.transpose() * rot[i] * ref.frame0);
    kin.jinv[i] = so3_left_jacobian_inverse(kin.th[i]);
  }
  kin.g = spin_matrix(x, kin.t);
  return kin;
}

void fill_deformation(const CrReference& ref, const Kinematics& kin, Vec18& d, Mat18* jac) {
  for (int i = 0; i < 3; ++i) {
    d.segment<3>(6 * i) = kin.rl[i] - ref.local0[i];
    d.segment<3>(6 * i + 3) = kin.th[i];
  }
  if (!jac) return;
  Mat18& j = *jac;
  j.setZero();
  for (int i = 0; i < 3; ++i) {
    const Mat3 sk = skew(kin.rl[i]);
    for (int n = 0; n < 3; ++n) {
      const double w = (i == n ? 1.0 : 0.0) - 1.0 / 3;
      const Mat3 gn = kin.g.block<3, 3>(0, 3 * n);
      // Translations: T^T (dx_i - dx_c) + [rl_i]x * spin.
      j.block<3, 3>(6 * i, 6 * n) = w * kin.t.transpose() + sk * gn;
      // Rotations: J_l^{-1} (T^T dw_i - spin).
      j.block<3, 3>(6 * i + 3, 6 * n) = -kin.jinv[i] * gn;
    }
    j.block<3, 3>(6 * i + 3, 6 * i + 3) = kin.jinv[i] * kin.t.transpose();
  }
}

// Geometric stiffness d(J^T)/dq * fl, analytic. With local node forces f_i and moments m_i,
//   translation force of node n: T F_n + g_n^T S,  F_n = f_n - (f_1 + f_2 + f_3)/3,
//                                 S = sum_i (f_i x rl_i - J_l^{-1}(th_i)^T m_i);
//   rotation force of node n:    T J_l^{-1}(th_n)^T m_n;
// differentiated at fixed (f, m) with dT = T [w]x, w = g dx, drl_i = T^T (dx_i - dx_c) +
// rl_i x w, dth_i = J_l^{-1}(th_i)(T^T dw_i - w).
void add_geometric_stiffness(const std::array<Vec3, 3>& x, const Kinematics& kin,
                             const Vec18& fl, Mat18& kt) {
  std::array<Vec3, 3> f, m, jm;
  Vec3 fsum = Vec3::Zero(), s = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    f[i] = fl.segment<3>(6 * i);
    m[i] = fl.segment<3>(6 * i + 3);
    jm[i] = kin.jinv[i].transpose() * m[i];
    fsum += f[i];
    s += f[i].cross(kin.rl[i]) - jm[i];
  }
  for (int n = 0; n < 3; ++n)
    for (int k = 0; k < 3; ++k) {  // translation DOF (n, k)
      const int c = 6 * n + k;
      const Vec3 w = kin.g.col(3 * n + k);
      const Mat3 dt = kin.t * skew(w);
      const Mat39 dg = spin_matrix_derivative(x, kin.t, n, k);
      const Vec3 ek = kin.t.row(k).transpose();  // T^T e_k
      Vec3 ds = Vec3::Zero();
      std::array<Vec3, 3> djm;
      for (int i = 0; i < 3; ++i) {
        const Vec3 drl = ek * ((i == n ? 1.0 : 0.0) - 1.0 / 3) + kin.rl[i].cross(w);
        const Mat3 dj = jinv_derivative(kin.th[i], -kin.jinv[i] * w);
        djm[i] = dj.transpose() * m[i];
        ds += f[i].cross(drl) - djm[i];
      }
      for (int q = 0; q < 3; ++q) {
        const Vec3 fq = f[q] - fsum / 3;
        kt.block<3, 1>(6 * q, c) += dt * fq + dg.block<3, 3>(0, 3 * q).transpose() * s +
                                    kin.g.block<3, 3>(0, 3 * q).transpose() * ds;
        kt.block<3, 1>(6 * q + 3, c) += dt * jm[q] + kin.t * djm[q];
      }
    }
  for (int n = 0; n < 3; ++n)
    for (int k = 0; k < 3; ++k) {  // rotation DOF (n, k): only th_n moves
      const int c = 6 * n + 3 + k;
      const Vec3 dth = kin.jinv[n] * kin.t.row(k).transpose();
      const Vec3 v = jinv_derivative(kin.th[n], dth).transpose() * m[n];
      for (int q = 0; q < 3; ++q)
        kt.block<3, 1>(6 * q, c) -= kin.g.block<3, 3>(0, 3 * q).transpose() * v;
      kt.block<3, 1>(6 * n + 3, c) += kin.t * v;
    }
}

}  // namespace

void cr_deformation(const CrReference& ref, const std::array<Vec3, 3>& x,
                    const std::array<Mat3, 3>& rot, Vec18& d, Mat18* jac) {
  fill_deformation(ref, kinematics(ref, x, rot), d, jac);
}

void cr_internal_force(const CrReference& ref, const std::array<Vec3, 3>& x,
                       const std::array<Mat3, 3>& rot, Vec18& force, Mat18* tangent,
                       double* energy) {
  const Kinematics kin = kinematics(ref, x, rot);
  Vec18 d;
  Mat18 j;
  fill_deformation(ref, kin, d, tangent ? &j : nullptr);
  const Vec18 fl = ref.stiffness * d;
  if (energy) *energy = 0.5 * d.dot(fl);
  if (!tangent) {
    // Force only: J^T fl without forming J (same formulas as add_geometric_stiffness).
    Vec3 fsum = Vec3::Zero(), s = Vec3::Zero();
    for (int i = 0; i < 3; ++i) {
      fsum += fl.segment<3>(6 * i);
      s += Vec3(fl.segment<3>(6 * i)).cross(kin.rl[i]) -
           kin.jinv[i].transpose() * fl.segment<3>(6 * i + 3);
    }
    for (int n = 0; n < 3; ++n) {
      force.segment<3>(6 * n) = kin.t * (fl.segment<3>(6 * n) - fsum / 3) +
                                kin.g.block<3, 3>(0, 3 * n).transpose() * s;
      force.segment<3>(6 * n + 3) = kin.t * (kin.jinv[n].transpose() * fl.segment<3>(6 * n + 3));
    }
    return;
  }
  force = j.transpose() * fl;
  *tangent = j.transpose() * ref.stiffness * j;
  add_geometric_stiffness(x, kin, fl, *tangent);
}

void cr_internal_force_fd(const CrReference& ref, const std::array<Vec3, 3>& x,
                          const std::array<Mat3, 3>& rot, Vec18& force, Mat18* tangent) {
  Vec18 d;
  Mat18 j;
  cr_deformation(ref, x, rot, d, &j);
  const Vec18 fl = ref.stiffness * d;
  force = j.transpose() * fl;
  if (!tangent) return;
  *tangent = j.transpose() * ref.stiffness * j;

  // Geometric part: derivative of J^T at fixed local force, by central differences.
  const double len = ((x[1] - x[0]).norm() + (x[2] - x[1]).norm() + (x[0] - x[2]).norm()) / 3;
  const double hx = 1e-5 * len, hw = 1e-5;
  Vec18 dp;
  Mat18 jp, jm;
  // Translations move the frame: the whole J changes.
  for (int c = 0; c < 18; ++c) {
    const int n = c / 6, k = c % 6;
    if (k >= 3) continue;
    std::array<Vec3, 3> xp = x, xm = x;
    xp[n](k) += hx;
    xm[n](k) -= hx;
    cr_deformation(ref, xp, rot, dp, &jp);
    cr_deformation(ref, xm, rot, dp, &jm);
    tangent->col(c) += (jp - jm).transpose() * fl / (2 * hx);
  }
  // A node's rotation changes only its own rotation rows, through J_l^{-1}(theta_n):
  // rows = J_l^{-1} [ -spin block | T^T at the node ], of which only J_l^{-1} varies.
  const Mat3 t = element_frame(x);
  for (int n = 0; n < 3; ++n) {
    const Mat18 jl = j;  // rows 6n+3..6n+5 of J are J_l^{-1}(theta_n) * B_n
    const Mat3 jinv0 = so3_left_jacobian_inverse(d.segment<3>(6 * n + 3));
    // B_n = J_l^{-1}(theta_n)^{-1} * (those rows): recover it from the rows already built.
    const Eigen::Matrix<double, 3, 18> bn = jinv0.inverse() * jl.block<3, 18>(6 * n + 3, 0);
    const Vec3 mn = fl.segment<3>(6 * n + 3);
    for (int k = 0; k < 3; ++k) {
      const Vec3 thp = log_so3(t.transpose() * exp_so3(hw * Vec3::Unit(k)) * rot[n] * ref.frame0);
      const Vec3 thm = log_so3(t.transpose() * exp_so3(-hw * Vec3::Unit(k)) * rot[n] * ref.frame0);
      const Mat3 dj = (so3_left_jacobian_inverse(thp) - so3_left_jacobian_inverse(thm)) / (2 * hw);
      tangent->col(6 * n + 3 + k) += bn.transpose() * (dj.transpose() * mn);
    }
  }
}

}  // namespace flexfly::shell
