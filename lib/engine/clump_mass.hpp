#pragma once
// Mass, centre and inertia tensor of a rigid clump: the union of its member spheres, with the volume
// where spheres overlap counted once (aggregate mode "rigid"). Each sphere's own part is
// exact (m = rho 4/3 pi R^3, parallel axes); the overlap that the sum counts twice is integrated on
// vertical columns over the overlap lenses only, exactly along z in each column. A clump without
// overlapping members is therefore exact, and the error of one with overlaps is a fraction of the
// (small) lens volume. 2D clumps pass centres with z = 0: spheres in one plane (docs/model.md section 1).
#include <Eigen/Core>
#include <vector>

namespace kolsky {

struct ClumpMassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();  // about the centre, along the world axes
  double overlap_volume_m3 = 0.0;                           // counted twice by the spheres, removed once
};

// column_fraction: column width as a fraction of the smallest radius among the overlapping spheres.
ClumpMassProperties union_mass_properties(const std::vector<Eigen::Vector3d>& centres_m,
                                          const std::vector<double>& radii_m, double density_kg_m3,
                                          double column_fraction = 1.0 / 24.0);

}  // namespace kolsky
