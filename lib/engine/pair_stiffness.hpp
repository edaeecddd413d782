#pragma once
// K_n and K_s of a pair from its interface: eq. 3 (docs/model.md section 2), or on a new contact
// between two materials (new_contact_stiffness = "material", contact_conventions.hpp) the harmonic
// rule of the two spheres' own stiffnesses, K_n = 2 (E_i R_i)(E_j R_j) / (E_i R_i + E_j R_j) and
// K_s = 2 (E_i nu_i R_i)(E_j nu_j R_j) / (E_i nu_i R_i + E_j nu_j R_j), YADE's rule for two
// CohFrictMat. One definition for the law, the stable step and the energy ledger; and the reference
// overlap of a broken bond's contact, the other convention they share.
#include <algorithm>

#include "contact_formulas.hpp"
#include "interface_table.hpp"

namespace kolsky {

// Conventions = false: the run keeps the default conventions (contact_conventions.hpp), so no
// interface has two materials and a broken bond's reference is clamped; the reads compile out.
template <bool Conventions = true>
[[gnu::always_inline]] inline double pair_normal_stiffness(const ContactParams& p, double r_a, double r_b, double r_sum) {
  if (Conventions && p.two_materials()) [[unlikely]]
    return contact::harmonic_stiffness(p.E_c_Pa * r_a, p.E_c_j_Pa * r_b);
  return contact::normal_stiffness(p.E_c_Pa, r_a, r_b, r_sum);
}

// `kn`: the pair's pair_normal_stiffness.
template <bool Conventions = true>
[[gnu::always_inline]] inline double pair_shear_stiffness(const ContactParams& p, double kn, double r_a, double r_b) {
  if (Conventions && p.two_materials()) [[unlikely]]
    return p.nu_c > 0.0 && p.nu_c_j > 0.0 ? contact::harmonic_stiffness(p.E_c_Pa * p.nu_c * r_a, p.E_c_j_Pa * p.nu_c_j * r_b) : 0.0;
  return contact::shear_stiffness(p.nu_c, kn);
}

// The stress-free overlap of the contact a broken bond with initial overlap u0 leaves (docs/model.md
// section 2): max(U_0, 0), or U_0 itself under broken_bond_reference = "signed".
template <bool Conventions = true>
[[gnu::always_inline]] inline double broken_bond_reference(const ContactParams& p, double u0) {
  return Conventions && p.signed_broken_reference ? u0 : std::max(u0, 0.0);
}

}  // namespace kolsky
