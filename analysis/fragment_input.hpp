#pragma once
// The input of the fragment analysis read from a run.h5: particles and bonds (written at the end of
// every run) with the positions and bond states of one snapshot (/snapshots/peak or /snapshots/end).
#include <string>
#include <vector>

#include "fragments.hpp"

namespace kolsky {

// Throws InputError naming the file and what is missing.
FragmentInput read_fragment_input(const std::string& run_h5_path, const std::string& snapshot);
std::vector<std::string> snapshot_names(const std::string& run_h5_path);  // those the file has

}  // namespace kolsky
