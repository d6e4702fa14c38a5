#pragma once
#include <string>
#include <vector>

#include "flexfly/io/case.hpp"

namespace flexfly::cli {

// The case at `file` (empty: the embedded default case) with `--set` overrides applied.
io::Case load(const std::string& file, const std::vector<std::string>& overrides);
// The case's output folder: --output if given, else output.folder, else out/<file stem>.
std::string output_folder(const io::Case& c, const std::string& file, const std::string& cli_output);
// The case's title, or, where it has none, one made from its keys ("revolving hawkmoth2 wing,
// AoA 40 deg, CFD coarse grid").
std::string case_title(const io::Case& c);

// Reference length, velocity and dimensionless groups of a case (as the thesis defines them).
struct DerivedQuantities {
  double U_ref = 0;  // m/s: Omega R (revolving), 2 Phi R f (flapping, Table 4.1)
  double Re = 0;     // U_ref c_m / nu
  double k = 0;      // reduced frequency pi f c_m / U_ref (flapping only; 0 for revolving)
};
DerivedQuantities derived_quantities(const io::Case& c);

}  // namespace flexfly::cli
