#pragma once
// 4x4 blocks of the first-order operator of LU-SGS (unknowns p, u, v, w, row-major), shared by
// the coarse-grid correction and the line-implicit relaxation.
#include <array>
#include <cmath>
#include <utility>

#include "flexfly/fluid/block.hpp"
#include "kernels.hpp"

namespace flexfly::fluid {

using M4 = std::array<double, 16>;  // row-major 4x4

// The coupling of a cell to its neighbour nb across a face with outward area vector S and grid
// flux wf: 0.5 A(q_nb, S) - r I, the off-diagonal block of the LU-SGS operator (lusgs.cpp).
// A(q, S) = dF/dq of the flux (beta Theta, u U + Sx p, ...), Theta = S.u, U = Theta - wf.
inline M4 neighbour_block(const kernel::Q& q, double sx, double sy, double sz, double wf, double r, double beta) {
  const double U = sx * q.u + sy * q.v + sz * q.w - wf;
  const M4 a{0,  beta * sx,       beta * sy,       beta * sz,         //
             sx, U + q.u * sx,    q.u * sy,        q.u * sz,          //
             sy, q.v * sx,        U + q.v * sy,    q.v * sz,          //
             sz, q.w * sx,        q.w * sy,        U + q.w * sz};
  M4 m;
  for (int n = 0; n < 16; ++n) m[std::size_t(n)] = 0.5 * a[std::size_t(n)];
  for (int n = 0; n < 4; ++n) m[std::size_t(5 * n)] -= r;
  return m;
}

inline void add_to(double* dst, const M4& m) {
  for (std::size_t n = 0; n < 16; ++n) dst[n] += m[n];
}
inline void add_to(double* dst, const double* m) {
  for (std::size_t n = 0; n < 16; ++n) dst[n] += m[n];
}

// y -= M x (4x4 block times 4-vector).
inline void sub_mul(const double* m, const double* x, double* y) {
  for (int r = 0; r < 4; ++r)
    y[r] -= m[4 * r] * x[0] + m[4 * r + 1] * x[1] + m[4 * r + 2] * x[2] + m[4 * r + 3] * x[3];
}
inline void mul(const double* m, const double* x, double* y) {
  for (int r = 0; r < 4; ++r) y[r] = m[4 * r] * x[0] + m[4 * r + 1] * x[1] + m[4 * r + 2] * x[2] + m[4 * r + 3] * x[3];
}

// Inverse by Gauss-Jordan elimination with partial pivoting.
inline bool invert(const double* a, double* inv) {
  double m[4][8];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      m[r][c] = a[4 * r + c];
      m[r][c + 4] = r == c ? 1.0 : 0.0;
    }
  for (int c = 0; c < 4; ++c) {
    int piv = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(m[r][c]) > std::abs(m[piv][c])) piv = r;
    if (!(std::abs(m[piv][c]) > 0)) return false;
    if (piv != c)
      for (int k = 0; k < 8; ++k) std::swap(m[c][k], m[piv][k]);
    const double ip = 1.0 / m[c][c];
    for (int k = 0; k < 8; ++k) m[c][k] *= ip;
    for (int r = 0; r < 4; ++r) {
      if (r == c || m[r][c] == 0) continue;
      const double f = m[r][c];
      for (int k = 0; k < 8; ++k) m[r][k] -= f * m[c][k];
    }
  }
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) inv[4 * r + c] = m[r][c + 4];
  return true;
}

// Scalar diagonal of LU-SGS at cell c (as in lusgs_solve).
inline double lusgs_diagonal(const Block& b, std::size_t c, double tau_fac) {
  double r = 0;
  for (int d = 0; d < 3; ++d) r += b.rad[d][c] + b.rad[d][c + std::size_t(b.stride(d))];
  return r * tau_fac + b.sigma[c] * b.vol[c];
}

}  // namespace flexfly::fluid
