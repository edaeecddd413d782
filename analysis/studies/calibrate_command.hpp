#pragma once
// `kolsky calibrate SCENE --E 3.5GPa --f-c 5MPa [--f-t 1MPa --tension-scene DISC.toml]`: scales the
// scene's contact moduli and bond strengths (analysis/calibration.hpp) until its platen run gives the
// target E and f_c (and the Brazilian scene the target f_t), each iteration a `kolsky run` of each in
// OUT/iteration-<k>[-tension], reported as it finishes and tabled in OUT/calibration.csv; the result
// is the --set lines in OUT/calibrated.txt.
#include <string>
#include <vector>

namespace kolsky {

struct CalibrateOptions {
  std::string scene_path;
  std::vector<std::string> overrides;  // --set, for every run
  std::string E, f_c;                  // targets, e.g. "3.5 GPa", "5 MPa"
  std::string f_t;                     // optional splitting tensile strength target, e.g. "1 MPa"
  std::string tension_scene;           // the Brazilian scene that measures f_t (same interfaces)
  double tolerance = 0.02;
  int max_iterations = 8;
  std::string output_dir;  // default out/calibrate-<scene name>
  int threads = 1;
  std::string program;  // the kolsky binary; default: this program
};

// Exit status: 0 converged; 3 not within the tolerance after max_iterations, or a run stopped or measured
// no E / f_c / f_t to calibrate on; 2 bad input.
int calibrate_command(const CalibrateOptions& options);

}  // namespace kolsky
