#pragma once
// `kolsky dif RUNS... [--reference RUN]`: the DIF table of finished runs against CEB-FIP MC1990 and
// fib MC2010 (dif_table.hpp), printed and written as CSV and HDF5.
#include <string>
#include <vector>

namespace kolsky {

struct DifCommandOptions {
  std::vector<std::string> inputs;  // run.h5 files, or directories searched for run.h5
  std::string reference;            // default: dif_table.hpp default_reference
  std::string f_cm = "45 MPa";
  std::string normalisation = "reference";
  double band = 0.25;
  std::string output = "dif";       // writes OUTPUT.csv and OUTPUT.h5
};

// Exit status: 0, or 2 for bad input (no runs, a file that is not a run, an unknown reference).
int dif_command(const DifCommandOptions& options);

// The run.h5 files named by the inputs (directories searched recursively), sorted, each once.
std::vector<std::string> find_run_files(const std::vector<std::string>& inputs);

}  // namespace kolsky
