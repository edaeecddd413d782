#pragma once
// How many spheres a generated specimen will have, known before it is generated, and how many this
// machine can hold: a scene beyond the budget is refused before anything is allocated (a typo of
// "1 m" for "1 mm" would otherwise fill the memory while printing nothing).
#include <cstdint>
#include <vector>

namespace kolsky {

// The spheres the generator will place in a box: solid fraction x box / mean sphere (radii uniform in
// [r_min, r_max]: E[r^2] = (a^2 + ab + b^2) / 3, E[r^3] = (a + b)(a^2 + b^2) / 4). phi = 0: the
// generator's default (0.80 in 2D, 0.58 in 3D).
double estimated_spheres(int dimension, const std::vector<double>& box_m, double r_min_m, double r_max_m, double phi);

// Bytes a run holds per sphere at its peak, the generator's scratch included: measured 332 (2D)
// and 534 (3D) at 10^6 spheres (peak resident memory, docs/performance.md), with a margin.
constexpr double bytes_per_sphere(int dimension) { return dimension == 2 ? 450.0 : 700.0; }

// This machine's physical memory, and the spheres three quarters of it hold.
double physical_memory_bytes();
std::int64_t default_particle_budget(int dimension);

}  // namespace kolsky
