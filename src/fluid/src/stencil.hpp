#pragma once
// Stencil operations on a block shared by the residual and the wall loads.
#include "flexfly/fluid/block.hpp"
#include "kernels.hpp"

namespace flexfly::fluid {

// The state of cell c of a set of fields as a kernel point value.
inline kernel::Q load(const Fields& f, std::size_t c) { return {f[kP][c], f[kU][c], f[kV][c], f[kW][c]}; }

// Raw views of the arrays a face of direction d reads: the state, the metric vectors of the
// three directions, the volumes. Plain pointers, so that a loop over a row of faces carries no
// vector bounds or aliasing questions and can be vectorised (residual.cpp).
struct FaceStencil {
  const double* q[kVars];  // p, u, v, w
  const double* vol;
  const double *sx[3], *sy[3], *sz[3], *wf;  // sx[0..2]: directions d, e1, e2
  std::ptrdiff_t sd, s1, s2;                 // strides of d, e1 = d + 1, e2 = d + 2 (mod 3)

  FaceStencil(const Block& b, int d) {
    const int e[3] = {d, (d + 1) % 3, (d + 2) % 3};
    for (int a = 0; a < kVars; ++a) q[a] = b.q[a].data();
    vol = b.vol.data();
    for (int a = 0; a < 3; ++a) {
      sx[a] = b.sx[e[a]].data();
      sy[a] = b.sy[e[a]].data();
      sz[a] = b.sz[e[a]].data();
    }
    wf = b.wf[d].data();
    sd = b.stride(d);
    s1 = b.stride(e[1]);
    s2 = b.stride(e[2]);
  }

  // Face gradient of the velocity (kernels.hpp FaceGradient) at the face between cells L and
  // R = L + sd: normal difference across the face and averaged central differences along it,
  // all three metric vectors.
  kernel::FaceGradient gradient(std::ptrdiff_t L, std::ptrdiff_t R) const {
    const double inv_v = 2.0 / (vol[L] + vol[R]);
    double m[3][3];  // metric vectors (rows: direction d, e1, e2)
    m[0][0] = sx[0][R];
    m[0][1] = sy[0][R];
    m[0][2] = sz[0][R];
    for (int a = 1; a < 3; ++a) {
      const std::ptrdiff_t se = a == 1 ? s1 : s2;
      m[a][0] = 0.25 * (sx[a][L] + sx[a][L + se] + sx[a][R] + sx[a][R + se]);
      m[a][1] = 0.25 * (sy[a][L] + sy[a][L + se] + sy[a][R] + sy[a][R + se]);
      m[a][2] = 0.25 * (sz[a][L] + sz[a][L + se] + sz[a][R] + sz[a][R + se]);
    }
    kernel::FaceGradient G;
    for (int a = 0; a < 3; ++a) {
      const double* u = q[kU + a];
      const double dn = u[R] - u[L];
      const double d1 = 0.25 * (u[L + s1] - u[L - s1] + u[R + s1] - u[R - s1]);
      const double d2 = 0.25 * (u[L + s2] - u[L - s2] + u[R + s2] - u[R - s2]);
      for (int c = 0; c < 3; ++c) G.g[a][c] = inv_v * (m[0][c] * dn + m[1][c] * d1 + m[2][c] * d2);
    }
    return G;
  }
};

inline kernel::FaceGradient face_gradient(const Block& b, int d, std::ptrdiff_t L, std::ptrdiff_t R) {
  return FaceStencil(b, d).gradient(L, R);
}

}  // namespace flexfly::fluid
