#pragma once
// What accuracy costs in time (issue 6): a case run over ladders of numerical settings ("knobs"),
// each value's wall time and steps against the error of the quantities a user reads (f_c, strain at
// f_c, E, DIF, broken fraction, fragment x_50, SHPB plateau rate) relative to the knob's finest value,
// beside a noise floor: the same quantities after a 1 ppm change of the time step, which is how much a
// brittle specimen amplifies round-off (a peak is a near-tie between cracks). This file plans the
// runs and turns their results into errors; app/study_command runs them.
#include <optional>
#include <string>
#include <vector>

#include "study_run.hpp"

namespace kolsky {

// What the planner needs to know of the scene (read by the caller from the parsed scene).
struct StudyFacts {
  std::string loading;        // "platen" or "shpb"
  int dimension = 2;
  bool generated = false;     // particles generated (r_min, r_max known) rather than imported
  double r_min_m = 0.0, r_max_m = 0.0;
  std::optional<double> depth_m;     // 2D depth given in the scene (else the mean diameter: scales itself)
  std::optional<double> min_gap_m;   // the mesostructure's min_gap if the scene has a mesostructure
  double damping_alpha = 0.0;
  double safety_factor = 0.5;
  bool fixed_step = false;           // time_step.fixed or rule = "paper": no safety-factor ladder
  double stable_dt_s = 0.0;          // the base run's step
  double platen_rate_per_s = 0.0;    // platen runs
  bool sample_every_given = false;
  long samples = 2000;
  double skin_m = 0.0;               // neighbours.skin given in the scene (0: the default, 0.3 mean radius)
  double bar_max_cell_m = 1e-3;      // SHPB runs
  double bar_wave_speed_m_s = 0.0;
};

struct KnobValue {
  std::string label;                   // as printed, e.g. "0.2" or "paper"
  std::vector<std::string> overrides;  // KEY=VALUE over the base scene; empty: the base run itself
  bool reference = false;              // the knob's finest value: errors are measured against it
};

struct Knob {
  std::string name;  // short: dt, resolution, damping, skin, bars, mass_scaling, samples, noise, or the --vary key
  std::string what;  // in words, with the unit of the values
  std::vector<KnobValue> values;
  std::string note;  // why a value was left out, if one was
};

// The default knobs that apply to the case. Names: dt, resolution, damping, skin, bars, mass_scaling,
// samples (and noise, always). `only` (if not empty) selects among them; an unknown name throws
// std::invalid_argument listing the valid ones.
std::vector<Knob> default_knobs(const StudyFacts& facts, const std::vector<std::string>& only = {});

// A knob from `--vary KEY=v1,v2,...`. KEY is a scene key or "resolution" (factors on the sphere radii).
// The reference is known for the keys of the default knobs (smallest step, skin, damping, radius
// factor and mass factor; most samples; the largest bar cell, which steps the bars at Courant number
// 1, exactly); for any other key it is the first value.
Knob knob_from_vary(const std::string& spec, const StudyFacts& facts);

// "KEY=a,b" -> ("KEY", {"a", "b"}); values may be quoted. Throws std::invalid_argument.
std::pair<std::string, std::vector<std::string>> split_vary(const std::string& spec);

}  // namespace kolsky
