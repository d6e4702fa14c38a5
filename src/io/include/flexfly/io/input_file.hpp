#pragma once
// Reading an input file whole, with the checks every reader shares: a regular file (not a
// folder, a device or a pipe), readable, and of bounded size (/dev/zero would never end).
#include <cstddef>
#include <string>

namespace flexfly::io {

inline constexpr std::size_t kMaxInputFileBytes = std::size_t(256) << 20;  // data files
inline constexpr std::size_t kMaxCaseFileBytes = std::size_t(16) << 20;    // case files

// The file's bytes; InputError "PATH: expected <what> ..., found ..." otherwise.
std::string read_input_file(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes,
                            const std::string& what = "a readable regular file");

}  // namespace flexfly::io
