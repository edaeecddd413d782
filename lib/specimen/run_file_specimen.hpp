#pragma once
// A specimen taken from a run file (run.h5 of an earlier run, docs/output.md): its spheres as built
// (/snapshots/initial positions; /particles radius, phase, clump) and its bonds as made
// (/bonds/particles, interface, initial_overlap, and the cut ones of /snapshots/initial
// bond_failure), phases and interfaces matched to the scene's table by name. Rows are the run's
// particle ids, so the run's bond pairs index them.
#include <string>
#include <vector>

#include "bond_csv.hpp"
#include "engine/interface_table.hpp"
#include "engine/particles.hpp"

namespace kolsky {

template <int D>
std::vector<ImportedBond> read_run_file_specimen(const std::string& path, const InterfaceTable& table, ParticleStore<D>& out);

}  // namespace kolsky
