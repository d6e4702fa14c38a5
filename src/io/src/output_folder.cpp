#include "flexfly/io/output_folder.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "flexfly/core/error.hpp"

namespace flexfly::io {
namespace fs = std::filesystem;
namespace {

// A part that OutputFile or a checkpoint left: NAME.EXT.part with an extension flexfly writes
// (a browser's download.part in a folder given as --output is kept).
bool is_stale_part(const fs::path& p) {
  if (p.extension() != ".part") return false;
  static const std::array<const char*, 11> kinds{".csv", ".json", ".toml", ".vtp", ".vts", ".vtm",
                                                 ".pvd", ".png", ".chk", ".md", ".txt"};
  const std::string inner = p.stem().extension().string();
  for (const char* k : kinds)
    if (inner == k) return true;
  return false;
}

void remove_stale_parts(const fs::path& dir, int depth) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (e.is_symlink(ec)) continue;
    if (e.is_directory(ec) && depth > 0) {
      remove_stale_parts(e.path(), depth - 1);
    } else if (e.is_regular_file(ec) && is_stale_part(e.path()) && !fs::remove(e.path(), ec)) {
      throw InputError(fmt::format("output folder {}: cannot remove the stale {}: {}", dir.string(),
                                   e.path().string(), ec.message()));
    }
  }
}

[[noreturn]] void cannot_create(const std::string& dir, const std::string& reason) {
  throw InputError(fmt::format("cannot create output folder {}: {}", dir, reason));
}

}  // namespace

void prepare_output_folder(const std::string& dir) {
  if (dir.empty()) cannot_create("''", "empty path");
  const fs::path p(dir);
  std::error_code ec;
  // A regular file on the path (the folder itself, or a parent) is named as such.
  for (fs::path q = p; !q.empty(); q = q.parent_path()) {
    if (fs::exists(q, ec) && !fs::is_directory(q, ec))
      cannot_create(dir, fmt::format("{} is a file, not a folder", q.string()));
    if (q == q.parent_path()) break;
  }
  fs::create_directories(p, ec);
  if (ec) cannot_create(dir, ec.message());
  // Writable: a probe file, created and removed (a read-only or virtual file system refuses it).
  const std::string probe = (p / ".flexfly-write-probe.part").string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) cannot_create(dir, fmt::format("cannot write in it: {}", std::strerror(errno)));
  const bool wrote = ::write(fd, "x", 1) == 1;
  const int err = errno;
  ::close(fd);
  ::unlink(probe.c_str());
  if (!wrote) cannot_create(dir, fmt::format("cannot write in it: {}", std::strerror(err)));
  remove_stale_parts(p, 2);
}

}  // namespace flexfly::io
