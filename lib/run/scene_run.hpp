#pragma once
// One run of a scene, assembled: scene -> specimen -> loading -> simulation (pipeline, recorder,
// stop conditions). `kolsky run`, the tests and the benchmarks all build their runs here, so what
// is tested and measured is what the command runs.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "engine_scene.hpp"
#include "io/scene_reader.hpp"
#include "io/series_recorder.hpp"
#include "loading.hpp"
#include "reinforcement_record.hpp"
#include "runner.hpp"
#include "specimen/specimen.hpp"

namespace kolsky {

// A parsed scene: the engine's part and the loading's section, after SceneReader::finish().
struct ParsedScene {
  std::unique_ptr<SceneReader> reader;
  EngineScene engine;
  std::string loading_name = "none";    // the registered section of its loading
  std::unique_ptr<LoadingScene> loading;  // null: a scene without a loading (walls, gravity, ...)
};

// Parses and validates a scene file; throws InputError (exit status 2) for anything wrong.
ParsedScene parse_scene(const std::string& path, const std::vector<std::string>& overrides = {});

template <int D>
class SceneRun {
 public:
  // `ranks`: the ranks the run is split over (engine/rank_layout.hpp), or null for one.
  explicit SceneRun(const ParsedScene& scene, RankExchange* ranks = nullptr);
  Simulation<D> sim;
  SpecimenReport specimen;
  std::unique_ptr<Loading<D>> loading;  // null without a loading section
  std::unique_ptr<ReinforcementRecord<D>> reinforcement;  // null without bars
  SeriesRecorder recorder;
  Runner<D> runner{sim, recorder};
  // Text shown before a run and by --explain: specimen, time step, loading.
  std::string header() const;
  // The engine's, the loading's and the recorder's state, for checkpoints (checkpoint.hpp); restore
  // into a run built from the same scene.
  void save_state(StateWriter& out) const;
  void restore_state(StateReader& in);
  // The loading as its own type (tests and the loading's own commands), or null.
  template <class L>
  L* loading_as() const {
    return dynamic_cast<L*>(loading.get());
  }

 private:
  void share_for_samples(std::size_t ranks);
  std::string time_step_rule_;
};

extern template class SceneRun<2>;
extern template class SceneRun<3>;

}  // namespace kolsky
