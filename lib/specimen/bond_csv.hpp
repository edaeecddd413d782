#pragma once
// Bond list import: the bonds of a specimen made elsewhere (another code, or `kolsky specimen`), in a
// CSV whose header names its columns in any order: i, j (rows of the sphere list, from 0) and
// interface (a name or index of the scene's interface table) are required; U_0_m (the overlap the
// bond is stress-free at; empty or absent: the pair's overlap as placed) and state ("intact", or
// "cut": a bond a notch cut, kept as a contact) are optional; k_n_N_per_m, k_s_N_per_m,
// tensile_strength_N, cohesion_N and tan_friction, as `kolsky specimen` writes them, are checked
// against what the interface gives that bond (the table sets every bond's values; a list whose values
// differ from it is refused with the bond, the column and both values).
#include <cstdint>
#include <string>
#include <vector>

#include "engine/interface_table.hpp"
#include "engine/bond_table.hpp"
#include "engine/particles.hpp"
#include "packing.hpp"

namespace kolsky {

struct ImportedBond {
  std::int32_t i, j;  // rows of the sphere list
  std::uint8_t interface_type;
  double u0_m;  // NaN: the overlap as placed
  bool cut;
};

// `spheres`: the sphere list as read (row k = slot k), for the rows' range and the radii the value
// columns are checked with.
template <int D>
std::vector<ImportedBond> read_bond_csv(const std::string& path, const InterfaceTable& table, const ParticleStore<D>& spheres);

// The listed bonds on the specimen's spheres, in the list's order: `slot_of_row` maps a row to its
// sphere's slot (-1: a sphere a notch removed, whose bonds are left out and counted). A bond without
// U_0 takes the pair's overlap as placed; a cut one is kept as a cut bond (a contact from U_0 on).
struct ListedBonds {
  BondReport report;
  std::size_t dropped = 0;
};
template <int D>
ListedBonds bonds_from_list(const ParticleStore<D>& p, const std::vector<ImportedBond>& list,
                            const std::vector<std::int32_t>& slot_of_row, BondTable& bonds);

}  // namespace kolsky
