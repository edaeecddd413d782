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

// Bonds with values of their own (bond_csv.hpp): every bond's law values as the interface values
// that give them at its radii, one dataset each under /bonds/own_values (written by run_output.cpp).
struct OwnValueField {
  const char* dataset;
  double ContactParams::*field;
  const char* unit;
};
inline constexpr OwnValueField kOwnValueFields[] = {{"/bonds/own_values/E_c", &ContactParams::E_c_Pa, "Pa"},
                                                    {"/bonds/own_values/nu_c", &ContactParams::nu_c, "1"},
                                                    {"/bonds/own_values/tan_mu_c", &ContactParams::tan_mu, "1"},
                                                    {"/bonds/own_values/C", &ContactParams::C_Pa, "Pa"},
                                                    {"/bonds/own_values/T", &ContactParams::T_Pa, "Pa"}};

template <int D>
std::vector<ImportedBond> read_run_file_specimen(const std::string& path, const InterfaceTable& table, ParticleStore<D>& out);

}  // namespace kolsky
