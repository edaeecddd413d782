#include "notch.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "engine/number_text.hpp"
#include "io/input_error.hpp"

namespace kolsky {

template <int D>
NotchGeometry cut_notch_slot(const NotchSpec& spec, ParticleStore<D>& P) {
  NotchGeometry g;
  g.present = true;
  g.height_axis = D - 1;
  const int h = g.height_axis;
  double x_lo = INFINITY, x_hi = -INFINITY, h_lo = INFINITY, h_hi = -INFINITY;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double r = P.radius[i];
    x_lo = std::min(x_lo, P.position[i][0] - r);
    x_hi = std::max(x_hi, P.position[i][0] + r);
    h_lo = std::min(h_lo, P.position[i][h] - r);
    h_hi = std::max(h_hi, P.position[i][h] + r);
  }
  g.height_m = h_hi - h_lo;
  g.direction = spec.from_top ? -1 : 1;
  g.mouth_m = spec.from_top ? h_hi : h_lo;
  g.depth_m = spec.depth_m ? *spec.depth_m : *spec.relative_depth * g.height_m;
  g.width_m = spec.width_m;
  g.tip_m = g.mouth_m + g.direction * g.depth_m;
  g.plane_m = 0.5 * (x_lo + x_hi) + spec.offset_m;
  if (!(g.depth_m < 0.9 * g.height_m))
    throw InputError("scene key 'particles.notch.depth': expected a notch shallower than 0.9 of the specimen's height W = " +
                     num(g.height_m * 1e3) + " mm, found a = " + num(g.depth_m * 1e3) + " mm");
  if (g.plane_m - 0.5 * g.width_m < x_lo || g.plane_m + 0.5 * g.width_m > x_hi)
    throw InputError("scene key 'particles.notch.offset': expected a notch within the specimen (x from " + num(x_lo * 1e3) +
                     " to " + num(x_hi * 1e3) + " mm), found its plane at x = " + num(g.plane_m * 1e3) + " mm");
  if (g.width_m > 0.0) {
    // A sphere reaches into the slot [plane - w/2, plane + w/2] x (from the mouth to the tip) if the
    // slot's nearest point is closer than its radius.
    std::vector<std::int32_t> kept;
    for (std::size_t i = 0; i < P.size(); ++i) {
      const double dx = std::max(0.0, std::abs(P.position[i][0] - g.plane_m) - 0.5 * g.width_m);
      const double dh = std::max(0.0, g.direction * (P.position[i][h] - g.tip_m));
      if (dx * dx + dh * dh >= P.radius[i] * P.radius[i]) kept.push_back(static_cast<std::int32_t>(i));
    }
    g.spheres_removed = P.size() - kept.size();
    P.take(kept);
  }
  return g;
}

template <int D>
void cut_notch_bonds(NotchGeometry& g, const ParticleStore<D>& P, BondTable& bonds,
                     std::vector<std::size_t>& per_interface, std::uint32_t uncut_phases) {
  // Kept as cut bonds, not removed: the pair's contact then starts from its overlap in the packing,
  // as a broken bond's does, instead of pushing the faces apart with it.
  for (std::size_t k = 0; k < bonds.size(); ++k)
    if (g.cuts(P.position[bonds.i[k]], P.position[bonds.j[k]]) &&
        !((uncut_phases >> P.phase[bonds.i[k]]) & (uncut_phases >> P.phase[bonds.j[k]]) & 1u)) {
      bonds.failure[k] = FailureMode::cut;
      --per_interface[bonds.interface_type[k]];
      ++g.bonds_cut;
    }
}

template NotchGeometry cut_notch_slot<2>(const NotchSpec&, ParticleStore<2>&);
template NotchGeometry cut_notch_slot<3>(const NotchSpec&, ParticleStore<3>&);
template void cut_notch_bonds<2>(NotchGeometry&, const ParticleStore<2>&, BondTable&, std::vector<std::size_t>&, std::uint32_t);
template void cut_notch_bonds<3>(NotchGeometry&, const ParticleStore<3>&, BondTable&, std::vector<std::size_t>&, std::uint32_t);

}  // namespace kolsky
