#pragma once
// What every run writes besides its series (layout: docs/output.md): the final particles and bonds in
// specimen order, the time per pipeline stage, and the console lines on broken bonds.
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "io/run_file.hpp"

namespace kolsky {

// /particles (position, velocity, angular velocity, radius, unscaled mass, phase, clump, names),
// /bonds (pairs by particle id, interface, step and mode of failure, U_0, names), /pipeline.
template <int D>
void write_final_state(RunFile& file, const Simulation<D>& sim);

// Broken bonds per interface type as percent of that type's initial bonds, tensile and shear apart
// (docs/model.md section 7; the paper's Figs. 10-14), as one console line.
template <int D>
std::string broken_fractions_line(const Simulation<D>& sim);

}  // namespace kolsky
