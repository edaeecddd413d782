#pragma once
// The force one pair of the list carries now, for measurements between steps (the axial force in a
// reinforcing bar, section by section): on its sphere j (on i: minus), the normal spring of eq. 1
// from the current overlap and the pair's reference (an intact bond's U_0; after a broken bond the
// contact's broken_bond_reference, 0 otherwise; nothing when it does not touch), plus the shear spring as the
// last force stage left it. The step itself uses contact_law.hpp.
#include <algorithm>

#include "pair_stiffness.hpp"
#include "simulation.hpp"

namespace kolsky {

template <int D>
typename Dim<D>::Vec pair_force_on_j(const Simulation<D>& sim, std::size_t i, std::int32_t p) {
  using Vec = typename Dim<D>::Vec;
  const auto& P = sim.particles;
  const std::size_t j = static_cast<std::size_t>(sim.pairs.j[p]);
  const Vec dx = P.position[j] - P.position[i];
  const double d = dx.norm();
  const double r_sum = P.radius[i] + P.radius[j];
  const auto b = PairList<D>::bond_state(sim.pairs.bond[p], sim.bonds.initial_overlap_m.data());
  const auto& ip = sim.pair_params(static_cast<std::size_t>(p));
  const double reference = b.intact ? b.u0_m : broken_bond_reference(ip, b.u0_m);
  const double u = r_sum - d - reference;
  if (!b.intact && u <= 0.0) return Vec::Zero();
  const Vec n = dx / d;
  Vec f = pair_normal_stiffness(ip, P.radius[i], P.radius[j], r_sum) * u * n;
  if (sim.needs_shear()) f += Dim<D>::shear_vector(sim.pairs.shear_force_N[p], n);
  return f;
}

}  // namespace kolsky
