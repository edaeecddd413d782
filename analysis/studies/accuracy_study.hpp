#pragma once
// What accuracy costs in time: a case run over ladders of numerical settings ("knobs"),
// each value's wall time and steps against the error of the quantities a user reads (f_c, strain at
// f_c, E, DIF, broken fraction, fragment x_50, SHPB plateau rate) relative to the knob's finest value,
// beside a noise floor: the same quantities after a 1 ppm change of the time step, which is how much a
// brittle specimen amplifies round-off (a peak is a near-tie between cracks). This file plans the
// runs; study_command.cpp runs them and study_results.cpp turns their results into errors. The
// engine's knobs are here; a loading adds the knobs of its own numerics (LoadingScene::study_knobs).
#include <optional>
#include <string>
#include <vector>

#include "run/study_knob.hpp"
#include "study_run.hpp"

namespace kolsky {

// What the planner needs to know of the scene (read by the caller from the parsed scene).
struct StudyFacts {
  int dimension = 2;
  bool generated = false;     // particles generated (r_min, r_max known) rather than imported
  double r_min_m = 0.0, r_max_m = 0.0;
  std::optional<double> depth_m;     // 2D depth given in the scene (else the mean diameter: scales itself)
  std::optional<double> min_gap_m;   // the mesostructure's min_gap if the scene has a mesostructure
  double damping_alpha = 0.0;
  double safety_factor = 0.5;
  bool fixed_step = false;           // time_step.fixed or rule = "paper": no safety-factor ladder
  double stable_dt_s = 0.0;          // the base run's step
  std::optional<double> prescribed_rate_per_s;  // the loading's (the paper's step 1e-8 s / rate)
  bool sample_every_given = false;
  long samples = 2000;
  double skin_m = 0.0;               // neighbours.skin given in the scene (0: the engine's: 0.3 mean radius in 2D, chosen in 3D)
  std::vector<Knob> loading_knobs;   // the loading's own, for this base (LoadingScene::study_knobs)
  std::vector<VaryKey> loading_vary_keys;
};

// The default knobs that apply to the case: dt, resolution, damping, skin, the loading's own (an SHPB's
// bars, a platen's mass_scaling), samples and noise. `only` (if not empty) selects among them; an
// unknown name throws std::invalid_argument listing the valid ones.
std::vector<Knob> default_knobs(const StudyFacts& facts, const std::vector<std::string>& only = {});

// A knob from `--vary KEY=v1,v2,...`. KEY is a scene key or "resolution" (factors on the sphere radii).
// The reference is known for the keys of the default knobs (smallest step, skin, damping and radius
// factor; most samples) and the loading's (StudyFacts::loading_vary_keys); for any other key it is
// the first value.
Knob knob_from_vary(const std::string& spec, const StudyFacts& facts);

// "KEY=a,b" -> ("KEY", {"a", "b"}); values may be quoted. Throws std::invalid_argument.
std::pair<std::string, std::vector<std::string>> split_vary(const std::string& spec);

}  // namespace kolsky
