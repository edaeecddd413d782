#pragma once
// LAMMPS data files of bonded spheres (read_data / write_data), the specimen of a BPM run
// (bond_style bpm/rotational): the header counts and box, an "Atoms" section in atom_style
// bpm/sphere (atom-ID molecule-ID atom-type diameter density x y z) or sphere (atom-ID atom-type
// diameter density x y z), either with image flags, and a "Bonds" section (bond-ID bond-type atom-1
// atom-2). Atom type k is the phase atom_types[k - 1], bond type k the interface bond_types[k - 1]
// (empty lists: the table's phases and interfaces in order, as they are written); a molecule is a
// clump (0: none); the density column is the phase's. Other sections (Masses, Velocities, Coeffs)
// are skipped. BPM bonds are stress-free as placed, so a read bond's U_0 is the pair's overlap; a
// file without bonds gives none (the scene's bonding rule makes them).
#include <cstdint>
#include <string>
#include <vector>

#include "bond_csv.hpp"
#include "engine/simulation.hpp"

namespace kolsky {

// Spheres in the Atoms section's order (row k = its k-th atom); bonds by rows.
template <int D>
std::vector<ImportedBond> read_lammps_data(const std::string& path, const std::vector<std::uint8_t>& phase_of_type,
                                           const std::vector<std::uint8_t>& interface_of_type, const InterfaceTable& table,
                                           ParticleStore<D>& out);

// DIR/specimen.data (atom_style bpm/sphere; atom ID = particle id + 1, molecule = clump + 1); a 2D
// specimen in the plane z = 0 with a thin box across it, for `dimension 2`. Bonds a notch cut are
// left out (LAMMPS has no such state: the pair is a contact). Returns the path.
template <int D>
std::string write_lammps_data(const Simulation<D>& sim, const std::string& dir);

}  // namespace kolsky
