#include "flexfly/io/input_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "flexfly/core/error.hpp"

namespace flexfly::io {
namespace fs = std::filesystem;
namespace {
std::string kind_of(const fs::file_status& s) {
  switch (s.type()) {
    case fs::file_type::not_found: return "no such file";
    case fs::file_type::directory: return "a folder";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::fifo: return "a pipe";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}
}  // namespace

std::string read_input_file(const std::string& path, std::size_t max_bytes, const std::string& what) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() != fs::file_type::regular)
    throw InputError(fmt::format("{}: expected {}, found {}", path, what,
                                 ec && st.type() != fs::file_type::not_found ? ec.message() : kind_of(st)));
  const auto size = fs::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw InputError(fmt::format("{}: expected {} of at most {} MiB, found {:.1f} MiB", path, what,
                                 max_bytes >> 20, double(size) / (1 << 20)));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot read: {}", path, std::strerror(errno)));
  // Read at most max_bytes + 1: a file that grows or reports no size (/proc) stays bounded.
  std::string data;
  char chunk[1 << 16];
  while (in && data.size() <= max_bytes) {
    in.read(chunk, sizeof chunk);
    data.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(fmt::format("{}: read failed: {}", path, std::strerror(errno)));
  if (data.size() > max_bytes)
    throw InputError(fmt::format("{}: expected {} of at most {} MiB, found more", path, what, max_bytes >> 20));
  return data;
}

}  // namespace flexfly::io
