#pragma once
// `kolsky sweep SWEEP.toml`: runs every case of a sweep (analysis/sweep_plan.hpp) as its own
// `kolsky run` process, a pool of them sharing the cores, skipping the cases that already completed,
// and writes the sweep's tables. Under mpirun (or srun) the cases are dealt out over the ranks
// (case k to rank k mod N), each rank runs its own pool, and rank 0 writes the tables once all are
// done; the output directory must be on a filesystem every rank sees.
#include <string>

namespace kolsky {

struct SweepOptions {
  std::string sweep_path;
  int parallel_runs = 0;    // 0: the sweep file's
  int threads_per_run = 0;  // 0: the sweep file's
  std::string program;      // the kolsky binary that runs each case; default: this program
};

// Exit status: 0 all cases completed; 3 some stopped (the tables hold what finished); 2 bad input.
int sweep_command(const SweepOptions& options);

}  // namespace kolsky
