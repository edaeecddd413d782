#pragma once
// One run of a scene, assembled: specimen, loading, pipeline, recorder, stop conditions. The CLI and
// the tests both use it, so what is tested is what `kolsky run` does.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "run/engine_series.hpp"
#include "platen.hpp"
#include "split_hopkinson_bar.hpp"
#include "run/runner.hpp"
#include "run/engine_scene.hpp"
#include "io/scene_reader.hpp"
#include "io/series_recorder.hpp"
#include "engine/simulation.hpp"
#include "specimen/specimen.hpp"

namespace kolsky {

// A parsed scene: the engine part and the loading sections, after SceneReader::finish().
struct ParsedScene {
  std::unique_ptr<SceneReader> reader;
  EngineScene engine;
  std::optional<PlatenSpec> platen;
  std::optional<ShpbSpec> shpb;
};

// Parses and validates a scene file; throws InputError (exit status 2) for anything wrong.
ParsedScene parse_scene(const std::string& path, const std::vector<std::string>& overrides = {});

template <int D>
class SceneRun {
 public:
  explicit SceneRun(const ParsedScene& scene);
  Simulation<D> sim;
  SpecimenReport specimen;
  std::optional<PlatenTest<D>> platen;
  std::optional<SplitHopkinsonBar<D>> shpb;
  SeriesRecorder recorder;
  Runner<D> runner{sim, recorder};
  // Text shown before a run and by --explain: specimen, time step, loading.
  std::string header() const;
  double prior_inertial_number() const { return prior_inertial_number_; }

 private:
  double prior_inertial_number_ = 0.0;
  double platen_limit_ = 0.0;
  double scene_striker_velocity_ = 0.0;
  std::string time_step_rule_;
};

extern template class SceneRun<2>;
extern template class SceneRun<3>;

}  // namespace kolsky
