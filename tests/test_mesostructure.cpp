// Grading curves, inclusion shapes, take-and-place and the assignment of spheres to aggregates and
// pores, each against an independent number: the Fuller formula, pi d^2 / 4 and pi d^3 / 6, exact
// circle-circle distances, and brute-force checks of every sphere.
#include <catch2/catch.hpp>
#include <cmath>

#include "specimen/grading.hpp"
#include "specimen/inclusion.hpp"
#include "specimen/mesostructure.hpp"
#include "specimen/packing.hpp"

using namespace kolsky;

TEST_CASE("Fuller curve: tabulated passing follows (d/d_max)^n renormalised to [d_min, d_max]", "[meso]") {
  const double d_min = 1e-3, d_max = 8e-3, n = 0.5;
  const auto g = GradingCurve::fuller(d_min, d_max, n);
  REQUIRE(g.sizes_m().front() == d_min);
  REQUIRE(g.sizes_m().back() == d_max);
  const double p0 = std::pow(d_min / d_max, n);
  for (double d : g.sizes_m()) CHECK(g.passing(d) == Approx((std::pow(d / d_max, n) - p0) / (1.0 - p0)).margin(1e-12));
  CHECK(g.passing(0.5e-3) == 0.0);
  CHECK(g.passing(9e-3) == 1.0);
  CHECK_THROWS_AS(GradingCurve::sieve({2e-3, 1e-3}, {0.0, 1.0}), std::invalid_argument);
  CHECK_THROWS_AS(GradingCurve::sieve({1e-3, 2e-3}, {0.5, 0.4}), std::invalid_argument);
}

TEST_CASE("sampled aggregate sizes fill each sieve fraction with its share", "[meso]") {
  const auto g = GradingCurve::fuller(1e-3, 8e-3);
  std::mt19937_64 rng(5);
  const double target = 0.4 * 0.2 * 0.2;  // 40 % of a 200 x 200 mm plate: thousands of aggregates
  const auto d = g.sample_diameters(2, target, rng);
  REQUIRE(std::is_sorted(d.rbegin(), d.rend()));
  double total = 0.0;
  for (double x : d) total += equivalent_measure(2, x);
  // The remainder left unfilled is at most half the largest aggregate of the smallest fraction.
  CHECK(std::abs(total - target) <= 0.5 * equivalent_measure(2, g.sizes_m()[1]) + 1e-15);
  for (double sieve : g.sizes_m()) {
    double below = 0.0;
    for (double x : d)
      if (x <= sieve) below += equivalent_measure(2, x);
    // Carrying what one fraction over- or under-fills keeps each passing value within one largest
    // aggregate of its fraction of the target: 8 mm in 16,000 mm^2 is 0.3 %; 1 point is ample.
    CHECK(below / total == Approx(g.passing(sieve)).margin(0.01));
  }
}

TEMPLATE_TEST_CASE_SIG("inclusions have the measure of their equivalent diameter and a grown shape contains every "
                       "point within the growth",
                       "[meso]", ((int D), D), 2, 3) {
  using Vec = typename Dim<D>::Vec;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const double d = 4e-3;
  for (auto shape : {InclusionShape::ellipsoid, InclusionShape::polytope}) {
    InclusionShapeSpec spec;
    spec.shape = shape;
    spec.aspect_min = 1.0;
    spec.aspect_max = 1.8;
    for (int k = 0; k < 5; ++k) {
      const auto inc = make_inclusion<D>(spec, d, Vec::Constant(1e-2), rng);
      // A finer grid than the one that scaled the polytope: 1 % in 2D, 2.5 % in 3D.
      const double measured = inclusion_measure(inc, D == 2 ? 500 : 90);
      CHECK(measured == Approx(equivalent_measure(D, d)).epsilon(D == 2 ? 0.01 : 0.025));
      // Growth by g contains the offset shape: x inside, x + g u inside the grown shape.
      const double grow = 0.3e-3;
      int tested = 0;
      for (int s = 0; s < 2000; ++s) {
        Vec x = inc.centre;
        for (int a = 0; a < D; ++a) x[a] += inc.bounding_radius_m * uni(rng);
        if (!inc.contains(x)) continue;
        Vec u;
        for (int a = 0; a < D; ++a) u[a] = uni(rng);
        if (u.norm() < 1e-3) continue;
        ++tested;
        CHECK(inc.contains(x + grow * u.normalized(), grow * (1.0 + 1e-12)));
      }
      CHECK(tested > 100);
      // Nothing lies beyond the bounding radius.
      for (int s = 0; s < 200; ++s) {
        Vec u;
        for (int a = 0; a < D; ++a) u[a] = uni(rng);
        if (u.norm() < 1e-3) continue;
        CHECK_FALSE(inc.contains(inc.centre + 1.0001 * inc.bounding_radius_m * u.normalized()));
      }
    }
  }
}

