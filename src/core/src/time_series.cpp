#include "flexfly/core/time_series.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flexfly/core/error.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly {

std::vector<double> time_grid(double t0, double t1, int n) {
  if (n < 1 || !(t1 > t0))
    throw InputError(fmt::format("time grid: need t1 > t0 and n >= 1, found [{}, {}], n = {}",
                                 t0, t1, n));
  std::vector<double> t(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) t[static_cast<std::size_t>(i)] = t0 + (t1 - t0) * i / n;
  return t;
}

namespace {

// Time where the (non-decreasing) angle first reaches `a`.
double time_at_angle(const std::vector<ForceSample>& s, double a) {
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double a0 = s[i].revolution_angle, a1 = s[i + 1].revolution_angle;
    if (a0 <= a && a <= a1)
      return a1 > a0 ? s[i].t + (a - a0) / (a1 - a0) * (s[i + 1].t - s[i].t) : s[i].t;
  }
  return s.back().t;
}

void check_window(const std::vector<ForceSample>& s, double from, double to) {
  constexpr double deg = 1 / kDeg;
  if (!(to > from)) throw InputError("phase average: window end must exceed its start");
  if (s.size() < 2 || !(s.front().revolution_angle <= from) || !(s.back().revolution_angle >= to))
    throw InputError(fmt::format(
        "phase average: the run covers revolution angles {:.1f}..{:.1f} deg, the window "
        "{:.1f}..{:.1f} deg is not inside it",
        s.empty() ? 0.0 : s.front().revolution_angle * deg, s.empty() ? 0.0 : s.back().revolution_angle * deg,
        from * deg, to * deg));
}

}  // namespace

PhaseAverage phase_average(const TimeSeries& ts, double from, double to) {
  const auto& s = ts.samples;
  PhaseAverage pa;
  pa.from = from;
  pa.to = to;
  check_window(s, from, to);
  const double ta = time_at_angle(s, from), tb = time_at_angle(s, to);
  pa.duration = tb - ta;
  if (!(pa.duration > 0)) throw InputError("phase average: window has zero duration");
  // The trapezoid of the linear interpolant over each piece of the window.
  double acc[6] = {0, 0, 0, 0, 0, 0};
  auto vals = [](const ForceSample& x, double* v) {
    v[0] = x.cv; v[1] = x.ch; v[2] = x.vertical_force; v[3] = x.axis_torque;
    v[4] = x.power_aero; v[5] = x.power_inertial;
  };
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double t0 = std::max(s[i].t, ta), t1 = std::min(s[i + 1].t, tb);
    if (!(t1 > t0)) continue;
    double v0[6], v1[6];
    vals(s[i], v0);
    vals(s[i + 1], v1);
    const double w = s[i + 1].t - s[i].t;
    for (int k = 0; k < 6; ++k) {
      auto at = [&](double t) { return v0[k] + (v1[k] - v0[k]) * (t - s[i].t) / w; };
      acc[k] += 0.5 * (at(t0) + at(t1)) * (t1 - t0);
    }
  }
  pa.cv = acc[0] / pa.duration;
  pa.ch = acc[1] / pa.duration;
  pa.vertical_force = acc[2] / pa.duration;
  pa.axis_torque = acc[3] / pa.duration;
  pa.power_aero = acc[4] / pa.duration;
  pa.power_inertial = acc[5] / pa.duration;
  return pa;
}

}  // namespace flexfly
