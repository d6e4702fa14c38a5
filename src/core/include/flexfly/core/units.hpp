#pragma once
// Angles: radians inside, degrees in case files, logs and outputs. kDeg is the one conversion
// (x_rad = x_deg * kDeg); pi itself is std::numbers::pi.
#include <numbers>

namespace flexfly {

inline constexpr double kDeg = std::numbers::pi / 180;

}  // namespace flexfly
