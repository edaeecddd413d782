#pragma once
// The engine's part of a scene file (reference: docs/scene.md): the specimen
// (lib/specimen/specimen_scene.hpp), walls, gravity, damping, the time step, neighbours, mass
// scaling, stop conditions and output. A loading reads its own section from the same SceneReader.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "io/scene_reader.hpp"
#include "specimen/specimen_scene.hpp"

namespace kolsky {

struct WallSpec {
  std::string name;
  std::vector<double> point, normal, velocity;  // dimension components each
  double E_c_Pa = 0.0, nu_c = 0.0, mu_deg = 0.0;
};

// [checkpoint]: when a run writes the state it can be resumed from (checkpoint.hpp).
struct CheckpointSettings {
  std::optional<std::int64_t> every_steps;
  double interval_wall_s = 1800.0;  // of wall time; 0: none by the clock
  bool on_signal = true;            // SIGTERM or SIGINT: write one, then stop
};

struct EngineScene : SpecimenScene {
  std::string path, text;
  std::vector<WallSpec> walls;
  std::vector<double> gravity;
  double damping_alpha = 0.0;
  TimeStepRule time_step;
  std::string time_step_rule = "stable";  // or "paper": dt = 1e-8 s / strain rate (set by the loading)
  double mass_scale = 1.0;
  double skin_m = 0.0;
  std::optional<double> stop_time_s;
  std::optional<std::int64_t> stop_steps;
  std::optional<std::int64_t> sample_every;
  std::int64_t samples = 2000;  // target number of series rows when the run length is known
  std::string output_directory;
  CheckpointSettings checkpoint;
};

EngineScene read_engine_scene(SceneReader& reader);

// The scene's walls, gravity, damping, time step rule, mass scaling and skin onto a simulation whose
// specimen is built (before the loading adds its own walls and Simulation::initialise()).
template <int D>
void apply_engine_scene(const EngineScene& scene, Simulation<D>& sim);

}  // namespace kolsky
