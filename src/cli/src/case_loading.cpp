#include "case_loading.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "case_model.hpp"
#include "case_schema.hpp"
#include "flexfly/core/log.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::cli {

namespace {
// Keys the case sets that the run will not read: a table of another aerodynamic model or of
// another kinematics type. A warning, not an error: a case may keep them for a later switch.
void warn_unused_keys(const io::Case& c) {
  const std::string &aero = c.string("aero"), &type = c.string("kinematics.type");
  const struct {
    const char* table;
    bool used;
    const char* selector;
  } tables[] = {{"cfd", aero == "cfd", "aero"},
                {"revolving", type == "revolving", "kinematics.type"},
                {"tabulated", type == "tabulated", "kinematics.type"},
                {"morphing", type == "morphing", "kinematics.type"}};
  for (const auto& t : tables) {
    if (t.used) continue;
    for (const std::string& key : c.given_keys(t.table))
      log::warn("{}: key '{}' is not used with {} = \"{}\"", c.where(key), key, t.selector, c.string(t.selector));
  }
}
}  // namespace

io::Case load(const std::string& file, const std::vector<std::string>& overrides) {
  io::Case c = file.empty() ? io::load_case(case_schema(), "<default case>", default_case_text, overrides)
                            : io::load_case(case_schema(), file, "", overrides);
  warn_unused_keys(c);
  return c;
}

std::string case_title(const io::Case& c) {
  if (!c.string("title").empty()) return c.string("title");
  const std::string& type = c.string("kinematics.type");
  std::string t = type + " " + c.string("wing.planform") + " wing";
  if (type == "revolving") t += fmt::format(", AoA {} deg", fmt::join(c.reals("revolving.aoa"), ", "));
  t += c.string("aero") == "cfd" ? fmt::format(", CFD {} grid", c.string("cfd.grid")) : ", quasi-steady";
  return t;
}

std::string output_folder(const io::Case& c, const std::string& file, const std::string& cli) {
  if (!cli.empty()) return cli;
  if (!c.string("output.folder").empty()) return c.path_of("output.folder");
  if (file.empty()) return "out/default";
  return (std::filesystem::path("out") / std::filesystem::path(file).stem()).string();
}

DerivedQuantities derived_quantities(const io::Case& c) {
  DerivedQuantities d;
  const double R = c.real("wing.R"), c_m = c.real("wing.c_m"), nu = c.real("air.nu");
  if (c.string("kinematics.type") == "revolving") {
    d.U_ref = c.real("revolving.omega") * R;
  } else if (c.string("kinematics.type") == "morphing") {
    // Stroke amplitude Phi: the peak-to-peak positional angle over one wingbeat.
    const capture::MorphingWing w = case_morphing_wing(c);
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i < 720; ++i) {
      const double phi = w.positional(i / (720 * w.frequency));
      lo = std::min(lo, phi);
      hi = std::max(hi, phi);
    }
    d.U_ref = 2 * (hi - lo) * R * w.frequency;
    d.k = std::numbers::pi * w.frequency * c_m / d.U_ref;
  } else {
    const double f = c.real("flapping.frequency");
    d.U_ref = 2 * c.real("flapping.amplitude") * kDeg * R * f;
    d.k = std::numbers::pi * f * c_m / d.U_ref;
  }
  d.Re = d.U_ref * c_m / nu;
  return d;
}

}  // namespace flexfly::cli
