#pragma once
// What every run writes besides its series (layout: docs/output.md): the final particles and bonds in
// specimen order, the time per pipeline stage, and the console lines on broken bonds.
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "io/run_file.hpp"

namespace kolsky {

// What does not change during a run, written before its series: /particles (radius, unscaled
// mass, phase, clump, phase names) and /bonds (pairs by particle id, interface, U_0, names).
template <int D>
void write_specimen(RunFile& file, const Simulation<D>& sim);

// At the end: /particles position, velocity, angular velocity; /bonds step and mode of failure;
// /pipeline (the stages and their times); /meta rigid_clumps.
template <int D>
void write_final_state(RunFile& file, const Simulation<D>& sim);

// Bytes the final state, the snapshots and a loading's results will take in the run file, with a
// margin: what the run keeps reserved beyond its series (SeriesRecorder::run_file_reserve_bytes).
template <int D>
std::uint64_t final_output_bytes(const Simulation<D>& sim);

// Broken bonds per interface type as percent of that type's initial bonds, tensile and shear apart
// (docs/model.md section 7; the paper's Figs. 10-14), as one console line.
template <int D>
std::string broken_fractions_line(const Simulation<D>& sim);

}  // namespace kolsky
