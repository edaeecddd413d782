#pragma once
// A sweep: a base scene and the values to vary (their product), plus explicit cases, read
// from a sweep file (docs/scene.md, "Sweep files"). Each case is a scene and its --set overrides;
// cases that share the values of the `group_by` keys form a group with its own DIF reference.
#include <string>
#include <vector>

namespace kolsky {

struct SweepCase {
  std::string name;                    // file-name safe, unique
  std::string scene;                   // path
  std::vector<std::string> overrides;  // KEY=VALUE
  std::string group;                   // "" when group_by is empty
};

struct SweepPlan {
  std::string path, output_dir;
  int parallel_runs = 1, threads_per_run = 1;  // runs at once on one machine (per MPI rank), threads each
  std::vector<std::string> group_by;
  std::string f_cm = "45 MPa";
  bool report = true;  // draw the report's figures of all cases at the end (kolsky report)
  std::vector<SweepCase> cases;
};

// Throws InputError naming the file, key and line. Does not parse the cases' scenes (the caller does).
SweepPlan read_sweep_plan(const std::string& path);

// "rate 0.1 1/s" -> "0.1_1_s": letters, digits, '.', '-' kept, the rest '_'.
std::string file_safe(const std::string& text);

}  // namespace kolsky
