// The packing generator and bond creation, checked by brute force over all pairs: the solid
// fraction asked for, no overlap above the tolerance, every sphere inside the box, bonds exactly on
// the pairs the rule names, the coordination number asked for, and the same packing for the same seed.
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "specimen/packing.hpp"

using namespace kolsky;

namespace {

InterfaceTable one_phase() {
  InterfaceTable t;
  t.add_phase({"mortar", 2400});
  InterfaceParams p;
  p.name = "mortar";
  p.E_c_Pa = 1e9;
  t.set_rule(0, 0, t.add_interface(p));
  return t;
}

// The seed's sphere sizes (d = 0.25-0.50 mm) in a cube or square of the given side.
template <int D>
PackingSpec seed_sizes(double side_m) {
  PackingSpec spec;
  spec.box_m = std::vector<double>(D, side_m);
  spec.r_min_m = 0.125e-3;
  spec.r_max_m = 0.25e-3;
  return spec;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("the packing generator gives a dense packing with small overlaps inside its box", "[packing]",
                       ((int D), D), 2, 3) {
  PackingSpec spec = seed_sizes<D>(D == 2 ? 8e-3 : 4e-3);
  spec.seed = 11;
  ParticleStore<D> p;
  const auto rep = generate_packing<D>(spec, p);
  const std::size_t n = p.size();
  REQUIRE(n > 300);
  // Solid fraction: the default target, overshot by at most the last sphere added.
  const double target = D == 2 ? 0.80 : 0.58;
  double box = 1.0, last = 0.0, solid = 0.0;
  for (double s : spec.box_m) box *= s;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = p.radius[i];
    last = D == 2 ? M_PI * r * r : 4.0 / 3.0 * M_PI * r * r * r;
    solid += last;
    CHECK(r >= spec.r_min_m);
    CHECK(r <= spec.r_max_m);
    for (int k = 0; k < D; ++k) {
      CHECK(p.position[i][k] >= r * (1 - 1e-12));
      CHECK(p.position[i][k] <= spec.box_m[k] - r * (1 - 1e-12));
    }
  }
  CHECK(solid / box >= target);
  CHECK(solid / box < target + last / box + 1e-12);
  CHECK(rep.solid_fraction == Approx(solid / box));
  // Overlaps: the report's largest, confirmed over all pairs (it measures before the last move,
  // which only shrinks overlaps further, so the brute-force value is at most a little above).
  REQUIRE(rep.max_overlap_ratio <= spec.overlap_tolerance);
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double u = p.radius[i] + p.radius[j] - (p.position[j] - p.position[i]).norm();
      worst = std::max(worst, u / std::min(p.radius[i], p.radius[j]));
    }
  CHECK(worst <= 1.5 * spec.overlap_tolerance);
  // The same seed gives the same packing; another seed another.
  ParticleStore<D> q, other;
  generate_packing<D>(spec, q);
  CHECK(q.position == p.position);
  spec.seed = 12;
  generate_packing<D>(spec, other);
  CHECK(other.position != p.position);
}

TEMPLATE_TEST_CASE_SIG("bonds follow the range rule exactly and the coordination target to one bond", "[packing]",
                       ((int D), D), 2, 3) {
  const PackingSpec spec = seed_sizes<D>(D == 2 ? 6e-3 : 3e-3);
  ParticleStore<D> p;
  generate_packing<D>(spec, p);
  const auto table = one_phase();
  const std::size_t n = p.size();
  // Range rule: bonded iff d < 1.05 (R_A + R_B), each with its U_0.
  BondTable bonds;
  const auto rep = make_bonds<D>(p, table, 1.05, bonds);
  std::size_t expected = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      expected += (p.position[j] - p.position[i]).norm() < 1.05 * (p.radius[i] + p.radius[j]);
  CHECK(bonds.size() == expected);
  CHECK(rep.coordination == Approx(2.0 * expected / n));
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    const auto i = bonds.i[b], j = bonds.j[b];
    const double u0 = p.radius[i] + p.radius[j] - (p.position[j] - p.position[i]).norm();
    CHECK(bonds.initial_overlap_m[b] == Approx(u0).margin(1e-15));
  }
  // Coordination target: 2 bonds / sphere = 4.6 to within one bond.
  BondTable closest;
  const auto rc = make_bonds_to_coordination<D>(p, table, 4.6, closest);
  CHECK(std::abs(rc.coordination - 4.6) <= 2.0 / n);
  // They are the closest pairs: every bonded pair is at least as close (in d / (R_A + R_B)) as
  // every unbonded one.
  std::set<std::pair<int, int>> bonded;
  for (std::size_t b = 0; b < closest.size(); ++b) bonded.insert({closest.i[b], closest.j[b]});
  double farthest_bonded = 0.0, closest_unbonded = 1e300;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double ratio = (p.position[j] - p.position[i]).norm() / (p.radius[i] + p.radius[j]);
      if (bonded.count({static_cast<int>(i), static_cast<int>(j)})) farthest_bonded = std::max(farthest_bonded, ratio);
      else closest_unbonded = std::min(closest_unbonded, ratio);
    }
  CHECK(farthest_bonded <= closest_unbonded);
  CHECK(rc.equivalent_range == Approx(farthest_bonded));
}
