#pragma once
// A read that must not hang the reader. HDF5 can loop forever inside its metadata cache on a file
// that two writers damaged, ignoring signals; a reader of many run files (sweep, dif) would then
// hang with it. So a file is first read in a child process that is killed if it takes longer than
// a bound: the parent learns within seconds whether the file can be read at all.
#include <functional>
#include <string>

namespace kolsky {

enum class BoundedResult { ok, failed, timed_out };

// Runs `work` in a forked child (it returns true for success) and waits at most `seconds` for it.
// The child must not use threads (OpenMP's pool does not survive a fork).
BoundedResult run_bounded(const std::function<bool()>& work, double seconds);

// Opens a run file read-only in a child and reads its whole structure (every group, dataset and
// attribute header); throws InputError naming the file when that fails or does not finish within
// `seconds`.
void require_readable_run_file(const std::string& path, double seconds = 10.0);

}  // namespace kolsky
