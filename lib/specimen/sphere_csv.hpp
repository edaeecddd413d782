#pragma once
// Sphere list import: a CSV with a header naming the columns x,y,z,r,phase,clump (SI units; phase by
// name or by index in [materials] order; clump -1 or empty for none), optionally followed by
// vx,vy,vz (each sphere's initial velocity, m/s). 2D scenes require z = 0 (and vz = 0).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/interface_table.hpp"
#include "engine/particles.hpp"

namespace kolsky {

template <int D>
void read_sphere_csv(const std::string& path, const InterfaceTable& table, ParticleStore<D>& out);

// The spheres of an imported list as read, each with its line in the file (for messages).
struct SphereRows {
  std::vector<std::array<double, 4>> xyzr;
  std::vector<std::uint8_t> phase;
  std::vector<std::int32_t> clump;
  std::vector<int> line;
  std::vector<std::array<double, 3>> velocity;  // empty: at rest
  void add(const std::array<double, 4>& v, std::uint8_t ph, std::int32_t cl, int ln) {
    xyzr.push_back(v);
    phase.push_back(ph);
    clump.push_back(cl);
    line.push_back(ln);
  }
};

// The rows as the specimen's spheres (row k = slot k = id k), checked as check_imported_spheres says.
template <int D>
void take_sphere_rows(const std::string& path, const SphereRows& rows, ParticleStore<D>& out);

// What every imported sphere list must be (this list, a YADE text, a LAMMPS data file): spheres
// within a million diameters of each other, none overlapping by more than half the smaller radius.
// `lines`: each sphere's line in `path`, for the message.
template <int D>
void check_imported_spheres(const std::string& path, const ParticleStore<D>& p, const std::vector<int>& lines);

}  // namespace kolsky
