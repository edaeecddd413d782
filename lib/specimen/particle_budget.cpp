#include "particle_budget.hpp"

#include <unistd.h>

#include <cmath>

namespace kolsky {

double estimated_spheres(int dimension, const std::vector<double>& box_m, double a, double b, double phi) {
  if (phi <= 0.0) phi = dimension == 2 ? 0.80 : 0.58;
  double box = 1.0;
  for (double s : box_m) box *= s;
  const double mean = dimension == 2 ? M_PI * (a * a + a * b + b * b) / 3.0 : 4.0 / 3.0 * M_PI * (a + b) * (a * a + b * b) / 4.0;
  return phi * box / mean;
}

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 4e9;
}

std::int64_t default_particle_budget(int dimension) {
  return static_cast<std::int64_t>(0.75 * physical_memory_bytes() / bytes_per_sphere(dimension));
}

}  // namespace kolsky
