#pragma once
// CSV time series: one header line, numbers at full precision. NaN or an empty cell = missing.
#include <cstddef>
#include <string>
#include <vector>

#include "flexfly/io/output_file.hpp"

namespace flexfly::io {

// A growing OutputFile: each row is written and flushed with its error checked (OutputError),
// so the file holds whole rows at any moment (a restart after a kill reads them back); a failed
// write cuts it back to the rows before. close() flushes and closes with its error checked.
class CsvWriter {
public:
  CsvWriter(const std::string& path, std::vector<std::string> columns);
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  ~CsvWriter();
  void row(const std::vector<double>& values);
  void close();
  const std::string& path() const { return path_; }

private:
  std::string path_;
  std::size_t width_;
  OutputFile out_;
};

struct CsvTable {
  std::string path;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<int> lines;  // the file's line number of each row
  // Index of a column; throws InputError naming the file and the column.
  std::size_t column(const std::string& name) const;
  bool has(const std::string& name) const;
  std::vector<double> values(const std::string& name) const;
  // The column's values where none may be missing: InputError "file:line: column 'name':
  // expected a number, found a missing value" otherwise.
  std::vector<double> finite_values(const std::string& name) const;
};

// Reads a numeric CSV. Lines starting with '#' and blank lines are skipped. Empty or NaN cells
// become NaN (missing); a non-numeric or infinite cell, a number out of double's range or a row
// of the wrong width throws InputError (file:line:column). The file must be a regular file of
// at most kMaxInputFileBytes.
CsvTable read_csv(const std::string& path, bool header = true);

}  // namespace flexfly::io
