#pragma once
// How a run is split over ranks: each rank owns a contiguous range of force blocks (force_blocks.hpp),
// so its spheres are a slab of the cell order, and computes the pairs of their rows. The interior
// cuts are at odd blocks. A pair of block b touches b and b + 1, so the only blocks written across
// a cut are the first block of a rank, by the last (even) block of the rank below in the first
// colour, when nothing else has written them yet: the rank below sums those forces from zero as a
// single rank would, and passes them up before the second colour. Every force, and every sum in
// blocks (sums_in_blocks.hpp), is then added in the order of a single rank: results do not depend
// on the rank count.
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
// `work_per_block` (pairs plus spheres: the force stage and the integrator): each cut is the odd
// block nearest to an equal share, kept at least two blocks from its neighbours.
inline std::vector<std::size_t> split_blocks(const std::vector<double>& work_per_block, int ranks) {
  const std::size_t n = work_per_block.size(), R = static_cast<std::size_t>(ranks);
  if (ranks < 1) throw std::invalid_argument("split_blocks: ranks must be at least 1");
  if (R > 1 && n < 2 * R - 1)
    throw std::invalid_argument("the specimen has " + std::to_string(n) + " force blocks, too few for " + std::to_string(R) +
                                " ranks (the first rank needs one block, every other rank two); use at most " +
                                std::to_string((n + 1) / 2) + " ranks");
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t b = 0; b < n; ++b) prefix[b + 1] = prefix[b] + work_per_block[b];
  std::vector<std::size_t> cut(R + 1, 0);
  cut[R] = n;
  for (std::size_t r = 1; r < R; ++r) {
    const double target = prefix[n] * static_cast<double>(r) / static_cast<double>(R);
    std::size_t b = static_cast<std::size_t>(std::lower_bound(prefix.begin(), prefix.end(), target) - prefix.begin());
    if (b % 2 == 0) b = (b > 0 && target - prefix[b - 1] < prefix[std::min(n, b + 1)] - target) ? b - 1 : b + 1;
    const std::size_t lowest = r == 1 ? 1 : cut[r - 1] + 2;
    std::size_t highest = n - 1 - 2 * (R - 1 - r);  // room for two blocks on each rank above
    if (highest % 2 == 0) --highest;
    cut[r] = std::clamp(b, lowest, highest);
  }
  return cut;
}

}  // namespace kolsky
