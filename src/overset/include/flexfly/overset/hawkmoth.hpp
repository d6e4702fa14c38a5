#pragma once
// The chapter-2 hawkmoth setup for the overset layer: the planform of data/hawkmoth_wing.toml
// ("hawkmoth2", R = 5.05 cm, c_m = 1.83 cm), its wing grid placed at a pitch (AoA) and a
// revolution angle, and a background whose uniform core holds the wing grid.
#include <string>

#include "flexfly/model/planform.hpp"
#include "flexfly/overset/background_grid.hpp"
#include "flexfly/overset/wing_grid.hpp"

namespace flexfly::overset {

// `toml`: path of hawkmoth_wing.toml (relative paths are tried from the working directory and
// from the source tree).
model::Planform hawkmoth_planform(const std::string& toml = "data/hawkmoth_wing.toml");

// Wing frame -> global: pitch by `aoa` about x' (leading edge up), then revolve by `angle` about
// global Z through the base (AoA is the geometric pitch at the base). Returns the rotation.
Mat3 revolving_wing_rotation(double aoa, double angle);

// A background around a set of blocks: uniform core = their bounding box grown by `margin`
// (m) on every side, spacing h, stretching `ratio`, far field `far` beyond the core.
BackgroundSettings background_around(const std::vector<Block>& blocks, double margin, double h,
                                     double ratio, double far);

}  // namespace flexfly::overset
