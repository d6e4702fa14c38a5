#pragma once
// Errors that reach the user. Each names where the problem is (file, line, key, block, cell,
// node, step) and what was expected, so that a run stops with a message a person can act on.
#include <stdexcept>
#include <string>

namespace flexfly {

// Bad input: a case file, a data file or a command-line value. Raised before any computation.
class InputError : public std::runtime_error {
public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// A solver that cannot go on: divergence, a non-converging Newton iteration, a negative volume.
class SolverError : public std::runtime_error {
public:
  explicit SolverError(const std::string& message) : std::runtime_error(message) {}
};

// An output file that cannot be written whole: a full disk, a read-only or missing folder. The
// message names the file and the system's reason.
class OutputError : public std::runtime_error {
public:
  explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

// "file:line: key: expected ..., found ..." — the one format of input errors.
std::string input_message(const std::string& file, int line, const std::string& key,
                          const std::string& expected, const std::string& found);

}  // namespace flexfly
