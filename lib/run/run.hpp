#pragma once
// A whole run of a scene, as `kolsky run` does it: parse and build (scene_run.hpp), write
// OUT/run.h5 and OUT/series.csv while it runs, then the final state, the snapshots, the loading's
// results and /summary; the console account goes to `out`, progress and the header to `err`.
#include <ostream>
#include <string>
#include <vector>

namespace kolsky {

struct RunRequest {
  std::string scene_path;
  std::vector<std::string> overrides;  // --set KEY=VALUE
  std::string output_dir;              // empty: the scene's [output] directory, else out/<scene name>
  int threads = 0;                     // the most threads; 0: OpenMP's default
  // Always `threads` threads; otherwise fewer while that is faster (a busy core, thread_governor.hpp).
  bool fixed_threads = false;
  bool explain = false;                // print the specimen, time step and pipeline, and stop
  bool quiet = false;                  // no progress line
  // Continue from the output directory's latest checkpoint (checkpoint.hpp); without one, start
  // from step 0 (a batch job's first try and its requeued ones run the same command).
  bool resume = false;
};

// Exit status: 0 completed (or, with resume, already completed), 1 output failed (disk full, ...),
// 2 bad input or an output directory another run is writing (nothing written), 3 stopped (watchdog
// or interrupt: what was recorded is kept, and an interrupt leaves a checkpoint to resume from).
int run_scene(const RunRequest& request, std::ostream& out, std::ostream& err);

}  // namespace kolsky
