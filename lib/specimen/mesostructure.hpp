#pragma once
// Concrete mesostructure (docs/model.md sections 4 and 5): aggregates from a grading curve placed by
// take-and-place (largest first, random position and orientation, no two closer than a minimum gap),
// then macropores in what is left, on an occupancy raster of the specimen. The spheres of a packing
// whose centres fall inside aggregate k become aggregate spheres of clump k; spheres whose centres
// fall inside a pore are removed. Seeded and reproducible.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "grading.hpp"
#include "inclusion.hpp"
#include "engine/particles.hpp"
#include "specimen_shape.hpp"

namespace kolsky {

struct MesostructureSpec {
  std::vector<double> box_m;  // the specimen box, from the origin
  SpecimenShape outline;      // the specimen inside it (box, or a cylinder); fractions are of its measure
  double aggregate_fraction = 0.0;  // of the specimen's area (2D) or volume (3D)
  std::optional<GradingCurve> grading;
  InclusionShapeSpec aggregate_shape;
  double min_gap_m = 0.0;  // between aggregates, pores and the box faces (half of it to a face)
  double pore_fraction = 0.0;
  double pore_d_min_m = 0.0, pore_d_max_m = 0.0;
  int attempts = 20000;  // random positions tried per inclusion before it is given up
  std::uint64_t seed = 1;
};

template <int D>
struct Mesostructure {
  std::vector<Inclusion<D>> aggregates, pores;
  double aggregate_measure_requested = 0.0, aggregate_measure_placed = 0.0;
  double pore_measure_requested = 0.0, pore_measure_placed = 0.0;
  std::size_t aggregates_given_up = 0, pores_given_up = 0;
};

// `taken(x, grow)`: whether a point lies within `grow` of something placed before (a reinforcing
// bar), where no inclusion may reach either.
template <int D>
using TakenRegion = std::function<bool(const typename Dim<D>::Vec&, double grow_m)>;
template <int D>
Mesostructure<D> place_mesostructure(const MesostructureSpec& spec, const TakenRegion<D>& taken = {});

struct PhaseAssignment {
  std::size_t aggregate_spheres = 0, removed_in_pores = 0;
  std::vector<std::size_t> spheres_per_aggregate;
};

// Spheres whose centres lie in aggregate k get `aggregate_phase` and clump k; spheres in a pore are
// removed (the store is compacted, ids renumbered 0..n-1 in the old order).
template <int D>
PhaseAssignment assign_mesostructure(const Mesostructure<D>& meso, std::uint8_t aggregate_phase, ParticleStore<D>& p);

}  // namespace kolsky
