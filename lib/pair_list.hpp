#pragma once
// The pair list: every pair i < j that may interact before the next rebuild (within R_i + R_j + skin),
// plus every bond (intact or broken), in compressed rows by i with j ascending. Each pair carries its
// contact state (shear spring, bond). The force stage adds each pair to both particles, in blocks
// that make the order of the sums independent of the thread count (force_blocks.hpp).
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
  static constexpr std::int32_t kNoBond = -1;
  static constexpr std::int32_t broken_code(std::int32_t b) { return -2 - b; }
  static constexpr std::int32_t broken_index(std::int32_t code) { return -2 - code; }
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
