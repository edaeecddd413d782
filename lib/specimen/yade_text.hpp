#pragma once
// YADE's sphere text files (yade.ymport.text / textExt, yade.export.text / textExt): one sphere a
// line, "x y z r" and, after a "#format x_y_z_r_matId" or "#format x_y_z_r_clumpId" line, a fifth
// column; other lines starting with '#' are comments. Read into a sphere list (matId k: the phase
// `phase_of_material[k]`; otherwise every sphere of `phase`); written as x_y_z_r_matId with
// matId = the phase's index, so that a YADE script appending one material per phase in the table's
// order (phases.csv) loads it with ymport.textExt(file, format="x_y_z_r_matId").
#include <cstdint>
#include <string>
#include <vector>

#include "engine/simulation.hpp"

namespace kolsky {

template <int D>
void read_yade_text(const std::string& path, const std::vector<std::uint8_t>& phase_of_material, std::uint8_t phase,
                    const InterfaceTable& table, ParticleStore<D>& out);

// DIR/spheres.yade.txt, rows in specimen order (row k = particle id k); returns the path. Throws
// OutputError naming the file.
template <int D>
std::string write_yade_text(const Simulation<D>& sim, const std::string& dir);

}  // namespace kolsky
