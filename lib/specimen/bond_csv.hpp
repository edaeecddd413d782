#pragma once
// Bond list import: the bonds of a specimen made elsewhere (another code, or `kolsky specimen`), in a
// CSV whose header names its columns in any order: i, j (rows of the sphere list, from 0) and
// interface (a name or index of the scene's interface table) are required; U_0_m (the overlap the
// bond is stress-free at; empty or absent: the pair's overlap as placed) and state ("intact", or
// "cut": a bond a notch cut, kept as a contact) are optional; so are k_n_N_per_m, k_s_N_per_m,
// tensile_strength_N, cohesion_N and tan_friction, as `kolsky specimen` writes them: a value the
// interface gives that bond too (to 1e-9) changes nothing, any other is the bond's own (its K_n,
// K_s, T R^2, C R^2 and tan mu_c, for the bond and the contact it leaves). An empty cell or absent
// column takes the interface's: its nu_c times the bond's K_n, its strengths at the bond's radii.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/interface_table.hpp"
#include "engine/bond_table.hpp"
#include "engine/particles.hpp"
#include "packing.hpp"

namespace kolsky {

// A bond's law values as a list gives them (NaN: not given).
struct BondValues {
  double k_n_N_per_m = NAN, k_s_N_per_m = NAN, tensile_strength_N = NAN, cohesion_N = NAN, tan_friction = NAN;
  bool any() const {
    return !std::isnan(k_n_N_per_m) || !std::isnan(k_s_N_per_m) || !std::isnan(tensile_strength_N) || !std::isnan(cohesion_N) ||
           !std::isnan(tan_friction);
  }
};

// The values a bond of interface `iface` between spheres of radii r_a, r_b has by eqs. 3 and 6.
BondValues interface_bond_values(const ContactParams& iface, double r_a, double r_b);

struct ImportedBond {
  std::int32_t i, j;  // rows of the sphere list
  std::uint8_t interface_type;
  double u0_m;  // NaN: the overlap as placed
  bool cut;
  BondValues own;  // the values that are the bond's own (NaN: its interface's)
  // The bond's law values as they were (a run file's), instead of `own`.
  std::optional<ContactParams> own_params;
  bool has_own() const { return own.any() || own_params.has_value(); }
};

// Of the values a list gives a bond (NaN: none), those that are not what its interface gives it (to
// 1e-9: a value written with 17 digits and computed again agrees to a few ulps) become its own.
void take_own_values(ImportedBond& bond, const BondValues& given, const ContactParams& iface, double r_a, double r_b);

// The law's values of a bond of interface `iface` between spheres of radii r_a, r_b with its own
// values: the E_c, nu_c, T, C and tan mu_c that give them through eqs. 3 and 6.
ContactParams own_bond_params(const ContactParams& iface, const BondValues& own, double r_a, double r_b);

// `spheres`: the sphere list as read (row k = slot k), for the rows' range and the radii the value
// columns are checked with.
template <int D>
std::vector<ImportedBond> read_bond_csv(const std::string& path, const InterfaceTable& table, const ParticleStore<D>& spheres);

// The listed bonds on the specimen's spheres, in the list's order: `slot_of_row` maps a row to its
// sphere's slot (-1: a sphere a notch removed, whose bonds are left out and counted). A bond without
// U_0 takes the pair's overlap as placed; a cut one is kept as a cut bond (a contact from U_0 on).
// When any bond has values of its own, every bond gets its law's values in BondTable::own_params.
struct ListedBonds {
  BondReport report;
  std::size_t dropped = 0;
  std::size_t own_values = 0;  // bonds with values of their own
};
template <int D>
ListedBonds bonds_from_list(const ParticleStore<D>& p, const std::vector<ImportedBond>& list,
                            const std::vector<std::int32_t>& slot_of_row, const InterfaceTable& table, BondTable& bonds);

}  // namespace kolsky
