#pragma once
// How the force stage runs in parallel without atomics and without storing the j side of each pair.
// Particles are cut into contiguous blocks no shorter than the largest index gap j - i of any pair,
// so a pair of block b touches only blocks b and b + 1. The even blocks run in parallel (block b
// writes b and b + 1, block b + 2 writes b + 2 and b + 3: disjoint), then the odd ones. Each block
// runs serially, and the cut depends on the pair list only, so every force is summed in the same
// order for any thread count: bit-for-bit reproducible. Particles are stored in cell order, which
// keeps the gap to about one layer of cells (one row in 2D), so there are many blocks per thread.
#include <algorithm>
#include <cstddef>

#include "block_reduce.hpp"

namespace kolsky {

class ForceBlocks {
 public:
  // Fewer particles than this per block cost more in scheduling than they gain.
  static constexpr std::size_t kMinBlock = 256;

  void build(std::size_t particles, std::size_t max_pair_gap) {
    particles_ = particles;
    const std::size_t shortest = std::max(max_pair_gap, kMinBlock);
    // As many blocks as fit, rounded down to a multiple of 4 when there are at least 4, so that each
    // colour splits evenly over 2 or 4 threads (the cut itself must not depend on the thread count).
    std::size_t count = std::max<std::size_t>(1, particles / shortest);
    if (count >= 4) count -= count % 4;
    size_ = std::max(shortest, (particles + count - 1) / count);
    count_ = particles == 0 ? 0 : (particles + size_ - 1) / size_;
  }
  std::size_t count() const { return count_; }
  std::size_t begin(std::size_t b) const { return b * size_; }
  std::size_t end(std::size_t b) const { return std::min(particles_, (b + 1) * size_); }

  // f(block) for the blocks [first, last), even blocks first, then odd; blocks of one colour run in
  // parallel, and `between()` runs once, on one thread, when the even ones are done.
  template <class F, class Between>
  void for_each_in_two_colours(std::size_t first, std::size_t last, F&& f, Between&& between) const {
    const long b0 = static_cast<long>(first), b1 = static_cast<long>(last);
    const bool parallel = particles_ > kParallelMin && b1 - b0 > 2;
#pragma omp parallel if (parallel)
    for (long colour = 0; colour < 2; ++colour) {
#pragma omp for schedule(static)
      for (long b = b0 + ((b0 + colour) & 1); b < b1; b += 2) f(static_cast<std::size_t>(b));
      // implicit barrier: the odd blocks start only when every even block is done
      if (colour == 0) {
#pragma omp single
        between();
      }
    }
  }

 private:
  std::size_t particles_ = 0, size_ = kMinBlock, count_ = 0;
};

}  // namespace kolsky
