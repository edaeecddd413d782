#pragma once
// Cohesive bonds (docs/model.md section 2): made stress-free on the initial packing, they store the overlap
// U_0 they were made with and carry F_n = K_n (U - U_0) until they break (a bond that yields moves
// its U_0 as it stretches plastically). A broken bond never heals.
#include <cstdint>
#include <vector>

#include "interface_table.hpp"

namespace kolsky {

// cut: a bond of the packing across a notch's plane, never intact: its pair is a contact that is
// stress-free at its initial overlap and carries compression only, as across a crack (notch.hpp).
enum class FailureMode : std::uint8_t { intact = 0, tensile = 1, shear = 2, cut = 3 };

// A bond that the loading broke (not one cut by a notch).
inline bool broke(FailureMode m) { return m == FailureMode::tensile || m == FailureMode::shear; }

struct BondTable {
  std::vector<std::int32_t> i, j;            // particle slots, i < j
  std::vector<std::uint8_t> interface_type;  // index into the InterfaceTable
  std::vector<double> initial_overlap_m;     // U_0
  std::vector<std::int64_t> step_broken;     // -1 while intact
  std::vector<FailureMode> failure;
  // The plastic stretch of each bond (m), allocated only when an interface yields (InterfaceParams::
  // yields); a bond that yields moves its U_0 by the same amount, and U_0 as the bond was made is
  // kept beside it (the specimen's record; rebuilt with the specimen, so never checkpointed).
  std::vector<double> plastic_stretch_m;
  std::vector<double> as_built_overlap_m;
  // The law's values of each bond, when the specimen gave its bonds values of their own (a bond
  // list's k_n, k_s, strengths: bond_csv.hpp): the bond's interface with E_c, nu_c, T, C and tan mu_c
  // that give those values at the bond's radii (eqs. 3, 6), for the bond and for the contact it
  // leaves when it breaks. Empty when every bond takes its interface's values: the force stage then
  // reads the interface table only.
  std::vector<ContactParams> own_params;
  bool has_own_params() const { return !own_params.empty(); }

  std::size_t size() const { return i.size(); }
  // Bonds are added one by one while the specimen is built; the run keeps them all, so the growth
  // reserve (up to 2x) is returned once they are complete.
  void shrink_to_fit() {
    i.shrink_to_fit();
    j.shrink_to_fit();
    interface_type.shrink_to_fit();
    initial_overlap_m.shrink_to_fit();
    step_broken.shrink_to_fit();
    failure.shrink_to_fit();
    plastic_stretch_m.shrink_to_fit();
    as_built_overlap_m.shrink_to_fit();
    own_params.shrink_to_fit();
  }

  void add(std::int32_t a, std::int32_t b, std::uint8_t iface, double u0) {
    i.push_back(a < b ? a : b);
    j.push_back(a < b ? b : a);
    interface_type.push_back(iface);
    initial_overlap_m.push_back(u0);
    step_broken.push_back(-1);
    failure.push_back(FailureMode::intact);
  }
};

}  // namespace kolsky
