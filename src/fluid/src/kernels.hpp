#pragma once
// Point kernels of the discretisation: MUSCL reconstruction, Roe flux-difference splitting of
// the artificial-compressibility system, its Jacobian, and the viscous face flux. Inline,
// branch-light, on plain doubles: they sit in the innermost loops.
#include <array>
#include <cmath>

// A row loop marked with this is compiled three times, for AVX-512, AVX2 and the x86-64
// baseline; the loader picks the widest the CPU has (GCC function multi-versioning), so the
// binary stays portable. The files that use it are built with -ffp-contract=off
// (CMakeLists.txt): no FMA, so all three versions give the same bits. `flatten` inlines the
// point kernels into each version.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define FLEXFLY_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default"), flatten))
#else
#define FLEXFLY_VECTOR_CLONES
#endif

namespace flexfly::fluid::kernel {

struct Q {
  double p, u, v, w;
};
// The components of q in the order (p, u, v, w), for loops over the variables.
inline std::array<double, 4> as_array(const Q& q) { return {q.p, q.u, q.v, q.w}; }

// MUSCL (van Leer 1979) with kappa: left state of the face between q0 and q1 from
// (qm, q0, q1), right state from (q0, q1, q2). Optional van Albada limiting of the slopes.
inline double muscl_left(double qm, double q0, double q1, double kappa, bool limit) {
  const double dm = q0 - qm, dp = q1 - q0;
  if (!limit) return q0 + 0.25 * ((1 - kappa) * dm + (1 + kappa) * dp);
  const double eps = 1e-12;
  const double s = (2 * dm * dp + eps) / (dm * dm + dp * dp + eps);
  const double ss = s > 0 ? s : 0;
  return q0 + 0.25 * ss * ((1 - kappa * ss) * dm + (1 + kappa * ss) * dp);
}
inline double muscl_right(double q0, double q1, double q2, double kappa, bool limit) {
  return muscl_left(q2, q1, q0, kappa, limit);
}

// Inviscid flux through a face with area vector S (not normalised) and grid volume flux wf:
// (beta Theta, u U + Sx p, v U + Sy p, w U + Sz p), Theta = S.u, U = Theta - wf.
inline Q euler_flux(const Q& q, double sx, double sy, double sz, double wf, double beta) {
  const double th = sx * q.u + sy * q.v + sz * q.w;
  const double U = th - wf;
  return {beta * th, q.u * U + sx * q.p, q.v * U + sy * q.p, q.w * U + sz * q.p};
}

// Jacobian A = dF/dq at q applied to dq (exact: F is quadratic in q).
inline Q jacobian_apply(const Q& q, const Q& dq, double sx, double sy, double sz, double wf,
                        double beta) {
  const double th = sx * q.u + sy * q.v + sz * q.w;
  const double U = th - wf;
  const double dth = sx * dq.u + sy * dq.v + sz * dq.w;
  return {beta * dth, sx * dq.p + U * dq.u + q.u * dth, sy * dq.p + U * dq.v + q.v * dth,
          sz * dq.p + U * dq.w + q.w * dth};
}

// Spectral radius of A: max |eigenvalue| = |a| + c, a = Theta - wf/2, c = sqrt(a^2 + beta|S|^2).
inline double spectral_radius(const Q& q, double sx, double sy, double sz, double wf,
                              double beta) {
  const double th = sx * q.u + sy * q.v + sz * q.w;
  const double a = th - 0.5 * wf;
  return std::abs(a) + std::sqrt(a * a + beta * (sx * sx + sy * sy + sz * sz));
}

// Roe flux: F = (F(qL) + F(qR))/2 - |A(qm)| (qR - qL)/2 with qm the arithmetic mean, for which
// F(qR) - F(qL) = A(qm)(qR - qL) holds exactly (every flux component is at most quadratic in q). |A| in closed form: in the basis
// (dp, du_n, du_t) A is block lower-triangular, an acoustic 2x2 block
// M = [[0, beta s], [s, 2a]] (eigenvalues a +- c) and U on the tangential velocity;
// |M| = (a M + beta s^2 I)/c, and the coupling block follows from f(A) A = A f(A) with
// divided differences (|lambda| - |U|)/(lambda - U), bounded even where lambda = U.
// Returns the spectral radius in `rho`.
inline Q roe_flux(const Q& L, const Q& R, double sx, double sy, double sz, double wf, double beta,
                  double& rho) {
  const Q fl = euler_flux(L, sx, sy, sz, wf, beta);
  const Q fr = euler_flux(R, sx, sy, sz, wf, beta);
  const double mu = 0.5 * (L.u + R.u), mv = 0.5 * (L.v + R.v), mw = 0.5 * (L.w + R.w);
  const double s2 = sx * sx + sy * sy + sz * sz;
  const double s = std::sqrt(s2);
  const double inv_s = 1.0 / s;
  const double nx = sx * inv_s, ny = sy * inv_s, nz = sz * inv_s;
  const double th = sx * mu + sy * mv + sz * mw;
  const double U = th - wf;
  const double a = th - 0.5 * wf;
  const double c = std::sqrt(a * a + beta * s2);
  const double lp = a + c, lm = a - c;  // lp > 0 > lm
  rho = std::abs(a) + c;
  const double dpr = R.p - L.p;
  const double dux = R.u - L.u, duy = R.v - L.v, duz = R.w - L.w;
  const double dun = nx * dux + ny * duy + nz * duz;
  const double inv_c = 1.0 / c;
  // Acoustic part.
  const double dp1 = (a * beta * s * dun + beta * s2 * dpr) * inv_c;
  const double dun1 = (a * (s * dpr + 2 * a * dun) + beta * s2 * dun) * inv_c;
  // Coupling of the acoustic waves into the tangential velocity.
  const double aU = std::abs(U);
  const double tiny = 1e-12 * (c + aU);
  const double ddp = (std::abs(lp - U) > tiny) ? (lp - aU) / (lp - U) : 1.0;
  const double ddm = (std::abs(lm - U) > tiny) ? (-lm - aU) / (lm - U) : -1.0;
  const double r1 = (ddp - ddm) * s * 0.5 * inv_c;
  const double r2 = (ddp * lp - ddm * lm) * 0.5 * inv_c;
  const double un_m = nx * mu + ny * mv + nz * mw;
  const double utx = mu - un_m * nx, uty = mv - un_m * ny, utz = mw - un_m * nz;
  const double coup = s * (r1 * dpr + r2 * dun);
  const double dtx = dux - dun * nx, dty = duy - dun * ny, dtz = duz - dun * nz;
  const double ax = dun1 * nx + aU * dtx + coup * utx;
  const double ay = dun1 * ny + aU * dty + coup * uty;
  const double az = dun1 * nz + aU * dtz + coup * utz;
  return {0.5 * (fl.p + fr.p - dp1), 0.5 * (fl.u + fr.u - ax), 0.5 * (fl.v + fr.v - ay),
          0.5 * (fl.w + fr.w - az)};
}

// Velocity gradient at a face, G[a][b] = d u_a / d x_b, from
//   grad phi = (S_d dphi_d + S_e1 dphi_e1 + S_e2 dphi_e2) / V_face,
// the face-normal difference across the face and the averaged central differences along
// the face with the averaged metric face vectors of the two cells (all cross terms kept).
struct FaceGradient {
  double g[3][3];
};

// Viscous momentum flux through the face, -(1/Re)(grad u + grad u^T) S.
inline void viscous_flux(const FaceGradient& G, double sx, double sy, double sz, double inv_re,
                         double& fu, double& fv, double& fw) {
  const double s[3] = {sx, sy, sz};
  double f[3];
  for (int a = 0; a < 3; ++a) {
    double acc = 0;
    for (int b = 0; b < 3; ++b) acc += (G.g[a][b] + G.g[b][a]) * s[b];
    f[a] = -inv_re * acc;
  }
  fu = f[0];
  fv = f[1];
  fw = f[2];
}

}  // namespace flexfly::fluid::kernel
