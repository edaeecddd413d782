#include "reinforcement.hpp"

#include <algorithm>
#include <cmath>

namespace kolsky {

template <int D>
double RibbedBar<D>::profile_radius(double s) const {
  // Ribs are few (tens) and sorted: the nearest one decides.
  const auto it = std::lower_bound(ribs_m.begin(), ribs_m.end(), s);
  const double half = 0.5 * rib_width_m;
  if (it != ribs_m.end() && *it - s <= half) return core_radius_m + rib_height_m;
  if (it != ribs_m.begin() && s - *(it - 1) <= half) return core_radius_m + rib_height_m;
  return core_radius_m;
}

template <int D>
double RibbedBar<D>::least_radius(double s, double r) const {
  if (rib_height_m <= 0.0 || ribs_m.empty()) return core_radius_m;
  // The whole of [s - r, s + r] within one rib, or the core.
  const auto it = std::lower_bound(ribs_m.begin(), ribs_m.end(), s);
  const double half = 0.5 * rib_width_m;
  auto inside = [&](double c) { return s - r >= c - half && s + r <= c + half; };
  if (it != ribs_m.end() && inside(*it)) return outer_radius_m();
  if (it != ribs_m.begin() && inside(*(it - 1))) return outer_radius_m();
  return core_radius_m;
}

template <int D>
typename RibbedBar<D>::Vec RibbedBar<D>::confine(Vec x, double r) const {
  x[axis] = std::clamp(x[axis], start_m + r, end_m - r);
  const double limit = std::max(0.0, least_radius(x[axis], r) - r);
  const double rho = radial(x);
  if (rho > limit && rho > 0.0) {
    const double scale = limit / rho;
    for (int k = 0; k < D; ++k)
      if (k != axis) x[k] = centre[k] + (x[k] - centre[k]) * scale;
  }
  return x;
}

template <int D>
typename RibbedBar<D>::Vec RibbedBar<D>::push_out(Vec x, double r) const {
  const double pad = 1e-12;  // a hair beyond contact, so that a moved sphere tests as outside
  for (int pass = 0; pass < 4; ++pass) {
    const double s = x[axis];
    if (s < start_m - r || s > end_m + r) return x;
    double rho = radial(x);
    // The rectangles of the half-plane near s: the core, and the ribs on either side of s.
    struct Rect {
      double s0, s1, top;
    };
    Rect near[3] = {{start_m, end_m, core_radius_m}, {0, 0, -1}, {0, 0, -1}};
    const auto it = std::lower_bound(ribs_m.begin(), ribs_m.end(), s);
    const double half = 0.5 * rib_width_m;
    if (it != ribs_m.end()) near[1] = {*it - half, *it + half, outer_radius_m()};
    if (it != ribs_m.begin()) near[2] = {*(it - 1) - half, *(it - 1) + half, outer_radius_m()};
    // Nearest point of the union: the least distance to any of them (0 inside one).
    double best = INFINITY, qs = s, qrho = rho;
    bool inside = false;
    for (const auto& R : near) {
      if (R.top < 0.0) continue;
      const double ds = std::max({R.s0 - s, 0.0, s - R.s1}), dr = std::max(rho - R.top, 0.0);
      if (ds == 0.0 && dr == 0.0) inside = true;
      const double dist = std::hypot(ds, dr);
      if (dist < best) {
        best = dist;
        qs = std::clamp(s, R.s0, R.s1);
        qrho = std::min(rho, R.top);
      }
    }
    double new_s = s, new_rho = rho;
    if (inside) {
      new_rho = profile_radius(s) + r + pad;  // out across the surface above
    } else if (best < r) {
      const double k = (r + pad) / best;
      new_s = qs + (s - qs) * k;
      new_rho = qrho + (rho - qrho) * k;
    } else {
      return x;
    }
    x[axis] = new_s;
    if (rho > 0.0) {
      for (int k = 0; k < D; ++k)
        if (k != axis) x[k] = centre[k] + (x[k] - centre[k]) * (new_rho / rho);
    } else {
      x[(axis + 1) % D] = centre[(axis + 1) % D] + new_rho;
    }
  }
  return x;
}

template <int D>
double RibbedBar<D>::core_measure() const {
  const double L = end_m - start_m, R = core_radius_m;
  return D == 2 ? 2.0 * R * L : M_PI * R * R * L;
}

template <int D>
double RibbedBar<D>::measure() const {
  const double Ro = outer_radius_m(), R = core_radius_m;
  const double rib = D == 2 ? 2.0 * (Ro - R) * rib_width_m : M_PI * (Ro * Ro - R * R) * rib_width_m;
  return core_measure() + static_cast<double>(ribs_m.size()) * rib;
}

template <int D>
RibbedBar<D> make_ribbed_bar(const ReinforcementSpec& spec, const std::vector<double>& box_m) {
  RibbedBar<D> bar;
  bar.axis = spec.axis;
  for (int k = 0, m = 0; k < D; ++k)
    if (k != spec.axis) bar.centre[k] = spec.position_m[static_cast<std::size_t>(m++)];
  bar.core_radius_m = 0.5 * spec.diameter_m;
  bar.rib_height_m = spec.rib_height_m;
  bar.rib_width_m = spec.rib_width_m;
  bar.start_m = spec.start_m.value_or(0.0);
  bar.end_m = spec.end_m.value_or(box_m[static_cast<std::size_t>(spec.axis)]);
  if (spec.rib_height_m > 0.0 && spec.rib_spacing_m > 0.0) {
    // Every s_r from the one at the middle + offset, each wholly on the bar.
    const double mid = 0.5 * (bar.start_m + bar.end_m) + spec.rib_offset_m, half = 0.5 * spec.rib_width_m;
    const double first = mid - std::floor((mid - bar.start_m - half) / spec.rib_spacing_m) * spec.rib_spacing_m;
    for (double c = first; c + half <= bar.end_m; c += spec.rib_spacing_m)
      if (c - half >= bar.start_m) bar.ribs_m.push_back(c);
  }
  bar.centre[spec.axis] = 0.5 * (bar.start_m + bar.end_m);
  return bar;
}

template <int D>
PackedRegion<D> bar_packing_region(const ReinforcementSpec& spec, const RibbedBar<D>& bar, std::uint8_t phase) {
  using Vec = typename Dim<D>::Vec;
  PackedRegion<D> out;
  auto& region = out.region;
  for (int k = 0; k < D; ++k) {
    const bool along = k == bar.axis;
    region.lo[k] = along ? bar.start_m : bar.centre[k] - bar.outer_radius_m();
    region.hi[k] = along ? bar.end_m : bar.centre[k] + bar.outer_radius_m();
  }
  region.measure = bar.measure();
  region.contains = [bar](const Vec& x) { return bar.contains(x); };
  region.confine = [bar](const Vec& x, double r) { return bar.confine(x, r); };
  out.spec.r_min_m = spec.r_min_m;
  out.spec.r_max_m = spec.r_max_m;
  // 3D: a bar a few spheres across packs looser than a box (its wall is most of it): 0.58, the
  // box's default, leaves a 3 mm bar of 0.4-0.6 mm spheres jammed at overlaps of 0.85 of a radius;
  // 0.50 relaxes.
  out.spec.packing_fraction = spec.packing_fraction > 0.0 ? spec.packing_fraction : (D == 2 ? 0.80 : 0.50);
  out.spec.phase = phase;
  return out;
}

template <int D>
BarReport bar_report(const ReinforcementSpec& spec, const RibbedBar<D>& bar, std::uint8_t phase,
                     const std::vector<double>& sphere_radii) {
  BarReport rep;
  rep.name = spec.name;
  rep.phase = phase;
  rep.axis = bar.axis;
  rep.position_m = spec.position_m;
  rep.diameter_m = spec.diameter_m;
  rep.rib_height_m = spec.rib_height_m;
  rep.rib_spacing_m = spec.rib_spacing_m;
  rep.ribs = bar.ribs_m.size();
  rep.start_m = bar.start_m;
  rep.end_m = bar.end_m;
  rep.profile_measure = bar.measure();
  for (double r : sphere_radii) rep.sphere_measure += D == 2 ? M_PI * r * r : 4.0 / 3.0 * M_PI * r * r * r;
  if (D == 3) {  // 2D: the specimen's depth sets them (build_specimen)
    rep.section_m2 = 0.25 * M_PI * spec.diameter_m * spec.diameter_m;
    rep.perimeter_m = M_PI * spec.diameter_m;
  }
  rep.r_min_m = spec.r_min_m;
  rep.r_max_m = spec.r_max_m;
  rep.station_spacing_m = spec.station_spacing_m > 0.0 ? spec.station_spacing_m : 0.5 * spec.diameter_m;
  rep.spheres = sphere_radii.size();
  return rep;
}

template struct RibbedBar<2>;
template struct RibbedBar<3>;
template RibbedBar<2> make_ribbed_bar<2>(const ReinforcementSpec&, const std::vector<double>&);
template RibbedBar<3> make_ribbed_bar<3>(const ReinforcementSpec&, const std::vector<double>&);
template PackedRegion<2> bar_packing_region<2>(const ReinforcementSpec&, const RibbedBar<2>&, std::uint8_t);
template PackedRegion<3> bar_packing_region<3>(const ReinforcementSpec&, const RibbedBar<3>&, std::uint8_t);
template BarReport bar_report<2>(const ReinforcementSpec&, const RibbedBar<2>&, std::uint8_t, const std::vector<double>&);
template BarReport bar_report<3>(const ReinforcementSpec&, const RibbedBar<3>&, std::uint8_t, const std::vector<double>&);

}  // namespace kolsky
