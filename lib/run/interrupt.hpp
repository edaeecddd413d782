#pragma once
// A request to stop the run from outside (Ctrl-C, or SIGTERM from a batch system at its time limit).
// The program's signal handler only sets the flag; the run loop sees it between steps and ends the run
// as an abort, so everything recorded until then is written like any other stopped run.
#include <atomic>
#include <csignal>

namespace kolsky {

// 0, or the number of the signal that asked the run to stop.
inline std::atomic<int>& interrupt_signal() {
  static std::atomic<int> signal_number{0};
  return signal_number;
}

// Async-signal-safe: a lock-free atomic store and nothing else.
extern "C" inline void kolsky_request_interrupt(int signal_number) {
  interrupt_signal().store(signal_number, std::memory_order_relaxed);
}

// SIGINT and SIGTERM stop the run cleanly; a second SIGINT while stopping ends the program at once.
inline void install_interrupt_handlers() {
  static_assert(std::atomic<int>::is_always_lock_free);
  struct sigaction sa {};
  sa.sa_handler = kolsky_request_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

inline const char* signal_name(int s) {
  switch (s) {
    case SIGINT: return "SIGINT (Ctrl-C)";
    case SIGTERM: return "SIGTERM (a batch system's time limit, or kill)";
    default: return "a signal";
  }
}

}  // namespace kolsky