TEST_CASE("take-and-place keeps circles apart by the minimum gap and inside the box", "[meso]") {
  MesostructureSpec spec;
  spec.box_m = {0.05, 0.05};
  spec.aggregate_fraction = 0.40;
  spec.grading = GradingCurve::fuller(1e-3, 8e-3);
  spec.min_gap_m = 0.3e-3;
  spec.pore_fraction = 0.03;
  spec.pore_d_min_m = 1e-3;
  spec.pore_d_max_m = 2e-3;
  spec.seed = 9;
  const auto m = place_mesostructure<2>(spec);
  REQUIRE(m.aggregates.size() > 100);
  CHECK(m.aggregates_given_up == 0);
  CHECK(m.aggregate_measure_placed / m.aggregate_measure_requested == Approx(1.0).margin(0.01));
  CHECK(m.pore_measure_placed / m.pore_measure_requested > 0.9);
  std::vector<Inclusion<2>> all = m.aggregates;
  all.insert(all.end(), m.pores.begin(), m.pores.end());
  // Circles: the exact distance between surfaces.
  for (std::size_t a = 0; a < all.size(); ++a) {
    const double ra = 0.5 * all[a].diameter_m;
    for (int k = 0; k < 2; ++k) {
      CHECK(all[a].centre[k] - ra >= 0.5 * spec.min_gap_m - 1e-12);
      CHECK(all[a].centre[k] + ra <= spec.box_m[k] - 0.5 * spec.min_gap_m + 1e-12);
    }
    for (std::size_t b = a + 1; b < all.size(); ++b)
      CHECK((all[a].centre - all[b].centre).norm() - ra - 0.5 * all[b].diameter_m >= spec.min_gap_m - 1e-12);
  }
  // Same seed, same mesostructure; another seed, another.
  const auto again = place_mesostructure<2>(spec);
  REQUIRE(again.aggregates.size() == m.aggregates.size());
  for (std::size_t a = 0; a < m.aggregates.size(); ++a) CHECK(again.aggregates[a].centre == m.aggregates[a].centre);
  spec.seed = 10;
  CHECK(place_mesostructure<2>(spec).aggregates.front().centre != m.aggregates.front().centre);
}

TEMPLATE_TEST_CASE_SIG("spheres are assigned to the aggregate holding their centre, pores are emptied", "[meso]",
                       ((int D), D), 2, 3) {
  PackingSpec ps;
  ps.box_m = std::vector<double>(D, D == 2 ? 0.02 : 0.006);
  ps.r_min_m = D == 2 ? 0.125e-3 : 0.15e-3;
  ps.r_max_m = D == 2 ? 0.25e-3 : 0.3e-3;
  ps.seed = 4;
  ParticleStore<D> p;
  generate_packing<D>(ps, p);
  const auto before = p;
  MesostructureSpec spec;
  spec.box_m = ps.box_m;
  spec.aggregate_fraction = D == 2 ? 0.35 : 0.2;  // random placement in a 6 mm cube jams early
  spec.grading = GradingCurve::fuller(D == 2 ? 1e-3 : 1.2e-3, D == 2 ? 4e-3 : 2.5e-3);
  spec.aggregate_shape.shape = InclusionShape::polytope;
  spec.min_gap_m = ps.r_max_m;
  spec.pore_fraction = 0.02;
  spec.pore_d_min_m = 1e-3;
  spec.pore_d_max_m = 1.2e-3;
  const auto m = place_mesostructure<D>(spec);
  REQUIRE(!m.aggregates.empty());
  INFO("pores given up " << m.pores_given_up << ", aggregates given up " << m.aggregates_given_up);
  REQUIRE(!m.pores.empty());
  const auto rep = assign_mesostructure<D>(m, 1, p);
  CHECK(rep.removed_in_pores > 0);
  CHECK(p.size() + rep.removed_in_pores == before.size());
  // Brute force over the original spheres: each is in a pore (removed), in exactly the aggregate it
  // was given, or in nothing (mortar); the survivors keep their order.
  std::size_t at = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    bool in_pore = false;
    for (const auto& pore : m.pores) in_pore = in_pore || pore.contains(before.position[i]);
    if (in_pore) continue;
    REQUIRE(at < p.size());
    CHECK(p.position[at] == before.position[i]);
    int holder = -1;
    for (std::size_t k = 0; k < m.aggregates.size(); ++k)
      if (m.aggregates[k].contains(before.position[i])) holder = static_cast<int>(k);
    CHECK(p.clump[at] == holder);
    CHECK(p.phase[at] == (holder >= 0 ? 1 : 0));
    ++at;
  }
  CHECK(at == p.size());
}
