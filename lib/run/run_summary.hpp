#pragma once
// A run's Measurement in its run file, and what a table needs of one run read back: /summary holds
// the Measurement's fields as attributes (written by the run layer from the loading's account,
// docs/output.md), /meta the run's status, scene and overrides. Tables, figures, studies and
// calibration read runs through this, whatever their loading.
#include <string>

#include "io/run_file.hpp"
#include "measurement.hpp"

namespace kolsky {

// Writes /summary.
void write_summary(RunFile& file, const Measurement& m);

struct RunSummary : Measurement {
  std::string path;
  std::string label;    // the scene's name and its --set overrides
  std::string loading;  // the registered section of its loading ("platen", "shpb", ...)
  std::string status;   // "completed" or "aborted: ..."
  double wall_seconds = 0.0;
  bool completed() const { return status == "completed"; }
  // Set whenever a summary was read: read_run_summary refuses a run that measured no strength.
  double strength() const { return strength_Pa.value_or(0.0); }
  double rate() const { return rate_per_s.value_or(0.0); }
};

// Throws InputError naming the file and what is missing if it is not a run that measured a strength
// (a run without a loading, a run whose loading measured nothing, a file of an older kolsky).
RunSummary read_run_summary(const std::string& run_h5_path);

}  // namespace kolsky
