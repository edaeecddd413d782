#pragma once
// ParaView files: one VTK XML unstructured grid (.vtu, ASCII) of the spheres and one of the
// bonds per snapshot, and a .pvd collection that orders them by time. Spheres are vertices with
// point data radius, phase, clump, fragment (id at that snapshot), displacement (from the initial
// snapshot), velocity, angular velocity and damage (the share of the sphere's bonds that are broken);
// bonds are lines between sphere centres with cell data interface, state (0 intact, 1 tensile,
// 2 shear) and broken. ParaView: open the .pvd, Glyph the spheres by radius, colour bonds by state.
#include <string>
#include <vector>

#include "fragments.hpp"

namespace kolsky {

struct VtkFrame {
  std::string name;  // snapshot name, part of the file names
  double time_s = 0.0;
  std::vector<double> position_m, velocity_m_s, angular_velocity_rad_s;  // 3 per particle
  std::vector<std::int64_t> bond_failure;                                // 0 intact, 1 tensile, 2 shear
};

struct VtkStatic {
  std::vector<double> radius_m, initial_position_m;
  std::vector<std::int64_t> phase, clump, bond_i, bond_j, bond_interface;
  int dimension = 2;
  bool rigid_clumps = false;
};

// Writes DIR/<prefix>particles_<frame>.vtu and DIR/<prefix>bonds_<frame>.vtu; returns their names.
std::vector<std::string> write_vtk_frame(const std::string& dir, const VtkStatic& s, const VtkFrame& f);
// DIR/run.pvd naming the files of each frame, part 0 spheres and part 1 bonds.
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::vector<std::string>>>& frames);

}  // namespace kolsky
