#pragma once
// How a run is split over ranks: each rank owns a contiguous range of force blocks (force_blocks.hpp),
// so its spheres are a slab of the cell order, and computes the pairs of their rows. A pair of block
// b touches b and b + 1, so the only block written across a cut is the first block of a rank, by the
// last block of the rank below, and it is added to in the order a single rank adds:
//  - a cut at an odd block: the block below (even) writes it in the first colour, when nothing else
//    has: the rank below sums those forces from zero, as a single rank would, and passes them up
//    between the colours;
//  - a cut at an even block: its own rank writes it in the first colour, the block below (odd) adds
//    in the second: the forces go down between the colours, the rank below adds onto them, and they
//    go back up after the second colour.
// Every force, and every sum in blocks (sums_in_blocks.hpp), is then added in the order of a single
// rank: results do not depend on the rank count.
#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace kolsky {

struct BlockRange {
  std::size_t first = 0, last = 0;  // blocks [first, last)
};

// The first block of each rank and the block count at the end (ranks + 1 entries), balanced by
// `work_per_block` (pairs plus spheres: the force stage and the integrator): each cut is the block
// boundary nearest to an equal share, at least one block from its neighbours.
inline std::vector<std::size_t> split_blocks(const std::vector<double>& work_per_block, int ranks) {
  const std::size_t n = work_per_block.size(), R = static_cast<std::size_t>(ranks);
  if (ranks < 1) throw std::invalid_argument("split_blocks: ranks must be at least 1");
  if (n < R)
    throw std::invalid_argument("the specimen has " + std::to_string(n) + (n == 1 ? " force block" : " force blocks") +
                                ", too few for " + std::to_string(R) +
                                " ranks (each rank needs one); use at most " + std::to_string(n) + " ranks");
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t b = 0; b < n; ++b) prefix[b + 1] = prefix[b] + work_per_block[b];
  std::vector<std::size_t> cut(R + 1, 0);
  cut[R] = n;
  for (std::size_t r = 1; r < R; ++r) {
    const double target = prefix[n] * static_cast<double>(r) / static_cast<double>(R);
    std::size_t b = static_cast<std::size_t>(std::lower_bound(prefix.begin(), prefix.end(), target) - prefix.begin());
    if (b > 0 && target - prefix[b - 1] < prefix[b] - target) --b;  // the nearer boundary (b <= n: target < the total)
    cut[r] = std::clamp(b, cut[r - 1] + 1, n - (R - r));
  }
  return cut;
}

}  // namespace kolsky
