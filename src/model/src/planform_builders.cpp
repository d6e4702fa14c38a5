#include "flexfly/model/planform_builders.hpp"

#include <fmt/format.h>
#include <numbers>

#include <algorithm>
#include <cmath>

#include "flexfly/core/error.hpp"

namespace flexfly::model {
namespace {
void check_scale(const PlanformScale& s, const std::string& who) {
  if (!(s.R > 0) || !std::isfinite(s.R))
    throw InputError(fmt::format("{}: wing length R must be > 0 m, found {}", who, s.R));
  if (!(s.c_m > 0) || !std::isfinite(s.c_m))
    throw InputError(fmt::format("{}: mean chord c_m must be > 0 m, found {}", who, s.c_m));
}

void check_points(int points, const std::string& who) {
  if (points < 64)
    throw InputError(fmt::format("{}: outline points must be >= 64, found {}", who, points));
}

// Span already in metres in x; scale y so that the area becomes c_m R.
Planform finish(std::string name, std::vector<Vec2> pts, const PlanformScale& s) {
  const double a = std::abs(polygon_area(pts));
  if (!(a > 0)) throw InputError(fmt::format("planform '{}': outline encloses no area", name));
  const double k = s.c_m * s.R / a;
  for (Vec2& p : pts) p.y() *= k;
  return Planform(std::move(name), std::move(pts), s.R);
}
}  // namespace

Planform make_fourier_planform(const FourierOutline& f, const PlanformScale& scale, int points) {
  check_scale(scale, "fourier planform '" + f.name + "'");
  check_points(points, "fourier planform '" + f.name + "'");
  std::vector<Vec2> pts(static_cast<std::size_t>(points));
  double ymax = -1e300;
  for (int i = 0; i < points; ++i) {
    const Vec2 p = f.point(2 * std::numbers::pi * i / points);
    pts[static_cast<std::size_t>(i)] = Vec2(p.y(), p.x());  // x' <- span y, y' <- chord x
    ymax = std::max(ymax, p.y());
  }
  if (!(ymax > 0))
    throw InputError(fmt::format("fourier planform '{}': outline never reaches y > 0", f.name));
  for (Vec2& p : pts) p.x() *= scale.R / ymax;
  return finish(f.name, std::move(pts), scale);
}

Planform make_polygon_planform(const std::vector<Vec2>& points, const PlanformScale& scale,
                               const std::string& source) {
  check_scale(scale, source);
  if (points.size() < 3)
    throw InputError(fmt::format("{}: an outline needs at least 3 points, found {}", source,
                                 points.size()));
  double xmax = -1e300;
  for (const Vec2& p : points) {
    if (!p.allFinite())
      throw InputError(fmt::format("{}: outline point ({}, {}) is not finite", source, p.x(),
                                   p.y()));
    xmax = std::max(xmax, p.x());
  }
  if (!(xmax > 0))
    throw InputError(fmt::format("{}: the outline's largest spanwise x must be > 0 (base at "
                                 "x = 0), found {}", source, xmax));
  std::vector<Vec2> pts = points;
  for (Vec2& p : pts) p.x() *= scale.R / xmax;
  return finish(source, std::move(pts), scale);
}

BetaShape beta_shape(const BetaPlanformParams& b) {
  BetaShape s;
  const double r1 = b.r1_hat;
  if (!(r1 > 0 && r1 < 1))
    throw InputError(fmt::format("beta planform: r1_hat must be in (0, 1), found {}", r1));
  const double r2 = b.r2_hat > 0 ? b.r2_hat : 0.929 * std::pow(r1, 0.732);
  if (!(r2 > r1 && r2 * r2 < r1))
    throw InputError(fmt::format("beta planform: r2_hat must be in (r1_hat, sqrt(r1_hat)) = "
                                 "({}, {}), found {}", r1, std::sqrt(r1), r2));
  const double k = r1 * (1 - r1) / (r2 * r2 - r1 * r1) - 1;
  s.p = r1 * k;
  s.q = (1 - r1) * k;
  s.r1 = r1;
  s.r2 = r2;
  // E[rh^3] of the beta distribution: prod_{j<3} (p + j) / (p + q + j).
  const double e3 = s.p * (s.p + 1) * (s.p + 2) / ((s.p + s.q) * (s.p + s.q + 1) * (s.p + s.q + 2));
  s.r3 = std::cbrt(e3);
  return s;
}

Planform make_beta_planform(const BetaPlanformParams& b, const PlanformScale& scale,
                            int points) {
  check_scale(scale, "beta planform");
  check_points(points, "beta planform");
  const BetaShape s = beta_shape(b);
  if (s.p < 1 || s.q < 1)
    throw InputError(fmt::format("beta planform: r1_hat = {}, r2_hat = {} give p = {:.4g}, "
                                 "q = {:.4g}; p, q >= 1 needed for a finite root and tip chord",
                                 s.r1, s.r2, s.p, s.q));
  const double beta_fn = std::exp(std::lgamma(s.p) + std::lgamma(s.q) - std::lgamma(s.p + s.q));
  const double le = b.leading_edge * scale.c_m;
  auto chord = [&](double rh) {
    return scale.c_m * std::pow(rh, s.p - 1) * std::pow(1 - rh, s.q - 1) / beta_fn;
  };
  std::vector<Vec2> pts;
  pts.reserve(static_cast<std::size_t>(points) + 2);
  // Trailing edge root -> tip, stations clustered at both ends where the chord changes fastest.
  for (int i = 0; i < points; ++i) {
    const double rh = 0.5 * (1 - std::cos(std::numbers::pi * i / (points - 1)));
    pts.emplace_back(rh * scale.R, le - chord(rh));
  }
  // Straight leading edge tip -> root (skip a corner that coincides with the trailing edge).
  if (chord(1.0) > 0) pts.emplace_back(scale.R, le);
  if (chord(0.0) > 0) pts.emplace_back(0.0, le);
  // Not rescaled: the polygon's moments stay comparable with the closed form (beta_shape).
  return Planform("beta", std::move(pts), scale.R);
}

Planform make_ellipse_planform(const PlanformScale& scale, int points) {
  check_scale(scale, "ellipse planform");
  check_points(points, "ellipse planform");
  const double a = 0.5 * scale.R, b = 2 * scale.c_m / std::numbers::pi;
  std::vector<Vec2> pts(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) {
    const double s = 2 * std::numbers::pi * i / points;
    pts[static_cast<std::size_t>(i)] = Vec2(a - a * std::cos(s), -b * std::sin(s));
  }
  return Planform("ellipse", std::move(pts), scale.R);
}

}  // namespace flexfly::model
