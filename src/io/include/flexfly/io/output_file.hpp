#pragma once
// Output files that are whole or absent. The bytes go to `path.part`, every write is checked,
// and commit() flushes, closes and renames the part over `path`, checking each step; a failure
// throws OutputError naming the file and the system's reason. A file that is never committed
// is removed; one that a killed process leaves as `path.part` is removed by
// prepare_output_folder() on the next run into that folder.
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
  explicit OutputFile(std::string path);  // creates path.part; OutputError if it cannot
  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&&) = delete;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  // not committed: the part is removed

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
  // Flush, close and rename path.part to path.
  void commit();
  bool is_open() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }

private:
  [[noreturn]] void fail(const std::string& what, int err);
  std::string path_, part_;
  int fd_ = -1;
  std::string buffer_;
};

// `content` written to `path` through an OutputFile: whole or not at all.
void write_file_atomically(const std::string& path, std::string_view content);

}  // namespace flexfly::io
