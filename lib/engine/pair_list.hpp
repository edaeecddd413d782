#pragma once
// The pair list: every pair i < j that may interact before the next rebuild (within R_i + R_j + skin),
// plus every bond (intact or broken), in compressed rows by i. In 2D a row is in ascending j; in 3D
// it holds the bonds intact at the last rebuild first, then the other pairs, each part in ascending
// j (kIntactBondsFirst), so that the 3D force stage queues a row's bonds without a data-dependent
// branch per pair. Each pair carries its contact state (shear spring, bond). The force stage adds
// each pair to both particles, in blocks that make the order of the sums independent of the thread
// count (force_blocks.hpp).
#include <cstdint>
#include <vector>

#include "dimension.hpp"

namespace kolsky {

template <int D>
struct PairList {
  // rows: pairs of particle i are [row_start[i], row_start[i+1])
  std::vector<std::int32_t> row_start;
  std::vector<std::int32_t> j;
  // Bond of the pair: b >= 0 intact bond b; kNoBond; or broken_code(b) for bond b after it broke
  // (the contact it leaves keeps the bond's reference overlap, and the pair stays in the list).
  std::vector<std::int32_t> bond;
  // Whether rows put the intact bonds first (3D). Bonds break between rebuilds, so a reader may count
  // on it only as a hint: a row's leading run of intact bonds may be shorter than its bonds.
  // Measured on the 200,000-sphere 3D block: its force stage 7 % faster than with rows in j order,
  // where whether the next pair is a bond is a coin toss for the branch predictor; the 2D plate's
  // scalar kernel gained nothing (29.6 against 29.9 ns), and 2D keeps the order its results have.
  static constexpr bool kIntactBondsFirst = D == 3;
  static constexpr std::int32_t kNoBond = -1;
  static constexpr std::int32_t broken_code(std::int32_t b) { return -2 - b; }
  static constexpr std::int32_t broken_index(std::int32_t code) { return -2 - code; }
  // What a bond code says, with the bond's U_0 from `u0_m` (the bond table's): an intact bond, a
  // broken one (its contact keeps the reference overlap), or no bond (U_0 = 0).
  struct BondState {
    bool intact;
    std::int32_t index;  // the bond, intact or broken
    double u0_m;
  };
  static BondState bond_state(std::int32_t code, const double* u0_m) {
    const bool intact = code >= 0;
    const std::int32_t index = intact ? code : broken_index(code);
    return {intact, index, code != kNoBond ? u0_m[index] : 0.0};
  }
  std::vector<std::uint8_t> interface_type;  // resolved when the pair entered the list
  std::vector<typename Dim<D>::Shear> shear_force_N;  // tangential spring force on j (on i: minus)
  std::size_t size() const { return j.size(); }
  void resize_pairs(std::size_t n) {
    j.resize(n);
    bond.resize(n);
    interface_type.resize(n);
    shear_force_N.resize(n);
  }
};

}  // namespace kolsky
