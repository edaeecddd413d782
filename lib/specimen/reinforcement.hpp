#pragma once
// Reinforcing bars: a phase of their own (steel), packed with their own, finer spheres in the bar's
// shape before the matrix is packed around them, so that the bond between bar and concrete comes
// from the geometry (ribs that the matrix interlocks with) and from the bar-matrix interface's bonds,
// with no bond-slip law imposed (docs/bending.md, "Reinforced beams").
//
// A bar runs along a coordinate axis from `start` to `end`; its core is a cylinder of diameter d_b
// (2D: a strip of height d_b in the plane, the section of a bar through its axis). Ribs are rings of
// height h_r and width w_r (2D: a lug of h_r x w_r on both faces) every s_r along it, one centred at
// `rib_offset` from the bar's middle. A sphere belongs to the bar when it lies wholly inside that
// profile.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/dimension.hpp"
#include "engine/particles.hpp"
#include "packing.hpp"

namespace kolsky {

struct ReinforcementSpec {
  std::string name;                // the scene's [reinforcement.NAME]
  std::string phase = "steel";
  int axis = 0;                    // the bar's axis
  std::vector<double> position_m;  // its axis across it: the other coordinates in order (2D: y of a bar along x)
  double diameter_m = 0.0;
  double rib_height_m = 0.0, rib_width_m = 0.0, rib_spacing_m = 0.0, rib_offset_m = 0.0;
  std::optional<double> start_m, end_m;  // along the axis; default the specimen's box
  double r_min_m = 0.0, r_max_m = 0.0;   // the bar's spheres
  double packing_fraction = 0.0;         // 0: 0.80 (2D), 0.50 (3D)
  double station_spacing_m = 0.0;        // where its axial force is recorded; 0: d_b / 2
};

// The profile of one bar, in the specimen's coordinates.
template <int D>
struct RibbedBar {
  using Vec = typename Dim<D>::Vec;
  int axis = 0;
  Vec centre = Vec::Zero();  // a point on the axis (its coordinate along the axis unused)
  double core_radius_m = 0.0, rib_height_m = 0.0, rib_width_m = 0.0;
  double start_m = 0.0, end_m = 0.0;
  std::vector<double> ribs_m;  // centres of the ribs along the axis

  // Distance from the axis: |offset| across it (2D: signed offset's size; 3D: radial).
  double radial(const Vec& x) const {
    double s = 0.0;
    for (int k = 0; k < D; ++k)
      if (k != axis) s += (x[k] - centre[k]) * (x[k] - centre[k]);
    return std::sqrt(s);
  }
  // The profile's radius at one point of the axis, and the least of it over [s - r, s + r].
  double profile_radius(double s) const;
  double least_radius(double s, double r) const;
  // Whether a sphere of radius r at x lies wholly inside (r = 0: the point).
  bool contains(const Vec& x, double r = 0.0) const {
    const double s = x[axis];
    if (s < start_m + r || s > end_m - r) return false;
    return radial(x) + r <= least_radius(s, r);
  }
  // Nearest centre for which a sphere of radius r lies inside (the bar's packing), and, for the
  // matrix packed around it, a centre for which the sphere lies wholly outside: moved off the nearest
  // point of the profile in the (s, rho) half-plane, where the distance to an axisymmetric body is
  // the 3D distance (the corner between a rib and the core is met in a few such moves).
  Vec confine(Vec x, double r) const;
  Vec push_out(Vec x, double r) const;
  // Area (2D) or volume (3D) of the profile, ribs included; of the core alone.
  double measure() const;
  double core_measure() const;
  double outer_radius_m() const { return core_radius_m + rib_height_m; }
};

template <int D>
RibbedBar<D> make_ribbed_bar(const ReinforcementSpec& spec, const std::vector<double>& box_m);

// Whether x lies within `grow_m` of a bar (its outer radius, ribs or not): where the mesostructure
// places no aggregate or pore.
template <int D>
bool near_bars(const std::vector<RibbedBar<D>>& bars, const typename Dim<D>::Vec& x, double grow_m) {
  for (const auto& b : bars)
    if (x[b.axis] >= b.start_m - grow_m && x[b.axis] <= b.end_m + grow_m && b.radial(x) <= b.outer_radius_m() + grow_m)
      return true;
  return false;
}

// What the specimen report says of a bar, and what its record needs: its spheres are the slots whose
// ids are [first_id, first_id + spheres) (build_specimen appends them after the matrix).
struct BarReport {
  std::string name;
  std::uint8_t phase = 0;
  int axis = 0;
  std::vector<double> position_m;
  double diameter_m = 0.0, rib_height_m = 0.0, rib_spacing_m = 0.0;
  std::size_t ribs = 0;
  double start_m = 0.0, end_m = 0.0;
  double profile_measure = 0.0, sphere_measure = 0.0;  // the profile, and the solid of its spheres
  double section_m2 = 0.0;   // nominal: pi d^2 / 4 (2D: d x depth, set with the depth)
  double perimeter_m = 0.0;  // nominal: pi d (2D: 2 x depth, the strip's two faces)
  double r_min_m = 0.0, r_max_m = 0.0;
  double station_spacing_m = 0.0;
  std::int32_t first_id = 0;
  std::size_t spheres = 0;
};

// The bar's profile as a region of the packing, with its spheres' radii, fraction and phase.
template <int D>
PackedRegion<D> bar_packing_region(const ReinforcementSpec& spec, const RibbedBar<D>& bar, std::uint8_t phase);

// The report of a bar whose spheres are `spheres` (its own, as packed).
template <int D>
BarReport bar_report(const ReinforcementSpec& spec, const RibbedBar<D>& bar, std::uint8_t phase,
                     const std::vector<double>& sphere_radii);

}  // namespace kolsky
