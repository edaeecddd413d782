#pragma once
// The sums of a step over particles (kinetic energy, damping work, wall forces, ...), in the force
// blocks of force_blocks.hpp: each block summed serially, the block sums added in block order. The
// result depends on the cut only, so it is the same for any thread count; and a run split over
// ranks by whole blocks (rank_layout.hpp) adds the same block sums in the same order.
#include <vector>

#include "simulation.hpp"

namespace kolsky {

template <int D>
template <class Acc, class BlockFn, class MergeFn>
Acc Simulation<D>::sum_in_blocks(BlockFn&& f, MergeFn&& merge, std::optional<std::size_t> work_items) const {
  const long first = static_cast<long>(rank_blocks_.first), last = static_cast<long>(rank_blocks_.last);
  std::vector<Acc> partial(force_blocks_.count());
  const std::size_t work = work_items.value_or(rank_particles());
#pragma omp parallel for schedule(static) if (work > kParallelMin && last - first > 1)
  for (long b = first; b < last; ++b)
    f(force_blocks_.begin(static_cast<std::size_t>(b)), force_blocks_.end(static_cast<std::size_t>(b)), partial[b]);
  share_block_sums(partial);
  Acc total{};
  for (const auto& p : partial) merge(total, p);
  return total;
}

template <int D>
template <class F>
double Simulation<D>::sum_over_spheres(F&& f) const {
  return sum_in_blocks<double>(
      [&](std::size_t b, std::size_t e, double& acc) {
        for (std::size_t i = b; i < e; ++i) acc += f(i);
      },
      [](double& total, double part) { total += part; });
}

template <int D>
template <class F>
std::vector<double> Simulation<D>::block_sums(std::size_t width, F&& f) const {
  std::vector<double> partial(force_blocks_.count() * width, 0.0);
  for (std::size_t b = rank_blocks_.first; b < rank_blocks_.last; ++b)
    f(block_first_particle(b), std::min(particles.size(), force_blocks_.end(b)), partial.data() + b * width);
  share_block_sums(partial, width);
  std::vector<double> total(width, 0.0);
  for (std::size_t b = 0; b < force_blocks_.count(); ++b)
    for (std::size_t c = 0; c < width; ++c) total[c] += partial[b * width + c];
  return total;
}

}  // namespace kolsky
