#pragma once
// A pool of `kolsky run` processes: each case of a sweep, a study or a calibration runs as its own
// process with its output and log in CASES_DIR/<name>, `parallel` at once, skipping cases whose
// run.h5 says completed for the same scene and overrides (so an interrupted sweep resumes where it
// stopped, and a rerun with other --set values or targets into the same directory reruns what
// changed). Ctrl-C / SIGTERM are passed on to the running cases, which write what they have.
#include <string>
#include <vector>

#include "sweep_plan.hpp"

namespace kolsky {

struct PoolOptions {
  std::string cases_dir;
  int parallel = 1, threads_per_run = 1;
  std::string program;  // the kolsky binary; empty: this program
  std::string tag;      // prefixed to each console line, e.g. "[rank 0] "
};

// Returns when every case has finished or an interrupt arrived.
void run_case_pool(const std::vector<const SweepCase*>& cases, const PoolOptions& options);

// The run directory of a case, and whether its run.h5 is a completed run of this case (its scene
// and its overrides).
std::string case_dir(const std::string& cases_dir, const SweepCase& c);
bool run_completed(const std::string& run_dir, const SweepCase& c);

}  // namespace kolsky
