#pragma once
// Dense random packing of polydisperse spheres (radii uniform in [r_min, r_max]) in a rectangle (2D)
// or box (3D), by collective rearrangement: spheres are dropped at random with shrunken radii, the
// radii grow to full size in stages, and after every growth step overlaps are removed by moving each
// pair apart (Jacobi sweeps with momentum, larger spheres move less). Deterministic for a seed and
// any thread count.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/bond_table.hpp"
#include "engine/interface_table.hpp"
#include "engine/particles.hpp"

namespace kolsky {

struct PackingSpec {
  std::vector<double> box_m;     // extent along x, y (, z); the box starts at the origin
  double r_min_m = 0.0, r_max_m = 0.0;
  double packing_fraction = 0.0;  // target solid fraction; 0 chooses 0.80 (2D) or 0.58 (3D)
  std::uint64_t seed = 1;
  std::uint8_t phase = 0;
  // Relaxation stops when every overlap < tolerance * smaller radius (bonds made on the packing are
  // stress-free, so a small residual overlap stores no energy).
  double overlap_tolerance = 2e-2;
  int max_sweeps = 4000;
};

struct PackingReport {
  std::size_t particles = 0;
  double solid_fraction = 0.0;  // sum of sphere (2D: disc) volumes / box volume, overlaps ignored
  double max_overlap_ratio = 0.0;  // largest overlap / smaller radius left after relaxation
  int sweeps = 0;
  int neighbour_builds = 0;
  std::vector<std::size_t> per_population;  // spheres of the box, then of each packed region
};

template <int D>
PackingReport generate_packing(const PackingSpec& spec, ParticleStore<D>& out);

// Inclusions packed with spheres of their own (reinforcing bars): the box less the inclusions gets
// the spec's spheres (no drop where `keep_out.contains`; after every move `push_out(x, r)`), each
// inclusion its region's, and all relax together. The output holds the box's spheres first, then
// each inclusion's (PackingReport::per_population).
template <int D>
struct KeepOut {
  using Vec = typename Dim<D>::Vec;
  double measure = 0.0;
  std::function<bool(const Vec&)> contains;
  std::function<Vec(const Vec&, double r)> push_out;
};
// A region other than a box: drops in its bounding box that it contains, and after every move the
// centre put back where its sphere lies inside.
template <int D>
struct PackingRegion {
  using Vec = typename Dim<D>::Vec;
  Vec lo, hi;            // bounding box
  double measure = 0.0;  // area (2D) or volume (3D)
  std::function<bool(const Vec&)> contains;
  std::function<Vec(const Vec&, double r)> confine;
};
template <int D>
struct PackedRegion {
  PackingSpec spec;  // its radii, fraction and phase (box_m, seed, tolerance unused)
  PackingRegion<D> region;
};
template <int D>
PackingReport generate_packing_with(const PackingSpec& spec, const KeepOut<D>& keep_out,
                                    const std::vector<PackedRegion<D>>& inside, ParticleStore<D>& out);

// Sorts particles along a space-filling order of cells of about 2 r_max (cache-friendly pair loops).
// Returns the permutation applied (new slot -> old slot).
template <int D>
std::vector<std::int32_t> sort_spatially(ParticleStore<D>& p);

struct BondReport {
  std::size_t bonds = 0;
  double coordination = 0.0;  // 2 * bonds / particles
  std::vector<std::size_t> per_interface;
  double equivalent_range = 0.0;
  std::size_t unbonded_overlaps = 0;  // overlapping pairs left without a bond: they start prestressed
};

// Bonds every pair with centre distance < range (R_A + R_B), stress-free (stores U_0). Pairs whose
// phases have no interface rule are left unbonded.
template <int D>
BondReport make_bonds(const ParticleStore<D>& p, const InterfaceTable& table, double range, BondTable& bonds);

// Bonds the closest pairs (by d / (R_A + R_B)) until the coordination number 2 bonds / particles
// reaches `coordination`; the report's equivalent_range is the largest ratio that was bonded.
template <int D>
BondReport make_bonds_to_coordination(const ParticleStore<D>& p, const InterfaceTable& table, double coordination,
                                      BondTable& bonds);

}  // namespace kolsky
