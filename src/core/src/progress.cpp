#include "flexfly/core/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "flexfly/core/log.hpp"

namespace flexfly {

std::string format_duration(double s) {
  if (!(s >= 0)) return "?";
  if (s < 60) return fmt::format("{:.1f}s", s);
  const long t = static_cast<long>(s + 0.5);
  if (t < 3600) return fmt::format("{}m{:02d}s", t / 60, static_cast<int>(t % 60));
  return fmt::format("{}h{:02d}m", t / 3600, static_cast<int>((t % 3600) / 60));
}

Progress::Progress(std::string label, double total, bool enabled, double begin)
    : label_(std::move(label)), total_(total), begin_(begin), enabled_(enabled),
      tty_(isatty(fileno(stderr)) != 0), start_(std::chrono::steady_clock::now()),
      last_(start_) {}

// Left without finish() (an exception): clear the bar but do not report the loop as done.
Progress::~Progress() {
  if (enabled_ && !finished_ && tty_) std::fprintf(stderr, "\r\033[K");
}

void Progress::update(double done, const std::string& extra) {
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (since_last < (tty_ ? 0.2 : 10.0)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double frac = total_ > 0 ? std::clamp(done / total_, 0.0, 1.0) : 0.0;
  const double rate = done > begin_ ? (done - begin_) / elapsed : 0;
  const double left = rate > 0 ? (total_ - std::min(done, total_)) / rate : -1;
  if (tty_) {
    const int width = 30, filled = static_cast<int>(frac * width);
    std::fprintf(stderr, "\r%s [%s%s] %5.1f%% left %s %s\033[K", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
                 100 * frac, format_duration(left).c_str(), extra.c_str());
    std::fflush(stderr);
  } else {
    log::info("{}: {:.1f}% done, {} elapsed, about {} left {}", label_, 100 * frac,
              format_duration(elapsed), format_duration(left), extra);
  }
}

void Progress::finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_) std::fprintf(stderr, "\r\033[K");
  log::info("{}: done in {}", label_, format_duration(elapsed));
}

}  // namespace flexfly
