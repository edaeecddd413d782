#pragma once
// Inertial number of a platen test (GDR MiDi 2004; da Cruz et al. 2005): I = rate d sqrt(rho / p), the
// ratio of the time a grain needs to rearrange under the stress p to the time the loading takes to
// shear it by its own size. I << 1 (below about 1e-4 for bonded specimens) is quasi-static. Mass
// scaling multiplies rho, so it multiplies I by the square root of its factor.
#include <cmath>

namespace kolsky {

inline double inertial_number(double rate_per_s, double diameter_m, double particle_density_kg_m3, double stress_Pa) {
  return rate_per_s * diameter_m * std::sqrt(particle_density_kg_m3 / stress_Pa);
}

}  // namespace kolsky
