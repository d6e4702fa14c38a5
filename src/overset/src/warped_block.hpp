#pragma once
// A curvilinear test block shared by the interpolation checks and the tests: [0, 1]^3 with a
// smooth warp, n points a side, the interior points optionally perturbed at random (seeded).
#include <cmath>
#include <random>

#include "flexfly/overset/block.hpp"

namespace flexfly::overset {

inline Block warped_block(int n, double perturb, unsigned seed) {
  Block b;
  b.name = "warped";
  b.ni = b.nj = b.nk = n;
  b.x.resize(std::size_t(n) * n * n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const double h = 1.0 / (n - 1);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = i * h, y = j * h, z = k * h;
        Vec3 p(x + 0.1 * std::sin(3 * y) * z, y + 0.1 * std::sin(2 * z + x), z + 0.08 * x * y);
        const bool interior = i > 0 && j > 0 && k > 0 && i < n - 1 && j < n - 1 && k < n - 1;
        if (interior) p += perturb * h * Vec3(u(rng), u(rng), u(rng));
        b.x[b.point(i, j, k)] = p;
      }
  return b;
}

}  // namespace flexfly::overset
