#pragma once
// The pair list: every pair i < j that may interact before the next rebuild (within R_i + R_j + skin),
// plus every bond (intact or broken), in compressed rows by i with j ascending. Each pair carries its
// contact state (shear spring, bond). The force stage sums each row into particle i and leaves the
// j-side force and torque on the pair, which the gather stage adds per particle j in a fixed order
// (bit-reproducible for any thread count, no atomics).
#include <cstdint>
#include <vector>

#include "dimension.hpp"

namespace kolsky {

template <int D>
struct PairList {
  using Vec = typename Dim<D>::Vec;
  using Ang = typename Dim<D>::Ang;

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
  // Columns: the pairs in which particle k is the j side are slots [col_start[k], col_start[k+1]);
  // column_slot[p] is pair p's slot.
  std::vector<std::int32_t> col_start, column_slot;
  // Outputs of the force stage for the j side, indexed by slot (the i side is summed into particle
  // i directly, since one thread owns each row), so the gather reads them in sequence.
  std::vector<Vec> force_on_j_N;
  std::vector<Ang> torque_j_Nm;

  std::size_t size() const { return j.size(); }
  void resize_pairs(std::size_t n) {
    j.resize(n);
    bond.resize(n);
    interface_type.resize(n);
    shear_force_N.resize(n);
    force_on_j_N.resize(n);
    torque_j_Nm.resize(n);
  }
};

}  // namespace kolsky
