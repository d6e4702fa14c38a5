#include "flexfly/io/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "flexfly/core/error.hpp"

namespace flexfly::io {
namespace {

constexpr std::size_t kBufferBytes = 1 << 16;

// The FLEXFLY_FAIL_WRITE_AFTER_BYTES test hook: the budget of bytes, -1 for none.
long long write_budget() {
  static const long long budget = [] {
    const char* v = std::getenv("FLEXFLY_FAIL_WRITE_AFTER_BYTES");
    if (!v || !*v) return -1LL;
    char* end = nullptr;
    const long long n = std::strtoll(v, &end, 10);
    return (*end == '\0' && n >= 0) ? n : -1LL;
  }();
  return budget;
}
std::atomic<long long> bytes_written{0};

// write(2) of all of `data`, or the errno of the failure.
int write_all(int fd, const char* data, std::size_t n) {
  const long long budget = write_budget();
  while (n > 0) {
    std::size_t allowed = n;
    if (budget >= 0) {
      const long long left = budget - bytes_written.load();
      if (left <= 0) return ENOSPC;
      allowed = std::min<std::size_t>(n, static_cast<std::size_t>(left));
    }
    const ssize_t w = ::write(fd, data, allowed);
    if (w < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    bytes_written += w;
    data += w;
    n -= static_cast<std::size_t>(w);
  }
  return 0;
}

}  // namespace

OutputFile::OutputFile(std::string path, Mode mode)
    : path_(std::move(path)), part_(mode == Mode::atomic ? path_ + ".part" : path_), mode_(mode) {
  fd_ = ::open(part_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputError(fmt::format("{}: cannot create {}: {}", path_, part_, std::strerror(errno)));
  buffer_.reserve(kBufferBytes);
}

OutputFile::OutputFile(OutputFile&& o) noexcept
    : path_(std::move(o.path_)), part_(std::move(o.part_)), mode_(o.mode_), fd_(o.fd_), flushed_(o.flushed_),
      buffer_(std::move(o.buffer_)) {
  o.fd_ = -1;
}

OutputFile::~OutputFile() {
  if (fd_ < 0) return;
  if (mode_ == Mode::growing) {
    // Rows still buffered go out; a failed write is cut back to the whole rows of the last flush.
    if (!buffer_.empty() && write_all(fd_, buffer_.data(), buffer_.size()) != 0) {
      const int rc = ::ftruncate(fd_, static_cast<off_t>(flushed_));
      (void)rc;  // a destructor cannot report; the file then ends in a cut row
    }
    ::close(fd_);
    return;
  }
  ::close(fd_);
  ::unlink(part_.c_str());
}

void OutputFile::fail(const std::string& what, int err) {
  if (fd_ >= 0) {
    // A growing file keeps the whole rows of the last flush; an atomic one is not left behind.
    if (mode_ == Mode::growing) {
      const int rc = ::ftruncate(fd_, static_cast<off_t>(flushed_));
      (void)rc;  // the error of the write is the one to report
    }
    ::close(fd_);
  }
  fd_ = -1;
  buffer_.clear();
  if (mode_ == Mode::atomic) ::unlink(part_.c_str());
  throw OutputError(fmt::format("{}: {}: {}", path_, what, std::strerror(err)));
}

void OutputFile::write(std::string_view text) {
  if (fd_ < 0) throw OutputError(fmt::format("{}: write after the file was closed", path_));
  buffer_.append(text);
  if (buffer_.size() >= kBufferBytes) flush();
}

void OutputFile::flush() {
  if (fd_ < 0) throw OutputError(fmt::format("{}: write after the file was closed", path_));
  if (const int err = write_all(fd_, buffer_.data(), buffer_.size())) fail("write failed", err);
  flushed_ += static_cast<long long>(buffer_.size());
  buffer_.clear();
}

void OutputFile::commit() {
  flush();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int err = errno;
    if (mode_ == Mode::atomic) ::unlink(part_.c_str());
    throw OutputError(fmt::format("{}: closing failed: {}", path_, std::strerror(err)));
  }
  if (mode_ == Mode::growing) return;
  if (std::rename(part_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    ::unlink(part_.c_str());
    throw OutputError(fmt::format("{}: cannot rename {} to it: {}", path_, part_, std::strerror(err)));
  }
}

void write_file_atomically(const std::string& path, std::string_view content) {
  OutputFile f(path);
  f.write(content);
  f.commit();
}

}  // namespace flexfly::io
