#pragma once
// A numerical knob of an accuracy study: a ladder of values of one setting, each a set of --set
// overrides over the base scene, with its finest value as the reference the others are measured
// against. The engine's knobs (time step, resolution, damping, skin, samples, noise) are the
// study's own (analysis/studies/accuracy_study.hpp); a loading adds the knobs of its own numerics
// (Loading::study_knobs) and says which of its scene keys a `--vary` ladder may take.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "io/scene_reader.hpp"

namespace kolsky {

struct KnobValue {
  std::string label;                   // as printed, e.g. "0.2" or "paper"
  std::vector<std::string> overrides;  // KEY=VALUE over the base scene; empty: the base run itself
  bool reference = false;              // the knob's finest value: errors are measured against it
};

struct Knob {
  std::string name;  // short: dt, resolution, ..., or the --vary key
  std::string what;  // in words, with the unit of the values
  std::vector<KnobValue> values;
  std::string note;  // why a value (or the whole knob) was left out, if one was
};

// What a loading's knobs may know of the base run.
struct StudyBase {
  double stable_dt_s = 0.0;  // the base run's step
  double safety_factor = 0.5;
  bool fixed_step = false;  // time_step.fixed or rule = "paper"
};

// A scene key a `--vary` ladder may take with a known reference: the value's unit, which end of the
// ladder is the finest, and (if a value needs more than KEY=VALUE) the overrides of one value.
struct VaryKey {
  std::string key;
  Unit unit = Unit::none;
  bool finest_smallest = true;
  std::function<std::vector<std::string>(double value, const std::string& text)> overrides;  // empty: KEY=text
};

}  // namespace kolsky
