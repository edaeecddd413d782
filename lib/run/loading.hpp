#pragma once
// A loading: how a test loads its specimen and what it measures (platen compression, Brazilian
// splitting, the split Hopkinson bar, ...). Each is one folder that implements the two classes below
// and registers itself under its scene section (loading_registry.hpp); nothing outside its folder
// knows its name. The run layer (scene_run.hpp, run.hpp) drives it:
//
//   read     its scene section                    -> LoadingScene (static facts), then check it
//   build    around the specimen                  -> Loading<D>
//   add_to   walls, bars, bodies                     before Simulation::initialise()
//   attach   stages, series columns, stop rules      after it
//   header   what it is, for --explain and the log
//   start    attributes the run file holds from its first row
//   save_state / restore_state   what it accumulated while the run went on, for checkpoints
//   finish   what it measured: /meta attributes and groups of its own, console lines, and the
//            Measurement that tables, figures, studies and calibration read back from /summary.
//
// Virtual calls here happen once per run or per sample, never per contact.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/simulation.hpp"
#include "engine_scene.hpp"
#include "io/run_file.hpp"
#include "io/scene_reader.hpp"
#include "io/series_recorder.hpp"
#include "io/state_archive.hpp"
#include "measurement.hpp"
#include "runner.hpp"
#include "snapshot.hpp"
#include "specimen/specimen.hpp"
#include "study_knob.hpp"

namespace kolsky {

// What a loading may read while it builds itself around the specimen.
struct LoadingContext {
  const EngineScene& scene;
  const SceneReader& reader;  // for errors located in the scene file (SceneReader::fail)
  const SpecimenReport& specimen;
};

// How the run ended, for the loading's account of it.
struct RunEnd {
  bool aborted = false;  // stopped by the watchdog or an interrupt: a peak may not be one
  double wall_seconds = 0.0;
};

template <int D>
class Loading {
 public:
  // What the samples read of the spheres (sample_reads).
  struct SampleReads {
    bool whole_state = true;
    std::vector<std::int32_t> spheres;  // without the whole state: these spheres only
  };

  virtual ~Loading() = default;
  // Before Simulation::initialise(): its walls, bars or bodies. May refuse the scene for what the
  // built specimen shows (through LoadingContext::reader).
  virtual void add_to(Simulation<D>& sim) = 0;
  // After initialise(): its stages, series columns and stop conditions.
  virtual void attach(Simulation<D>& sim, SeriesRecorder& recorder, std::vector<StopCondition>& stops) = 0;
  // Steps until its own stop condition, if it knows them (the sampling interval is chosen from them).
  virtual std::optional<double> expected_steps(double dt_s) const {
    (void)dt_s;
    return std::nullopt;
  }
  // Lines for --explain and the log (after the specimen and the time step), each ending in '\n'.
  virtual std::string header() const = 0;
  // A note on the mass-scaling line of the header (the inertial number it implies), if it checks one.
  virtual std::string mass_scaling_note() const { return ""; }
  // Numbers /meta holds from the start (so that a killed run has them).
  virtual std::vector<std::pair<std::string, double>> start_attributes() const { return {}; }
  // Attributes of the end snapshot (e.g. strain and stress), and snapshots of its own (peak, ...).
  virtual std::vector<std::pair<std::string, double>> end_attributes() const { return {}; }
  virtual std::vector<std::pair<std::string, const Snapshot*>> snapshots() const { return {}; }
  // What its stages and columns read of the spheres at the samples (asked after attach). A run
  // split over ranks shares that before each sample: the whole state (crack lengths, momentum), the
  // listed spheres from the ranks that own them (gauges), or nothing (walls and bars only).
  virtual SampleReads sample_reads() const { return {}; }
  // Everything it accumulated since attach() that later steps or finish() read (peaks, curves,
  // snapshots, bars' waves): written into a checkpoint, and read back into a loading built and
  // attached from the same scene, so that the resumed run goes on bit for bit (checkpoint.hpp).
  virtual void save_state(StateWriter& out) const = 0;
  virtual void restore_state(StateReader& in) = 0;
  // At the end, completed or stopped: writes what it measured into the run file and appends its
  // console lines; returns the Measurement for /summary.
  virtual Measurement finish(RunFile& file, const RunEnd& end, std::vector<std::string>& lines) = 0;
};

// A loading's scene section, read and checked before anything is built.
class LoadingScene {
 public:
  virtual ~LoadingScene() = default;
  // What it measures (the static part of its Measurement).
  virtual Measurement measures() const = 0;
  // Checks against the rest of the scene once every key is known to exist (after
  // SceneReader::finish(), so that a misspelt key is reported first); fails through the reader.
  virtual void check(const SceneReader& reader, const EngineScene& scene) const {
    (void)reader;
    (void)scene;
  }
  virtual std::unique_ptr<Loading<2>> build_2d(const LoadingContext& context) const = 0;
  virtual std::unique_ptr<Loading<3>> build_3d(const LoadingContext& context) const = 0;
  // A strain rate it prescribes (the paper's time-step rule 1e-8 s / rate needs one; studies label
  // their rows with it).
  virtual std::optional<double> prescribed_strain_rate_per_s() const { return std::nullopt; }
  // Whether the scene gave it a stop condition of its own (stop.strain, ...).
  virtual bool has_stop_condition() const { return false; }
  // Whether it judges mass scaling ([mass_scaling]: the inertial number needs a rate and a stress).
  virtual bool checks_mass_scaling() const { return false; }
  // For studies: the scene key of its prescribed rate (`--rates`), or, when it has none, why.
  virtual std::string rate_key() const { return ""; }
  virtual std::string rate_hint() const { return "its strain rate is not a scene key"; }
  // The knobs of its own numerics, and the keys a `--vary` ladder may take with a known reference.
  virtual std::vector<Knob> study_knobs(const StudyBase& base) const {
    (void)base;
    return {};
  }
  virtual std::vector<VaryKey> vary_keys() const { return {}; }
};

}  // namespace kolsky
