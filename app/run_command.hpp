#pragma once
// `kolsky run`: scene file -> specimen -> pipeline -> HDF5 + CSV output.
#include <string>
#include <vector>

namespace kolsky {

struct RunOptions {
  std::string scene_path;
  std::vector<std::string> overrides;  // --set KEY=VALUE
  std::string output_dir;  // empty: [output] directory, else out/<scene name>
  int threads = 0;         // 0: OpenMP default
  bool explain = false;
  bool quiet = false;      // no progress line
};

// Exit status: 0 completed, 1 output failed (disk full, ...), 2 bad input (nothing written),
// 3 run stopped by the watchdog.
int run_command(const RunOptions& options);

}  // namespace kolsky
