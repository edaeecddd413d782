#pragma once
// `kolsky study accuracy SCENE`: the scene run over ladders of numerical settings (analysis/
// accuracy_study.hpp), each run a `kolsky run` process of the case pool (resumable), then a table of
// cost against error per knob and rate (OUT/study.csv, OUT/study.h5), a recommendation per knob
// (OUT/recommendations.txt) and an error-against-time figure per rate (OUT/study-<rate>.png).
#include <string>
#include <vector>

namespace kolsky {

struct StudyOptions {
  std::string scene_path;
  std::vector<std::string> overrides;  // --set, for every run
  std::vector<std::string> vary;       // --vary KEY=v1,v2,...
  std::vector<std::string> knobs;      // --knobs: default knobs to run (all that apply when empty and no --vary)
  std::vector<std::string> rates;      // --rates: platen strain rates (default: the scene's)
  std::string output_dir;              // default out/study-<scene name>
  int seeds = 1;                       // runs per setting with seeds base, base+1, ...: errors of means, +- their standard error
  int parallel_runs = 1, threads_per_run = 1;
  bool figures = true;
  std::string program;  // the kolsky binary that runs each case; default: this program
};

// Exit status: 0 every run completed; 3 some stopped (the table says which); 2 bad input.
int study_command(const StudyOptions& options);

}  // namespace kolsky
