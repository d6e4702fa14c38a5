#pragma once
// The thesis's Tables 2.1 and 2.2 (data/thesis_tables.csv): phase-averaged force coefficients of
// the revolving hawkmoth wing, computed there by CFD (rigid) and FSI (flexible). Printed beside
// flexfly's results.
#include <optional>
#include <string>
#include <vector>

namespace flexfly::cli {

struct ThesisRow {
  double aoa_deg;
  double cv_flexible, cv_rigid, ch_flexible, ch_rigid;
};

struct ThesisTables {
  std::vector<ThesisRow> unsteady;  // Table 2.1, revolution angle 0-180 deg
  std::vector<ThesisRow> steady;    // Table 2.2, 720-1080 deg
};

// Reads the tables from `path` (default: data/thesis_tables.csv of the source tree); throws
// InputError naming the file for a malformed one.
ThesisTables read_thesis_tables(const std::string& path = "");

// The row of `aoa_deg`, if the table has one.
std::optional<ThesisRow> thesis_row(const std::vector<ThesisRow>& table, double aoa_deg);

}  // namespace flexfly::cli
