#include "thesis_tables.hpp"

#include <fmt/format.h>

#include "flexfly/core/error.hpp"
#include "flexfly/core/paths.hpp"
#include "flexfly/io/csv.hpp"

namespace flexfly::cli {

ThesisTables read_thesis_tables(const std::string& path) {
  const io::CsvTable t = io::read_csv(path.empty() ? source_path("data/thesis_tables.csv") : path);
  ThesisTables out;
  for (const auto& r : t.rows) {
    const ThesisRow row{r[t.column("aoa_deg")], r[t.column("cv_flexible")], r[t.column("cv_rigid")],
                        r[t.column("ch_flexible")], r[t.column("ch_rigid")]};
    const double table = r[t.column("table")];
    if (table == 2.1)
      out.unsteady.push_back(row);
    else if (table == 2.2)
      out.steady.push_back(row);
    else
      throw InputError(fmt::format("{}: table {} (expected 2.1 or 2.2)", t.path, table));
  }
  return out;
}

std::optional<ThesisRow> thesis_row(const std::vector<ThesisRow>& table, double aoa_deg) {
  for (const auto& r : table)
    if (r.aoa_deg == aoa_deg) return r;
  return std::nullopt;
}

}  // namespace flexfly::cli
