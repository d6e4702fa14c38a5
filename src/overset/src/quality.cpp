#include "flexfly/overset/quality.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flexfly/overset/trilinear.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::overset {
namespace {

// Equiangle skewness of a quadrilateral p0 p1 p2 p3 (in order around it).
double face_skewness(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3) {
  const Vec3* q[4] = {&p0, &p1, &p2, &p3};
  double tmin = 180, tmax = 0;
  for (int a = 0; a < 4; ++a) {
    const Vec3 u = *q[(a + 1) % 4] - *q[a], v = *q[(a + 3) % 4] - *q[a];
    const double c = u.dot(v) / std::max(u.norm() * v.norm(), 1e-300);
    const double t = std::acos(std::clamp(c, -1.0, 1.0)) / kDeg;
    tmin = std::min(tmin, t);
    tmax = std::max(tmax, t);
  }
  return std::max((tmax - 90) / 90, (90 - tmin) / 90);
}

}  // namespace

std::string GridQuality::summary() const {
  return fmt::format(
      "min det J {:.3e} m^3 (scaled {:.3f}) at cell ({},{},{}), {} folded cells; max skewness "
      "{:.3f} at ({},{},{}); max growth {:.3f} (i {:.3f}, j {:.3f}, k {:.3f}) at point "
      "({},{},{}); volumes {:.3e}..{:.3e} m^3",
      min_jacobian, min_scaled_jacobian, min_jacobian_cell[0], min_jacobian_cell[1],
      min_jacobian_cell[2], negative_cells, max_skewness, max_skewness_cell[0],
      max_skewness_cell[1], max_skewness_cell[2], max_growth, max_growth_dir[0],
      max_growth_dir[1], max_growth_dir[2], max_growth_point[0], max_growth_point[1],
      max_growth_point[2], min_volume, max_volume);
}

GridQuality grid_quality(const Block& b) {
  GridQuality q;
  q.min_jacobian = 1e300;
  q.min_scaled_jacobian = 1e300;
  q.min_volume = 1e300;
  q.max_volume = -1e300;
  for (int k = 0; k < b.ck(); ++k)
    for (int j = 0; j < b.cj(); ++j)
      for (int i = 0; i < b.ci(); ++i) {
        const Hex h = b.corners(i, j, k);
        bool folded = false;
        for (int a = 0; a < 8; ++a) {
          const Vec3 xi(a & 1, (a >> 1) & 1, (a >> 2) & 1);
          const Mat3 J = trilinear_jacobian(h, xi);
          const double det = J.determinant();
          const double s = det / std::max(J.col(0).norm() * J.col(1).norm() * J.col(2).norm(),
                                          1e-300);
          if (det <= 0) folded = true;
          if (det < q.min_jacobian) {
            q.min_jacobian = det;
            q.min_jacobian_cell = {i, j, k};
          }
          q.min_scaled_jacobian = std::min(q.min_scaled_jacobian, s);
        }
        if (folded) ++q.negative_cells;
        const double v = hex_volume(h);
        q.min_volume = std::min(q.min_volume, v);
        q.max_volume = std::max(q.max_volume, v);
        // The 6 faces, corners in order around each.
        const int f[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                             {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
        for (const auto& g : f) {
          const double s = face_skewness(h[g[0]], h[g[1]], h[g[2]], h[g[3]]);
          if (s > q.max_skewness) {
            q.max_skewness = s;
            q.max_skewness_cell = {i, j, k};
          }
        }
      }
  // Growth of successive spacings along grid lines (a periodic i line wraps around).
  const int n[3] = {b.ni, b.nj, b.nk};
  for (int d = 0; d < 3; ++d) {
    const bool wrap = d == 0 && b.periodic_i();
    for (int k = 0; k < b.nk; ++k)
      for (int j = 0; j < b.nj; ++j)
        for (int i = 0; i < b.ni; ++i) {
          int idx[3] = {i, j, k};
          const int m = idx[d];
          if (!wrap && m + 2 >= n[d]) continue;
          if (wrap && m >= n[d] - 1) continue;
          auto at = [&](int s) {
            int id[3] = {idx[0], idx[1], idx[2]};
            id[d] = wrap ? (s % (n[d] - 1)) : s;
            return b.x[b.point(id[0], id[1], id[2])];
          };
          const double s0 = (at(m + 1) - at(m)).norm(), s1 = (at(m + 2) - at(m + 1)).norm();
          if (s0 <= 0 || s1 <= 0) continue;
          const double g = std::max(s1 / s0, s0 / s1);
          if (g > q.max_growth_dir[d]) q.max_growth_dir[d] = g;
          if (g > q.max_growth) {
            q.max_growth = g;
            q.max_growth_point = {i, j, k};
          }
        }
  }
  return q;
}

}  // namespace flexfly::overset
