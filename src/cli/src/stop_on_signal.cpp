#include "stop_on_signal.hpp"

#include <csignal>

namespace flexfly::cli {
namespace {

// Lock-free atomics: the only state a signal handler may touch.
std::atomic<bool> g_requested{false};
std::atomic<int> g_signal{0};
using Handler = void (*)(int);
Handler g_previous_int = SIG_DFL, g_previous_term = SIG_DFL;

extern "C" void on_stop_signal(int sig) {
  if (g_requested.load()) {  // the second signal: no more waiting for the step
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_signal.store(sig);
  g_requested.store(true);
}

}  // namespace

StopOnSignal::StopOnSignal() {
  static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);
  g_requested.store(false);
  g_signal.store(0);
  g_previous_int = std::signal(SIGINT, on_stop_signal);
  g_previous_term = std::signal(SIGTERM, on_stop_signal);
}

StopOnSignal::~StopOnSignal() {
  std::signal(SIGINT, g_previous_int == SIG_ERR ? SIG_DFL : g_previous_int);
  std::signal(SIGTERM, g_previous_term == SIG_ERR ? SIG_DFL : g_previous_term);
}

const std::atomic<bool>& StopOnSignal::requested() const { return g_requested; }

int StopOnSignal::signal_number() const { return g_signal.load(); }

}  // namespace flexfly::cli
