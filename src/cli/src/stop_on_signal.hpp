#pragma once
// SIGINT (Ctrl-C) and SIGTERM (a batch system's time limit) during a long run: the first asks
// the run to stop after the step in progress, so that it writes its checkpoint and can be
// continued; a second one ends the process at once.
#include <atomic>

namespace flexfly::cli {

class StopOnSignal {
 public:
  StopOnSignal();   // installs the handlers
  ~StopOnSignal();  // restores the ones before
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  const std::atomic<bool>& requested() const;
  int signal_number() const;  // the signal that asked to stop, 0 while none did
};

}  // namespace flexfly::cli
