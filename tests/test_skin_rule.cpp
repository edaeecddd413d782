// The skin the engine chooses in 3D (engine/skin_rule.hpp): the balance of the cost model it
// minimises, its bounds, and on a run, that a slow loading gets a thinner skin than the fixed 0.3
// mean radii and more rebuilds for the same forces (the skin decides which pairs are listed, never
// which touch).
#include <catch2/catch.hpp>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

#include "engine/skin_rule.hpp"
#include "run/scene_run.hpp"
#include "support.hpp"

using namespace kolsky;

TEST_CASE("the chosen skin balances what its listed pairs cost a step against what its rebuilds cost", "[neighbours]") {
  SkinRule rule;
  rule.mean_radius_m = 1e-4;
  const double s_now = 3e-5, closing = 3.2e-5;
  const std::int64_t steps = 400, gaps = 30000;
  const std::size_t spheres = 20000;
  const double s = rule.balanced(s_now, closing, steps, spheres, gaps);
  // Per sphere and step, in units of one listed pair's test: the pairs of skin s, G_now s / s_now / N,
  // against a rebuild, K, every s / g steps (g = closing / steps).
  const double pairs_cost = static_cast<double>(gaps) * s / s_now / static_cast<double>(spheres);
  const double rebuild_cost = SkinRule::kRebuildCostInPairTests * (closing / steps) / s;
  CHECK(pairs_cost == Approx(rebuild_cost).epsilon(1e-12));
  CHECK(s < s_now);  // this motion is slow for a skin of 0.3 radii: ~480 steps between rebuilds
  // And it is the least of that cost: 1 % thinner or thicker costs more.
  auto cost = [&](double skin) {
    return static_cast<double>(gaps) * skin / s_now / static_cast<double>(spheres) + SkinRule::kRebuildCostInPairTests * (closing / steps) / skin;
  };
  CHECK(cost(s) < cost(0.99 * s));
  CHECK(cost(s) < cost(1.01 * s));

  // Bounds: one choice moves the skin by at most kMostStep, and never beyond [0.01, 1] mean radii.
  CHECK(rule.balanced(2e-5, closing, steps, spheres, 0) == Approx(2e-5 * SkinRule::kMostStep));  // no pair to pay for
  CHECK(rule.balanced(s_now, 0.0, steps, spheres, gaps) == Approx(s_now / SkinRule::kMostStep));   // nothing moved
  CHECK(rule.balanced(2e-6, 0.0, steps, spheres, gaps) == Approx(rule.least_m()));
  CHECK(rule.balanced(9e-5, 1e-4, 1, spheres, 10) == Approx(rule.most_m()));
  CHECK(rule.least_m() == Approx(1e-6));
  CHECK(rule.most_m() == Approx(1e-4));
}

TEST_CASE("a slow 3D platen run gets a thinner skin than 0.3 mean radii and more rebuilds, for the same forces",
          "[neighbours]") {
  const std::string base = test::platen_scene(3, 2.6, "", 24, 48, 10.0, 0.2);
  auto chosen = std::make_unique<SceneRun<3>>(parse_scene(test::write_scene(base, "skin-chosen")));
  REQUIRE(chosen->sim.skin_is_chosen());
  const double initial_m = chosen->sim.skin_m;  // 0.3 mean radii
  std::ostringstream fixed_skin;
  fixed_skin << std::setprecision(17) << "[neighbours]\nskin = \"" << initial_m << " m\"\n";
  auto fixed = std::make_unique<SceneRun<3>>(parse_scene(test::write_scene(base + fixed_skin.str(), "skin-fixed")));
  REQUIRE_FALSE(fixed->sim.skin_is_chosen());
  REQUIRE(fixed->sim.skin_m == initial_m);
  const std::int64_t chosen_start = chosen->sim.rebuilds, fixed_start = fixed->sim.rebuilds;
  for (int k = 0; k < 3000; ++k) {
    chosen->sim.advance();
    fixed->sim.advance();
  }
  INFO("skin " << chosen->sim.least_skin_m() << " to " << chosen->sim.most_skin_m() << " m against " << initial_m
               << " m; rebuilds " << chosen->sim.rebuilds - chosen_start << " against " << fixed->sim.rebuilds - fixed_start);
  CHECK(chosen->sim.skin_m < 0.5 * initial_m);
  CHECK(chosen->sim.rebuilds - chosen_start > fixed->sim.rebuilds - fixed_start);
  // The listed pairs that do not touch carry no force: the same forces but for the order of the
  // sums (the force blocks follow the pairs' index gaps), round-off of ~1e-16 per sum, a few
  // hundred sums per sphere and step, grown over 3,000 elastic steps to well below 1e-9.
  for (std::size_t w = 0; w < fixed->sim.walls.size(); ++w) {
    const auto& a = chosen->sim.walls[w].force_on_particles_N;
    const auto& b = fixed->sim.walls[w].force_on_particles_N;
    INFO("wall " << fixed->sim.walls[w].name << ": " << a.transpose() << " against " << b.transpose() << " N");
    REQUIRE(b.norm() > 0.0);
    CHECK((a - b).norm() <= 1e-9 * b.norm());
  }
}
