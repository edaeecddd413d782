#pragma once
// The specimen's part of a scene file (reference: docs/scene.md): phases and the interface table
// (or the [concrete] preset), the particles (generated or imported), the mesostructure (generated or
// from a labelled image). The run layer reads the rest (lib/run/engine_scene.hpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/interface_table.hpp"
#include "image_mesostructure.hpp"
#include "io/scene_reader.hpp"
#include "mesostructure.hpp"
#include "notch.hpp"
#include "reinforcement.hpp"
#include "specimen_shape.hpp"

namespace kolsky {

struct ParticleSource {
  std::string kind;  // "generate" or "csv"
  // generate
  std::vector<double> box_m;
  SpecimenShape shape;  // box (2D: rectangle) or cylinder, in box_m
  double r_min_m = 0.0, r_max_m = 0.0, packing_fraction = 0.0;
  std::string phase;
  // csv, yade or lammps: the file; a yade text's phase, or its matId k's phase (a LAMMPS file's atom
  // type k + 1's), and a LAMMPS bond type k + 1's interface (empty: the table's order); and a csv
  // or yade specimen's bond list (bond_csv.hpp) instead of bonds made by the rule below
  std::string csv_path;
  std::uint8_t import_phase = 0;
  std::vector<std::uint8_t> phase_of_material;
  std::vector<std::uint8_t> interface_of_bond_type;
  std::string bonds_csv_path;
  bool bonding_rule_given = false;  // coordination or bond_range in the scene
  // bonds: on pairs closer than bond_range (R_A + R_B), or the closest pairs up to a coordination
  double bond_range = 1.0;
  std::optional<double> coordination;
  std::optional<double> depth_m;  // 2D: thickness for stresses; default the mean diameter
  double estimated_spheres = 0.0;  // generate: the spheres the generator will place (particle_budget.hpp)
};

// [concrete]: the four-phase table of docs/model.md section 4 (Table 1 of the compression study) built from
// the mortar's parameters, an aggregate factor and an ITZ factor.
struct ConcreteScene {
  bool given = false;
  double aggregate_factor = 0.0;
  double itz_factor = 0.7;
  std::string aggregates = "breakable";
};

struct SpecimenScene {
  int dimension = 2;
  std::uint64_t seed = 1;
  InterfaceTable interfaces;
  ConcreteScene concrete;
  ParticleSource particles;
  std::optional<MesostructureSpec> mesostructure;  // aggregates and pores in a generated packing
  std::optional<ImageMesostructureSpec> image_mesostructure;  // or from a labelled image / volume
  std::optional<NotchSpec> notch;  // a single edge notch cut from the bottom face (notch.hpp)
  std::vector<ReinforcementSpec> reinforcement;  // bars of their own phase (reinforcement.hpp)
};

SpecimenScene read_specimen_scene(SceneReader& reader);

}  // namespace kolsky
