#pragma once
// Builds the particles and bonds of a Simulation (and its interface table) from the specimen scene, and reports what a
// user compares with a paper: spheres per phase, bonds per interface type, coordination, porosity.
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "notch.hpp"
#include "reinforcement.hpp"
#include "specimen_scene.hpp"

namespace kolsky {

struct SpecimenReport {
  std::size_t particles = 0;
  std::vector<std::size_t> per_phase;
  std::vector<std::size_t> bonds_per_interface;
  std::size_t bonds = 0;
  double coordination = 0.0;
  double bond_range = 0.0;         // largest d / (R_A + R_B) that was bonded
  std::string bonds_source;        // the bond list the bonds came from (empty: made by the scene's rule)
  std::size_t bonds_to_removed_spheres = 0;  // listed bonds of spheres a notch removed
  std::size_t bonds_with_own_values = 0;     // listed bonds whose k_n, k_s or strengths are not their interface's
  double porosity = 0.0;           // 1 - solid fraction of the bounding box (overlaps ignored)
  double mean_diameter_m = 0.0;
  double depth_m = 0.0;            // 2D: the thickness used for stresses
  std::size_t unbonded_overlaps = 0;  // overlapping pairs without a bond (start with a repulsive force)
  double generator_max_overlap = 0.0;
  int generator_sweeps = 0;
  bool generator_converged = true;
  double build_seconds = 0.0;
  std::vector<double> box_min, box_max;  // bounding box of the spheres (surfaces included)
  std::string shape = "box";             // the outline (box, disc, cylinder, half disc, half cylinder, dog-bone)
  int cylinder_axis = -1;                // a cylinder's axis, -1 for a box
  double cylinder_radius_m = 0.0;        // a cylinder's radius (its outline's, spheres inside it)
  double flat_half_angle_rad = 0.0;      // a flattened disc's flats: each subtends 2 alpha
  int flat_face = 0;                     // a half disc's flat face: -1 on the bottom, +1 on the top, 0 none
  double neck_width_m = 0.0, neck_length_m = 0.0, fillet_radius_m = 0.0;  // a dog-bone's (0: none)
  double reduced_from_m = 0.0, reduced_to_m = 0.0;  // a dog-bone's neck and fillets along the height
  double dog_bone_measure = 0.0;                    // a dog-bone's outline (2D: its area; 3D: its volume)
  std::size_t carved = 0;                // spheres of the box packing left outside the outline
  NotchGeometry notch;                   // a single edge notch, if the scene cut one
  std::vector<BarReport> bars;           // reinforcing bars (reinforcement.hpp)
  // Cross-section normal to an axis that loading uses (2D: width x depth).
  double cross_section_m2(int axis) const;
  // The volume a loading along `axis` weighs the specimen's mass over (2D: times the depth): the
  // section times the length, or a dog-bone's outline (its neck's section is not its ends').
  double volume_m3(int axis) const;
  // Mesostructure (when the scene has one): what was asked and what was placed.
  bool has_mesostructure = false;
  std::size_t aggregates = 0, aggregates_given_up = 0, pores = 0, pores_given_up = 0, removed_in_pores = 0;
  double aggregate_fraction_requested = 0.0, aggregate_fraction_placed = 0.0;
  double pore_fraction_requested = 0.0, pore_fraction_placed = 0.0;
  double aggregate_sphere_fraction = 0.0;  // aggregate spheres' area/volume share of all spheres
  std::vector<double> sieve_m, passing_requested, passing_placed;  // grading of the placed aggregates
  std::size_t aggregates_without_spheres = 0;
  std::string image_source;  // the labelled image the mesostructure came from, if any
  // Rigid clumps: bodies, their spheres, and the bonds the breakable mode would have had inside them.
  bool rigid = false;
  std::size_t rigid_clumps = 0, rigid_members = 0, bonds_inside_rigid_clumps = 0;  // smaller than the spheres: they vanish
  std::string text(const InterfaceTable& table) const;
};

template <int D>
SpecimenReport build_specimen(const SpecimenScene& scene, Simulation<D>& sim);

}  // namespace kolsky
