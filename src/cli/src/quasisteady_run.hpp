#pragma once
// One quasi-steady run of a case at one angle of attack: time series, phase averages, the wing
// surface over time. Writes forces.csv, summary.json and wing.pvd + wing/*.vtp into `dir`.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "flexfly/io/case.hpp"
#include "flexfly/model/planform.hpp"
#include "flexfly/quasisteady/simulate.hpp"

namespace flexfly::cli {

struct RunSummary {
  double aoa_deg = 0;
  std::optional<PhaseAverage> unsteady;  // revolution angle 0-180 deg
  std::optional<PhaseAverage> steady;    // 720-1080 deg
  double end_time = 0;                                // s
  int samples = 0;
  int stop_signal = 0;  // the signal that stopped the run before its end (0: it ran to the end)
};

// A phase average as summary.json writes it (the quasi-steady and the CFD runs alike).
nlohmann::json phase_average_json(const PhaseAverage& a);

RunSummary run_quasisteady(const io::Case& c, const model::Planform& wing, double aoa_deg,
                           const std::string& dir);

}  // namespace flexfly::cli
