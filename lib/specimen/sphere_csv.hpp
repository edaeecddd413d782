#pragma once
// Sphere list import: a CSV with a header naming the columns x,y,z,r,phase,clump (SI units; phase by
// name or by index in [materials] order; clump -1 or empty for none). 2D scenes require z = 0.
#include <string>

#include "engine/interface_table.hpp"
#include "engine/particles.hpp"

namespace kolsky {

template <int D>
void read_sphere_csv(const std::string& path, const InterfaceTable& table, ParticleStore<D>& out);

}  // namespace kolsky
