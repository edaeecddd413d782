#pragma once
// The ranks of an MPI launch (mpirun, srun) as the engine's RankExchange (engine/rank_exchange.hpp).
// MPI is optional at build time; a build without it refuses a launch on several ranks instead of
// running the same scene on each of them.
#include <memory>

#include "engine/rank_exchange.hpp"

namespace kolsky {

// Whether an MPI launcher started this process (its environment says so; MPI is not touched).
bool started_by_mpi_launcher();

// This process's ranks, MPI initialised (and finalised when the last exchange goes); null when no
// launcher started it or it started one rank. Throws std::runtime_error if a launcher started
// several ranks of a build without MPI.
std::unique_ptr<RankExchange> start_launched_ranks();

// The ranks of a launch that deals out whole runs (a sweep's cases): MPI initialised when a
// launcher started the process (a lone process needs none), finalised by finish_dealt_ranks().
struct LaunchedRanks {
  int rank = 0, size = 1;
  bool mpi = false;
};
LaunchedRanks start_dealt_ranks();
void wait_for_all(const LaunchedRanks& ranks);  // a barrier
void finish_dealt_ranks(const LaunchedRanks& ranks);

}  // namespace kolsky
