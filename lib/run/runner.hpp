#pragma once
// The run loop: advances the pipeline until a stop condition holds, samples the series, shows
// progress on stderr, and turns an abort into a status that the output keeps.
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "interrupt.hpp"
#include "engine/thread_governor.hpp"
#include "io/output_error.hpp"
#include "io/series_recorder.hpp"
#include "engine/simulation.hpp"

namespace kolsky {

struct StopCondition {
  std::function<std::optional<std::string>()> reached;  // the reason, when the run should stop
  std::function<double()> fraction;                      // how far towards it, 0..1 (progress)
};

// When the loop writes a checkpoint (checkpoint.hpp): every N steps, every T seconds of wall time,
// and when a signal asks the run to stop. `write` gets the wall seconds of this part of the run.
struct CheckpointSchedule {
  std::optional<std::int64_t> every_steps;
  double interval_wall_s = 0.0;  // 0: not by the clock
  bool on_signal = false;
  std::function<void(double wall_seconds)> write;  // empty: no checkpoints
};

struct RunResult {
  std::string status = "completed";  // or "aborted: <why>"
  std::string stop_reason;
  double wall_seconds = 0.0;
  std::string output_error;  // the run stopped because its output could not be written (exit status 1)
  std::string threads = "1 thread";  // how many it used (thread_governor.hpp)
  bool aborted() const { return status != "completed"; }
};

template <int D>
class Runner {
 public:
  Runner(Simulation<D>& sim, SeriesRecorder& rec) : sim_(sim), rec_(rec) {}
  std::vector<StopCondition> stops;
  bool progress = true;
  double progress_interval_s = 10.0;  // for a non-terminal stderr
  CheckpointSchedule checkpoints;
  // Let the thread governor use fewer threads than OpenMP's maximum while that is faster.
  bool adapt_threads = false;

  void install_recorder() {
    sim_.pipeline.add({"record_series", "samples " + std::to_string(rec_.columns().size()) + " series columns",
                       Hook::sample, [this](std::int64_t) { rec_.sample(); }, sim_.sample_every});
  }

  RunResult run() {
    RunResult res;
    const auto t0 = std::chrono::steady_clock::now();
    auto last = t0;
    const bool tty = isatty(fileno(stderr));
    std::int64_t last_step = sim_.step;
    auto last_checkpoint = t0;
    const auto fraction = [this] {
      double frac = 0.0;
      for (auto& s : stops) frac = std::max(frac, s.fraction());
      return frac;
    };
    const double start_fraction = fraction();  // above 0 for a resumed run
    const int most_threads = omp_get_max_threads();
    ThreadGovernor governor(adapt_threads ? most_threads : 1);
    const auto since = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    // Split over ranks, every rank must stop, and write a checkpoint, at the same step: what one rank
    // saw (a signal, its clock) is agreed on every 256 steps (RankExchange::max).
    RankExchange* const ranks = sim_.exchange;
    const auto agreed = [ranks](double mine) { return ranks ? ranks->max(mine) : mine; };
    const bool show = progress && (!ranks || ranks->rank() == 0);
    auto checkpoint = [&](std::chrono::steady_clock::time_point now) {
      checkpoints.write(since(t0, now));
      last_checkpoint = now;
    };
    try {
      for (;;) {
        std::optional<std::string> why;
        for (auto& s : stops)
          if ((why = s.reached())) break;
        if (why) {
          res.stop_reason = *why;
          break;
        }
        int sig = interrupt_signal().load(std::memory_order_relaxed);
        if (ranks) sig = (sim_.step & 255) == 0 ? static_cast<int>(agreed(sig)) : 0;
        if (sig) [[unlikely]] {
          res.status = std::string("aborted: interrupted by ") + signal_name(sig) + " at step " + std::to_string(sim_.step);
          if (checkpoints.write && checkpoints.on_signal) {
            checkpoint(std::chrono::steady_clock::now());
            res.status += " (checkpoint written: continue with --resume)";
          }
          break;
        }
        sim_.advance();
        governor.after_step();
        if (checkpoints.write) [[unlikely]] {
          if (checkpoints.every_steps && sim_.step % *checkpoints.every_steps == 0) {
            checkpoint(std::chrono::steady_clock::now());
          } else if (checkpoints.interval_wall_s > 0.0 && (sim_.step & 255) == 0) {
            const auto now = std::chrono::steady_clock::now();
            if (agreed(since(last_checkpoint, now) >= checkpoints.interval_wall_s ? 1.0 : 0.0) > 0.0) checkpoint(now);
          }
        }
        if (show && (sim_.step & 255) == 0) {
          const auto now = std::chrono::steady_clock::now();
          const double interval = since(last, now);
          if (interval >= (tty ? 0.5 : progress_interval_s)) {
            const double frac = fraction();
            const double elapsed = since(t0, now);
            const double rate = (sim_.step - last_step) / interval;
            const double left = frac > start_fraction ? elapsed * (1.0 - frac) / (frac - start_fraction) : 0.0;
            std::fprintf(stderr, "%s[%5.1f %%] t = %.4g s, step %lld, %.0f steps/s, about %.0f s left%s",
                         tty ? "\r" : "", 100.0 * frac, sim_.time_s, static_cast<long long>(sim_.step), rate, left,
                         tty ? "   " : "\n");
            last = now;
            last_step = sim_.step;
          }
        }
      }
    } catch (const SimulationAborted& e) {
      res.status = std::string("aborted: ") + e.what();
    } catch (const OutputError& e) {
      res.status = std::string("aborted: output failed: ") + e.what();
      res.output_error = e.what();
    }
    if (show && tty) std::fprintf(stderr, "\n");
    governor.finish();
    res.threads = adapt_threads ? governor.account() : std::to_string(most_threads) + (most_threads > 1 ? " threads" : " thread");
    res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  }

 private:
  Simulation<D>& sim_;
  SeriesRecorder& rec_;
};

}  // namespace kolsky
