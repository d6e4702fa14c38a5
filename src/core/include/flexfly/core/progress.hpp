#pragma once
// Progress of a long loop: a bar with the estimated time left when stderr is a terminal,
// a plain log line every few seconds otherwise (so that CI logs stay readable).
#include <chrono>
#include <string>

namespace flexfly {

class Progress {
public:
  // `begin`: the units already done when the loop starts (a restarted run), left out of the
  // rate that estimates the time left.
  Progress(std::string label, double total, bool enabled = true, double begin = 0);
  ~Progress();
  // Report that `done` of `total` units are finished; `extra` is shown after the bar.
  void update(double done, const std::string& extra = "");
  void finish();  // logs "done in ..."; the destructor does not (a loop left by an exception)

private:
  std::string label_;
  double total_, begin_;
  bool enabled_, tty_, finished_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

// "1h02m", "3m05s", "12.3s"
std::string format_duration(double seconds);

}  // namespace flexfly
