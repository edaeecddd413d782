#pragma once
// A built specimen as plain text another code can read: the spheres in the sphere-list format that
// `particles.source = "csv"` imports (x,y,z,r,phase,clump), the bonds with the values of the contact
// law each one has (docs/model.md section 2: K_n, K_s, the strengths T R^2 and C R^2, tan mu_c), and
// the phases' densities with the moduli of each phase's own interface. Rows in specimen order (the
// particle ids of run.h5), so bond i,j are line numbers of the sphere list (0 = its first sphere).
#include <string>

#include "engine/simulation.hpp"

namespace kolsky {

struct SpecimenFiles {
  std::string spheres, bonds, phases;  // paths written
};

// Writes DIR/spheres.csv, DIR/bonds.csv and DIR/phases.csv (DIR is created). Numbers with 17
// significant digits: read back they are the same doubles. Throws OutputError naming the file.
template <int D>
SpecimenFiles write_specimen_csv(const Simulation<D>& sim, const std::string& dir);

}  // namespace kolsky
