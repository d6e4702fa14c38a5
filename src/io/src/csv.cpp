#include "flexfly/io/csv.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "flexfly/core/error.hpp"
#include "flexfly/core/log.hpp"
#include "flexfly/io/input_file.hpp"
#include "flexfly/io/text.hpp"

namespace flexfly::io {

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns)
    : path_(path), width_(columns.size()), out_(path, OutputFile::Mode::growing) {
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  out_.write(header + "\n");
  out_.flush();
}

CsvWriter::~CsvWriter() {
  if (!out_.is_open()) return;
  try {
    out_.commit();
  } catch (const std::exception& e) {
    log::warn("{}", e.what());  // the part is removed; the error that unwound the run stands
  }
}

void CsvWriter::close() { out_.commit(); }

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != width_)
    throw std::logic_error(fmt::format("{}: row of {} values for {} columns", path_,
                                       values.size(), width_));
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    line += std::isfinite(values[i]) ? fmt::format("{:.17g}", values[i]) : "NaN";
  }
  out_.write(line + '\n');
  out_.flush();
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  std::string hint = closest_match(name, columns);
  throw InputError(fmt::format("{}: no column '{}'{}", path, name,
                               hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
}

bool CsvTable::has(const std::string& name) const {
  for (const auto& c : columns)
    if (c == name) return true;
  return false;
}

std::vector<double> CsvTable::finite_values(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<double> v;
  v.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!std::isfinite(rows[i][c]))
      throw InputError(fmt::format("{}:{}: column '{}': expected a number, found a missing value", path,
                                   lines[i], name));
    v.push_back(rows[i][c]);
  }
  return v;
}

std::vector<double> CsvTable::values(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& r : rows) v.push_back(r[c]);
  return v;
}

CsvTable read_csv(const std::string& path, bool header) {
  std::istringstream in(read_input_file(path));
  CsvTable t;
  t.path = path;
  std::string line;
  int lineno = 0;
  bool have_header = !header;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string trimmed = trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    std::vector<std::string> cells = split(line, ',');
    if (!have_header) {
      for (auto& c : cells) t.columns.push_back(trim(c));
      have_header = true;
      continue;
    }
    if (t.columns.empty() && !header) {
      for (std::size_t i = 0; i < cells.size(); ++i) t.columns.push_back(fmt::format("{}", i));
    }
    if (cells.size() != t.columns.size())
      throw InputError(fmt::format("{}:{}: expected {} cells, found {}", path, lineno,
                                   t.columns.size(), cells.size()));
    std::vector<double> row(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string c = trim(cells[i]);
      if (c.empty() || c == "NaN" || c == "nan" || c == "NAN") {
        row[i] = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      double v = 0;
      const auto r = std::from_chars(c.data(), c.data() + c.size(), v);
      if (r.ec != std::errc() || r.ptr != c.data() + c.size() || !std::isfinite(v))
        throw InputError(fmt::format("{}:{}:{}: column '{}': expected a finite number, found '{}'", path,
                                     lineno, i + 1, t.columns[i], c));
      row[i] = v;
    }
    t.rows.push_back(std::move(row));
    t.lines.push_back(lineno);
  }
  if (!have_header) throw InputError(fmt::format("{}: empty file, expected a header line", path));
  return t;
}

}  // namespace flexfly::io
