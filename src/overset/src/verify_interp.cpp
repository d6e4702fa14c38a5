// Interpolation checks: exactness for linear fields, Newton inversion, donor search against
// brute force, second-order convergence of the interpolation of a smooth field.
#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <random>

#include "flexfly/overset/donor_search.hpp"
#include "flexfly/overset/stencil.hpp"
#include "flexfly/overset/trilinear.hpp"
#include "verify_cases.hpp"
#include "warped_block.hpp"

namespace flexfly::overset {
namespace {

constexpr const char* kLinearSrc =
    "exact: trilinear shape functions satisfy sum N_a = 1 and sum N_a x_a = x, so they "
    "reproduce every linear field (e.g. Thompson, Warsi & Mastin 1985, Numerical Grid "
    "Generation, ch. 6)";
constexpr const char* kQuadSrc =
    "exact: isoparametric tri-quadratic Lagrange weights satisfy sum w_a = 1 and sum w_a x_a = x, "
    "so they reproduce every linear field, and on an affine grid every tri-quadratic one";
constexpr const char* kQuadOrderSrc =
    "theory: tri-quadratic interpolation of a smooth field has error O(h^3) (Taylor expansion); "
    "observed order log2(e_h / e_h/2)";
constexpr const char* kOrderSrc =
    "theory: trilinear interpolation of a smooth field has error O(h^2) (Taylor expansion); "
    "observed order log2(e_h / e_h/2)";

// 1-2. Random curvilinear cells (perturbed unit cube, stretched, rotated, shifted): a linear
// field is reproduced and the Newton inversion recovers the local coordinates.
void check_newton_cells(const SuiteOptions& opt, std::mt19937_64& rng, std::vector<CheckResult>& rows) {
  std::uniform_real_distribution<double> u01(0, 1), pert(-0.3, 0.3), corner(-0.2, 0.2);
  const int ncell = opt.full ? 20000 : 2000;
  double lin_err = 0, xi_err = 0;
  int max_it = 0, failed = 0;
  for (int n = 0; n < ncell; ++n) {
    Hex h;
    const Mat3 A = exp_so3(Vec3(pert(rng), pert(rng), pert(rng)) * 5) *
                   Vec3(0.5 + u01(rng), 0.5 + u01(rng), 0.5 + u01(rng)).asDiagonal();
    const Vec3 shift(pert(rng), pert(rng), pert(rng));
    for (int a = 0; a < 8; ++a)
      h[a] = A * Vec3((a & 1) + corner(rng), ((a >> 1) & 1) + corner(rng),
                      ((a >> 2) & 1) + corner(rng)) + shift;
    const Vec3 xi(u01(rng), u01(rng), u01(rng));
    const Vec3 p = trilinear_point(h, xi);
    const Inversion inv = invert_trilinear(h, p);
    if (!inv.converged) {
      ++failed;
      continue;
    }
    max_it = std::max(max_it, inv.iterations);
    xi_err = std::max(xi_err, (inv.xi - xi).cwiseAbs().maxCoeff());
    const Vec3 g(0.7, -1.3, 2.1);
    auto f = [&](const Vec3& x) { return 0.4 + g.dot(x); };
    const auto w = trilinear_weights(inv.xi);
    double fi = 0;
    for (int a = 0; a < 8; ++a) fi += w[a] * f(h[a]);
    lin_err = std::max(lin_err, std::abs(fi - f(p)));
  }
  rows.push_back(check_max("overset.trilinear.linear_field_error", lin_err, 1e-12, kLinearSrc,
                           fmt::format("{} random perturbed cells (corners +-0.2 of a unit "
                                       "cube, random stretch and rotation), f = 0.4 + g.x, "
                                       "|g| = 2.6", ncell)));
  rows.push_back(check_max("overset.newton.local_coordinate_error", xi_err, 1e-12,
                           "exact: points generated from known local coordinates",
                           fmt::format("max over {} cells, at most {} Newton iterations, {} "
                                       "not converged", ncell, max_it, failed)));
  rows.push_back(check_max("overset.newton.failures", failed, 0,
                           "exact: every point lies inside its cell", ""));
}

// 3. Donor search: tree against brute force on a randomly perturbed curvilinear block.
void check_donor_search(const SuiteOptions& opt, std::mt19937_64& rng, std::vector<CheckResult>& rows) {
  const Block b = warped_block(opt.full ? 17 : 11, 0.25, 7);
  const auto c = cell_centres(b);
  const DonorSearch ds(b, c);
  std::uniform_real_distribution<double> u(-0.05, 1.05);
  const int np = opt.full ? 5000 : 1000;
  int mismatch = 0, found = 0;
  double repro = 0;
  for (int n = 0; n < np; ++n) {
    const Vec3 p(u(rng), u(rng), u(rng));
    const auto a = ds.find(p), bf = ds.find_brute_force(p);
    if (a.has_value() != bf.has_value()) {
      ++mismatch;
      continue;
    }
    if (!a) continue;
    ++found;
    Vec3 q = Vec3::Zero();
    for (int m = 0; m < 8; ++m) q += a->weights[m] * c[a->cells[m]];
    repro = std::max(repro, (q - p).norm());
  }
  rows.push_back(check_max("overset.search.tree_vs_brute_force_mismatches", mismatch, 0,
                           "exact: both searches test the same cells with the same Newton "
                           "inversion",
                           fmt::format("{} random points, {} inside the dual grid", np, found)));
  rows.push_back(check_max("overset.search.point_reproduction", repro, 1e-12, kLinearSrc,
                           "|sum w_a x_a - p| for the donors found (the field f = x)"));
}

double smooth_field(const Vec3& x) { return std::sin(2 * x.x() + 1) * std::cos(3 * x.y()) * std::exp(x.z()); }

// Max error of the trilinear interpolation of smooth_field at `pts` on the smooth n^3 grid.
double trilinear_error(int n, const std::vector<Vec3>& pts) {
  const Block b = warped_block(n, 0.0, 1);
  const auto c = cell_centres(b);
  std::vector<double> fc(c.size());
  for (std::size_t m = 0; m < c.size(); ++m) fc[m] = smooth_field(c[m]);
  const DonorSearch ds(b, c);
  double e = 0;
  for (const Vec3& p : pts) {
    const auto d = ds.find(p);
    if (!d) continue;
    double v = 0;
    for (int m = 0; m < 8; ++m) v += d->weights[m] * fc[d->cells[m]];
    e = std::max(e, std::abs(v - smooth_field(p)));
  }
  return e;
}

// The same with tri-quadratic stencils about the same donors; counts the stencils that failed.
double triquadratic_error(int n, const std::vector<Vec3>& pts, int& failed) {
  const Block b = warped_block(n, 0.0, 1);
  const auto c = cell_centres(b);
  const DonorSearch ds(b, c);
  double e = 0;
  for (const Vec3& p : pts) {
    const auto d = ds.find(p);
    if (!d) continue;
    const auto st = triquadratic_stencil(b, c, *d, p);
    if (!st) {
      ++failed;
      continue;
    }
    double v = 0;
    for (int m = 0; m < st->count; ++m)
      v += st->weights[std::size_t(m)] * smooth_field(c[st->cells[std::size_t(m)]]);
    e = std::max(e, std::abs(v - smooth_field(p)));
  }
  return e;
}

// 4. Observed order of the interpolation of a smooth field on a smooth curvilinear grid.
void check_observed_order(const SuiteOptions& opt, std::mt19937_64& rng, std::vector<CheckResult>& rows) {
  std::vector<Vec3> pts;
  std::uniform_real_distribution<double> u(0.2, 0.8);
  for (int n = 0; n < 400; ++n) pts.push_back(Vec3(u(rng), u(rng), u(rng)));
  std::vector<int> levels = opt.full ? std::vector<int>{9, 17, 33, 65} : std::vector<int>{9, 17, 33};
  std::vector<double> err;
  for (int n : levels) err.push_back(trilinear_error(n, pts));
  const std::size_t L = err.size();
  const double order = std::log2(err[L - 2] / err[L - 1]);
  rows.push_back(check_min("overset.interpolation.observed_order", order, 1.9, kOrderSrc,
                           fmt::format("max error at 400 points, grids {}^3 .. {}^3 points: "
                                       "{:.3e} .. {:.3e}", levels.front(), levels.back(),
                                       err.front(), err.back())));
  std::vector<double> errq;
  int failed_q = 0;
  for (int n : levels) errq.push_back(triquadratic_error(n, pts, failed_q));
  const double orderq = std::log2(errq[L - 2] / errq[L - 1]);
  rows.push_back(check_min("overset.interpolation.triquadratic_observed_order", orderq, 2.8,
                           kQuadOrderSrc,
                           fmt::format("max error at 400 points, grids {}^3 .. {}^3 points: "
                                       "{:.3e} .. {:.3e}; {} stencils failed", levels.front(),
                                       levels.back(), errq.front(), errq.back(), failed_q)));
  rows.push_back(check_max("overset.interpolation.triquadratic_failures", failed_q, 0,
                           "exact: every point lies inside the grid's dual cells", ""));
}

// Sum of the tri-quadratic stencil weights at p times f at the stencil cells, or nothing where
// the donor is clamped or the stencil fails.
template <class F>
std::optional<double> triquadratic_value(const Block& b, const std::vector<Vec3>& c, const DonorSearch& ds,
                                         const Vec3& p, F f) {
  const auto d = ds.find(p);
  if (!d || d->clamped) return std::nullopt;
  const auto st = triquadratic_stencil(b, c, *d, p);
  if (!st) return std::nullopt;
  double v = 0;
  for (int m = 0; m < st->count; ++m) v += st->weights[std::size_t(m)] * f(c[st->cells[std::size_t(m)]]);
  return v;
}

// 5. Tri-quadratic exactness: linear fields on the perturbed curvilinear block (the weights
// reproduce x, so every linear field), a quadratic field on a sheared and rotated affine block.
void check_triquadratic_exactness(const SuiteOptions& opt, std::mt19937_64& rng,
                                  std::vector<CheckResult>& rows) {
  const Block b = warped_block(opt.full ? 17 : 11, 0.25, 11);
  const auto c = cell_centres(b);
  const DonorSearch ds(b, c);
  Block a = warped_block(opt.full ? 17 : 11, 0.0, 1);
  const Mat3 A = rot_x(0.3) * rot_z(0.5) * Vec3(1.0, 0.7, 1.3).asDiagonal();
  for (int k = 0; k < a.nk; ++k)
    for (int j = 0; j < a.nj; ++j)
      for (int i = 0; i < a.ni; ++i) {
        const double h = 1.0 / (a.ni - 1);
        a.x[a.point(i, j, k)] = A * Vec3(i * h + 0.2 * j * h, j * h, k * h);
      }
  const auto ca = cell_centres(a);
  const DonorSearch dsa(a, ca);
  auto lin = [](const Vec3& x) { return 0.4 + 0.7 * x.x() - 1.3 * x.y() + 2.1 * x.z(); };
  auto quad = [](const Vec3& x) {
    return 0.3 + x.x() * x.x() - 0.8 * x.x() * x.y() + 1.7 * x.y() * x.z() - 0.6 * x.z() * x.z();
  };
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double elin = 0, equad = 0;
  int used = 0;
  for (int n = 0; n < 1000; ++n) {
    const Vec3 p(u(rng), u(rng), u(rng));
    if (const auto v = triquadratic_value(b, c, ds, p, lin)) {
      elin = std::max(elin, std::abs(*v - lin(p)));
      ++used;
    }
    const Vec3 q = A * Vec3(0.2 + 0.6 * u(rng), u(rng), u(rng));
    if (const auto v = triquadratic_value(a, ca, dsa, q, quad)) equad = std::max(equad, std::abs(*v - quad(q)));
  }
  rows.push_back(check_max("overset.triquadratic.linear_field_error", elin, 1e-11, kQuadSrc,
                           fmt::format("{} random points in a randomly perturbed curvilinear "
                                       "block, f = 0.4 + g.x", used)));
  rows.push_back(check_max("overset.triquadratic.quadratic_field_error_affine", equad, 1e-11,
                           kQuadSrc, "1000 random points in a sheared, stretched, rotated "
                                     "block; f a full quadratic"));
}

}  // namespace

// One random stream through all the groups, in this order (the rows depend on it).
void check_interpolation(const SuiteOptions& opt, std::vector<CheckResult>& rows) {
  std::mt19937_64 rng(20261214);
  check_newton_cells(opt, rng, rows);
  check_donor_search(opt, rng, rows);
  check_observed_order(opt, rng, rows);
  check_triquadratic_exactness(opt, rng, rows);
}

}  // namespace flexfly::overset
