#pragma once
// How many OpenMP threads a loop of steps uses (the run loop, the packing's sweeps), chosen by
// measuring. A step has a dozen parallel
// regions; when another process holds one of the cores, every region waits at its barrier for the
// thread that is not running, and 2 threads on 2 cores with one busy take 2.4x the time of 1 thread
// (quick start at 2 1/s: 9.4-10.0 s against 3.9 s; OMP_WAIT_POLICY=passive takes 1.3x, and a
// bounded spin, GOMP_SPINCOUNT=10000, 3.5-4.4x). Results do not depend on the thread count
// (force_blocks.hpp), so the governor may change it between any two steps: it times a window of
// steps on the most threads and one on a single thread, keeps the faster, and times again when the
// kept one slows down (a neighbour arrived) or after a while (it may have left).
#include <omp.h>

#include <chrono>
#include <cstdint>
#include <string>

namespace kolsky {

class ThreadGovernor {
 public:
  // Windows last about this long (long enough to average a neighbour rebuild, short enough that a
  // window on the wrong count costs little).
  static constexpr double kWindowSeconds = 0.1;
  // Time again when the kept count's step takes this much longer than when it was chosen...
  static constexpr double kSlowdown = 1.25;
  // ... or after this long on one thread (a neighbour may have left) or on the most threads.
  static constexpr double kRecheckOneSeconds = 10.0, kRecheckMostSeconds = 60.0;

  // Up to `most_threads`; with 1 it does nothing at all.
  explicit ThreadGovernor(int most_threads) : most_(most_threads), current_(most_threads) {}

  bool active() const { return most_ > 1; }
  int threads() const { return current_; }

  // Called after every step of the run loop.
  void after_step() {
    if (!active()) return;
    ++steps_[current_ == 1 ? 0 : 1];
    if (++window_steps_ < window_length_) return;
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - window_start_).count();
    const double per_step = seconds / static_cast<double>(window_steps_);
    // The next window: about kWindowSeconds long.
    window_length_ = std::max<std::int64_t>(8, static_cast<std::int64_t>(kWindowSeconds / std::max(per_step, 1e-9)));
    switch (phase_) {
      case Phase::time_most:
        most_per_step_ = per_step;
        phase_ = Phase::time_one;
        set(1);
        break;
      case Phase::time_one: {
        // One thread must be clearly faster to be kept: on an idle machine the most threads win.
        const bool one = per_step < 0.95 * most_per_step_;
        kept_per_step_ = one ? per_step : most_per_step_;
        phase_ = Phase::kept;
        kept_since_ = now;
        set(one ? 1 : most_);
        break;
      }
      case Phase::kept: {
        const double age = std::chrono::duration<double>(now - kept_since_).count();
        if (per_step > kSlowdown * kept_per_step_ || age > (current_ == 1 ? kRecheckOneSeconds : kRecheckMostSeconds)) {
          phase_ = Phase::time_most;
          set(most_);
        }
        break;
      }
    }
    window_steps_ = 0;
    window_start_ = std::chrono::steady_clock::now();
  }

  // Back to the most threads (what follows the governed loop may use them all).
  void finish() {
    if (active()) set(most_);
  }

  // "2 threads", or "2 threads (1 for 63 % of the steps: a core was busy)".
  std::string account() const {
    const double all = static_cast<double>(steps_[0] + steps_[1]);
    std::string s = std::to_string(most_) + " thread" + (most_ > 1 ? "s" : "");
    if (active() && all > 0 && steps_[0] > 0.1 * all)
      s += " (1 for " + std::to_string(static_cast<int>(100.0 * steps_[0] / all + 0.5)) +
           " % of the steps: another process was using a core)";
    return s;
  }

 private:
  enum class Phase { time_most, time_one, kept };
  void set(int n) {
    current_ = n;
    omp_set_num_threads(n);
  }

  int most_ = 1, current_ = 1;
  Phase phase_ = Phase::time_most;
  std::int64_t window_steps_ = 0, window_length_ = 32;
  std::chrono::steady_clock::time_point window_start_ = std::chrono::steady_clock::now(), kept_since_;
  double most_per_step_ = 0.0, kept_per_step_ = 0.0;
  std::int64_t steps_[2] = {0, 0};  // on one thread, on more
};

}  // namespace kolsky
