#include "flexfly/fluid/grid.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <random>

#include "flexfly/core/error.hpp"

namespace flexfly::fluid {

NodeBox cartesian_grid(int ni, int nj, int nk, const Vec3& lo, const Vec3& hi) {
  return stretched_grid(ni, nj, nk, lo, hi, Vec3::Zero());
}

double cluster_both(double s, double delta) {
  if (delta == 0) return s;
  return 0.5 * (1 + std::tanh(delta * (s - 0.5)) / std::tanh(0.5 * delta));
}

double cluster_low(double s, double delta) {
  if (delta == 0) return s;
  return 1 + std::tanh(delta * (s - 1)) / std::tanh(delta);
}

NodeBox stretched_grid(int ni, int nj, int nk, const Vec3& lo, const Vec3& hi, const Vec3& delta) {
  if (ni < 1 || nj < 1 || nk < 1)
    throw InputError(fmt::format("grid: cell counts must be >= 1, found {} x {} x {}", ni, nj, nk));
  NodeBox g{ni, nj, nk, {}};
  g.x.resize(std::size_t(ni + 1) * (nj + 1) * (nk + 1));
  for (int k = 0; k <= nk; ++k)
    for (int j = 0; j <= nj; ++j)
      for (int i = 0; i <= ni; ++i) {
        const Vec3 s(cluster_both(double(i) / ni, delta.x()), cluster_both(double(j) / nj, delta.y()),
                     cluster_both(double(k) / nk, delta.z()));
        g.at(i, j, k) = lo + s.cwiseProduct(hi - lo);
      }
  return g;
}

NodeBox mapped_grid(const NodeBox& g, const std::function<Vec3(const Vec3&)>& f) {
  NodeBox r = g;
  for (auto& x : r.x) x = f(x);
  return r;
}

NodeBox perturbed_grid(const NodeBox& g, double amplitude, std::uint64_t seed) {
  NodeBox r = g;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int k = 1; k < g.nk; ++k)
    for (int j = 1; j < g.nj; ++j)
      for (int i = 1; i < g.ni; ++i) {
        const Vec3& c = g.at(i, j, k);
        double h = 1e300;
        for (int d = 0; d < 3; ++d)
          for (int s = -1; s <= 1; s += 2) {
            const int q[3] = {i + (d == 0) * s, j + (d == 1) * s, k + (d == 2) * s};
            h = std::min(h, (g.at(q[0], q[1], q[2]) - c).norm());
          }
        r.at(i, j, k) = c + amplitude * h * Vec3(uni(rng), uni(rng), uni(rng));
      }
  return r;
}

NodeBox cylinder_ogrid(int ni, int nj, int nk, double r_far, double dr_wall, double span) {
  if (ni < 4 || nj < 2 || nk < 1 || !(r_far > 0.5) || !(dr_wall > 0) || !(span > 0))
    throw InputError("cylinder_ogrid: need ni >= 4, nj >= 2, nk >= 1, r_far > 0.5, dr_wall > 0, span > 0");
  // Geometric ratio q with dr_wall (q^nj - 1)/(q - 1) = r_far - 0.5, by bisection.
  const double L = r_far - 0.5;
  double q = 1.0;
  if (dr_wall * nj < L) {
    double lo = 1.0, hi = 2.0;
    while (dr_wall * (std::pow(hi, nj) - 1) / (hi - 1) < L) hi *= 2;
    for (int it = 0; it < 200; ++it) {
      const double m = 0.5 * (lo + hi);
      (dr_wall * (std::pow(m, nj) - 1) / (m - 1) < L ? lo : hi) = m;
    }
    q = 0.5 * (lo + hi);
  }
  NodeBox g{ni, nj, nk, {}};
  g.x.resize(std::size_t(ni + 1) * (nj + 1) * (nk + 1));
  for (int k = 0; k <= nk; ++k)
    for (int j = 0; j <= nj; ++j) {
      const double r = q == 1.0 ? 0.5 + L * j / nj : 0.5 + dr_wall * (std::pow(q, j) - 1) / (q - 1);
      for (int i = 0; i <= ni; ++i) {
        // Clockwise in theta so that (i, j, k) = (around, outward, span) is right-handed.
        const double th = -2 * std::numbers::pi * (i % ni) / ni;
        g.at(i, j, k) = Vec3(r * std::cos(th), r * std::sin(th), span * k / nk);
      }
    }
  return g;
}

}  // namespace flexfly::fluid
