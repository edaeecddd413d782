#pragma once
// The engine's part of a scene file (schema: cases/README.md). Loading protocols read their own
// sections (compression/platen_scene.hpp) from the same SceneReader; the app composes them.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "interface_table.hpp"
#include "image_mesostructure.hpp"
#include "mesostructure.hpp"
#include "scene_reader.hpp"
#include "simulation.hpp"
#include "specimen_shape.hpp"

namespace kolsky {

struct WallSpec {
  std::string name;
  std::vector<double> point, normal, velocity;  // dimension components each
  double E_c_Pa = 0.0, nu_c = 0.0, mu_deg = 0.0;
};

struct ParticleSource {
  std::string kind;  // "generate" or "csv"
  // generate
  std::vector<double> box_m;
  SpecimenShape shape;  // box (2D: rectangle) or cylinder, in box_m
  double r_min_m = 0.0, r_max_m = 0.0, packing_fraction = 0.0;
  std::string phase;
  // csv
  std::string csv_path;
  // bonds: on pairs closer than bond_range (R_A + R_B), or the closest pairs up to a coordination
  double bond_range = 1.0;
  std::optional<double> coordination;
  std::optional<double> depth_m;  // 2D: thickness for stresses; default the mean diameter
};

// [concrete]: the four-phase table of MODEL.md section 4 (Table 1 of the compression study) built from
// the mortar's parameters, an aggregate factor and an ITZ factor.
struct ConcreteScene {
  bool given = false;
  double aggregate_factor = 0.0;
  double itz_factor = 0.7;
  std::string aggregates = "breakable";
};

struct EngineScene {
  std::string path, text;
  int dimension = 2;
  std::uint64_t seed = 1;
  InterfaceTable interfaces;
  ConcreteScene concrete;
  ParticleSource particles;
  std::optional<MesostructureSpec> mesostructure;  // aggregates and pores in a generated packing
  std::optional<ImageMesostructureSpec> image_mesostructure;  // or from a labelled image / volume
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
};

EngineScene read_engine_scene(SceneReader& reader);

}  // namespace kolsky
