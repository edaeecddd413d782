#pragma once
// Sums over particles or pairs in a fixed order, whatever the thread count: the range is cut into
// blocks of fixed size, each block is summed serially (in parallel across blocks), and the block sums
// are added serially. No atomics on doubles, so results are bit-for-bit reproducible.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace kolsky {

inline constexpr std::size_t kReduceBlock = 512;
// Below this many items a loop runs on one thread: forking costs more than it saves. Results do not
// depend on it (block boundaries and row ranges are fixed).
inline constexpr std::size_t kParallelMin = 2048;

inline std::size_t block_count(std::size_t n) { return (n + kReduceBlock - 1) / kReduceBlock; }

// f(begin, end, Acc&) accumulates one block into a default-constructed Acc; merge(Acc&, const Acc&).
template <class Acc, class BlockFn, class MergeFn>
Acc block_reduce(std::size_t n, BlockFn&& f, MergeFn&& merge) {
  const std::size_t nb = block_count(n);
  std::vector<Acc> partial(nb);
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::size_t b = 0; b < nb; ++b) f(b * kReduceBlock, std::min(n, (b + 1) * kReduceBlock), partial[b]);
  Acc total{};
  for (const auto& p : partial) merge(total, p);
  return total;
}

template <class BlockFn>
double block_sum(std::size_t n, BlockFn&& f) {
  return block_reduce<double>(
      n, [&](std::size_t b, std::size_t e, double& acc) { acc = f(b, e); },
      [](double& t, const double& p) { t += p; });
}

}  // namespace kolsky
