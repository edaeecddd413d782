#pragma once
// What a pair of the list stores for the energy ledger's sample (docs/model.md section 7): the
// normal spring's K_n u^2 / 2 with u the overlap beyond the pair's stress-free reference (U_0 for an
// intact bond, broken_bond_reference for the contact a broken bond leaves, 0 for a plain contact), the shear
// spring's |F_s|^2 / (2 K_s), and u over the smaller radius (the largest is the watchdog's overlap).
// One definition for the force stage, which adds it up while it has the pair in hand on the steps
// the ledger samples, and for the sample's own pass over the list on any other step.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "contact_formulas.hpp"
#include "dimension.hpp"
#include "interface_table.hpp"
#include "pair_list.hpp"
#include "pair_stiffness.hpp"

namespace kolsky {

struct PairEnergySum {
  double normal_J = 0.0, shear_J = 0.0, max_overlap = 0.0;
  void add(const PairEnergySum& o) {
    normal_J += o.normal_J;
    shear_J += o.shear_J;
    max_overlap = std::max(max_overlap, o.max_overlap);
  }
};

// The pair at squared centre distance `d2_m2` with bond code `code` (pair_list.hpp) as the step's
// law left it; `Shear`: whether the run has shear springs.
template <int D, bool Shear>
[[gnu::always_inline]] inline void add_pair_energy(double d2_m2, double r_a, double r_b, std::int32_t code,
                                                   const double* u0_m, const ContactParams& ip,
                                                   const typename Dim<D>::Shear& spring, PairEnergySum& acc) {
  const double rs = r_a + r_b;
  double reference = 0.0;
  if (code >= 0) reference = u0_m[code];
  else if (code != PairList<D>::kNoBond) reference = broken_bond_reference(ip, u0_m[PairList<D>::broken_index(code)]);
  // A contact that does not touch stores nothing: the law's own test, before the square root (most
  // pairs of the list are such neighbours).
  if (code < 0 && d2_m2 >= (rs - reference) * (rs - reference)) return;
  const double u = rs - std::sqrt(d2_m2) - reference;
  const double kn = pair_normal_stiffness(ip, r_a, r_b, rs);
  acc.normal_J += contact::spring_energy(kn, u);
  if (Shear && ip.nu_c > 0.0)
    acc.shear_J += contact::spring_energy_from_force(Dim<D>::norm2(spring), pair_shear_stiffness(ip, kn, r_a, r_b));
  acc.max_overlap = std::max(acc.max_overlap, u / std::min(r_a, r_b));
}

}  // namespace kolsky
