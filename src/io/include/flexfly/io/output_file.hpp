#pragma once
// Output files that are whole or absent. An atomic file (the default) goes to `path.part`, every
// write is checked, and commit() flushes, closes and renames the part over `path`, checking each
// step; a failure throws OutputError naming the file and the system's reason. A file that is
// never committed is removed; one that a killed process leaves as `path.part` is removed by
// prepare_output_folder() on the next run into that folder.
//
// A growing file (a time series written row by row, which a restart after a kill reads back) is
// written in place: each flush() hands whole rows to the file system, and a failed write cuts
// the file back to what the last flush left (whole rows) before it throws. Killed at any moment,
// the file holds whole rows.
//
// Test hook: with the environment variable FLEXFLY_FAIL_WRITE_AFTER_BYTES=N, writes fail with
// ENOSPC (a full disk) once the process has written N bytes through OutputFile.
#include <concepts>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace flexfly::io {

class OutputFile {
public:
  enum class Mode { atomic, growing };
  // Creates path.part (atomic) or path (growing); OutputError if it cannot.
  explicit OutputFile(std::string path, Mode mode = Mode::atomic);
  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&&) = delete;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  // not committed: an atomic file's part is removed, a growing file closed

  void write(std::string_view text);
  OutputFile& operator<<(std::string_view s) {
    write(s);
    return *this;
  }
  OutputFile& operator<<(char c) {
    write(std::string_view(&c, 1));
    return *this;
  }
  template <std::integral T>
    requires(!std::same_as<T, char> && !std::same_as<T, bool>)
  OutputFile& operator<<(T v) {
    write(fmt::format("{}", v));
    return *this;
  }
  // Hands the buffered bytes to the file system (checked): the rows of a file that grows
  // during a run reach path.part as they are written.
  void flush();
  // Flush and close; an atomic file's part is renamed to path.
  void commit();
  bool is_open() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }

private:
  [[noreturn]] void fail(const std::string& what, int err);
  std::string path_, part_;  // part_ is path_ for a growing file
  Mode mode_ = Mode::atomic;
  int fd_ = -1;
  long long flushed_ = 0;  // bytes in the file after the last flush
  std::string buffer_;
};

// `content` written to `path` through an OutputFile: whole or not at all.
void write_file_atomically(const std::string& path, std::string_view content);

}  // namespace flexfly::io
