#pragma once
// `kolsky specimen`: builds a scene's specimen as `kolsky run` would (generated or imported,
// mesostructure, bonds) and writes it as text (specimen_export.hpp): spheres.csv, bonds.csv and
// phases.csv, for another code (the YADE script of bench/peers.sh) or for a later import; YADE's
// sphere text (yade_text.hpp) and a LAMMPS data file (lammps_data.hpp) besides or instead.
#include <string>
#include <vector>

namespace kolsky {

struct SpecimenOptions {
  std::string scene_path;
  std::vector<std::string> overrides;
  std::string output_dir;  // default: out/<scene name>-specimen
  // "csv" (spheres.csv, bonds.csv, phases.csv), "yade" (spheres.yade.txt; with phases.csv and
  // bonds.csv, which a YADE script reads), "lammps" (specimen.data); any of them.
  std::vector<std::string> formats = {"csv"};
};

// Exit status: 0 written, 1 writing failed, 2 bad input.
int specimen_command(const SpecimenOptions& options);

}  // namespace kolsky
