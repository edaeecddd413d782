// Fragments (docs/model.md section 10) on structures whose components are known: a chain, two
// blocks, a fully broken specimen, rigid clumps, an aggregate cracked in two; the Rosin-Rammler fit on
// a distribution built from the law itself; Grady's size; and on a real pulverised run, the same
// partition as an independent breadth-first search over the run's own bonds, with the mass conserved.
#include <catch2/catch.hpp>
#include <cmath>
#include <queue>

#include "fragment_input.hpp"
#include "fragments.hpp"
#include "fragments_command.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

// n discs of radius r in a row along x, touching, each bonded to the next; phase 0, no aggregate.
FragmentInput chain(int n, double r = 1e-3) {
  FragmentInput in;
  in.dimension = 2;
  for (int k = 0; k < n; ++k) {
    in.position_m.insert(in.position_m.end(), {2.0 * r * k, 0.0, 0.0});
    in.radius_m.push_back(r);
    in.mass_kg.push_back(1.0 + k);
    in.phase.push_back(0);
    in.clump.push_back(-1);
    if (k > 0) {
      in.bond_i.push_back(k - 1);
      in.bond_j.push_back(k);
      in.bond_intact.push_back(true);
    }
  }
  return in;
}

}  // namespace

TEST_CASE("fragments: a bonded chain is one fragment with the chain's mass, size and elongation", "[fragments]") {
  const int n = 10;
  const double r = 1e-3;
  const auto fr = find_fragments(chain(n, r));
  REQUIRE(fr.size() == 1);
  CHECK(fr[0].members.size() == static_cast<std::size_t>(n));
  CHECK(fr[0].mass_kg == Approx(n * (n + 1) / 2.0));  // 1 + 2 + ... + 10
  CHECK(fr[0].size_m == Approx(std::sqrt(4.0 * n * M_PI * r * r / M_PI)));  // disc of the summed area
  // Second moments of n discs at spacing 2r: along the chain pi r^2 (4 r^2 n (n^2 - 1) / 12 + n r^2 / 4),
  // across n pi r^2 r^2 / 4, so the aspect ratio is sqrt(4 (n^2 - 1) / 3 + 1) = sqrt(133) for n = 10.
  CHECK(fr[0].aspect_ratio == Approx(std::sqrt(4.0 * (n * n - 1) / 3.0 + 1.0)).epsilon(1e-12));
  CHECK_FALSE(fr[0].holds_aggregate);
}

TEST_CASE("fragments: two blocks joined by one bond split into two when it breaks, and with every bond broken every sphere is alone",
          "[fragments]") {
  auto in = chain(10);
  in.bond_intact[4] = false;  // between spheres 4 and 5
  auto fr = find_fragments(in);
  REQUIRE(fr.size() == 2);
  // Largest by mass first: spheres 5-9 weigh 6 + ... + 10 = 40, spheres 0-4 weigh 15.
  CHECK(fr[0].members == std::vector<std::int32_t>{5, 6, 7, 8, 9});
  CHECK(fr[0].mass_kg == Approx(40.0));
  CHECK(fr[1].mass_kg == Approx(15.0));
  std::fill(in.bond_intact.begin(), in.bond_intact.end(), false);
  fr = find_fragments(in);
  REQUIRE(fr.size() == 10);
  for (const auto& f : fr) {
    CHECK(f.members.size() == 1);
    CHECK(f.size_m == Approx(2e-3));  // one disc: its own diameter
    CHECK(f.aspect_ratio == Approx(1.0));
  }
  // Sieve curve: nothing passes a sieve of the disc's size (size < sieve is strict), all passes the next.
  const auto c = passing_curve(fr, sieve_series(2e-3, 2e-3));
  REQUIRE(c.sieve_m.size() == 2);
  CHECK(c.by_number[0] == 0.0);
  CHECK(c.by_mass[1] == 1.0);
}

TEST_CASE("fragments: a rigid aggregate is one body, and aggregate pieces follow the cracks inside each aggregate",
          "[fragments][clumps]") {
  auto in = chain(10);
  for (int k = 2; k <= 7; ++k) in.clump[k] = 0;  // spheres 2-7 form aggregate 0
  for (int k = 2; k <= 7; ++k) in.phase[k] = 1;
  std::fill(in.bond_intact.begin(), in.bond_intact.end(), false);
  in.rigid_clumps = true;  // no bonds at all, but the clump holds together
  auto fr = find_fragments(in);
  REQUIRE(fr.size() == 5);  // the clump and the four loose mortar spheres
  CHECK(fr[0].members == std::vector<std::int32_t>{2, 3, 4, 5, 6, 7});
  CHECK(fr[0].holds_aggregate);
  CHECK(fr[0].phase_mass_kg[1] == Approx(3 + 4 + 5 + 6 + 7 + 8));
  CHECK(find_aggregate_pieces(in).size() == 1);
  // Breakable: the aggregate's inner bonds intact except 4-5, the mortar bonds all intact.
  in.rigid_clumps = false;
  std::fill(in.bond_intact.begin(), in.bond_intact.end(), true);
  in.bond_intact[4] = false;
  fr = find_fragments(in);
  CHECK(fr.size() == 2);
  const auto pieces = find_aggregate_pieces(in);
  REQUIRE(pieces.size() == 2);  // 2-4 and 5-7; the mortar spheres are not aggregate
  CHECK(pieces[0].members == std::vector<std::int32_t>{5, 6, 7});
  CHECK(pieces[1].members == std::vector<std::int32_t>{2, 3, 4});
}

TEST_CASE("Rosin-Rammler fit recovers x50 and n from fragments distributed by the law itself", "[fragments]") {
  // Masses between consecutive sieves equal to the law's increments: the passing curve is the law at
  // every sieve, so the fit is exact up to round-off.
  const double x50 = 3e-3, n = 1.7;
  auto P = [&](double d) { return 1.0 - std::exp(-std::log(2.0) * std::pow(d / x50, n)); };
  const auto sieve = sieve_series(0.25e-3, 40e-3);
  std::vector<Fragment> fr;
  double below = 0.0;
  for (std::size_t k = 0; k < sieve.size(); ++k) {
    Fragment f;
    f.members = {static_cast<std::int32_t>(k)};
    f.size_m = k == 0 ? 0.5 * sieve[0] : std::sqrt(sieve[k - 1] * sieve[k]);  // between the sieves
    f.mass_kg = P(sieve[k]) - below;
    below = P(sieve[k]);
    fr.push_back(f);
  }
  Fragment rest;  // what is coarser than the last sieve
  rest.members = {999};
  rest.size_m = 2.0 * sieve.back();
  rest.mass_kg = 1.0 - below;
  fr.push_back(rest);
  const auto fit = fit_rosin_rammler(passing_curve(fr, sieve));
  REQUIRE(fit.valid());
  CHECK(fit.n == Approx(n).epsilon(1e-9));
  CHECK(fit.x50_m == Approx(x50).epsilon(1e-9));
  CHECK(fit.r_squared == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("Grady's fragment size: the energy-balance formula and its rate^(-2/3) scaling", "[fragments]") {
  // K_IC 1 MPa m^0.5, rho 2400, c 4000 m/s, 100 1/s: (sqrt(24) 1e6 / 9.6e8)^(2/3) = 2.96408e-2 m (computed apart).
  CHECK(grady_fragment_size_m(1e6, 2400, 4000, 100) == Approx(std::pow(std::sqrt(24.0) * 1e6 / 9.6e8, 2.0 / 3.0)));
  CHECK(grady_fragment_size_m(1e6, 2400, 4000, 100) == Approx(2.96408e-2).epsilon(1e-5));
  CHECK(grady_fragment_size_m(1e6, 2400, 4000, 1000) / grady_fragment_size_m(1e6, 2400, 4000, 100) ==
        Approx(std::pow(10.0, -2.0 / 3.0)));
}

TEST_CASE("fragments of a pulverised run: the same partition as a breadth-first search, mass conserved", "[fragments][concrete]") {
  // The small concrete at 1000 1/s to 8 % strain (under a second): nearly every bond breaks.
  const auto dir = test::temp_dir("fragments");
  const std::string scene = std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml";
  REQUIRE(test::run_kolsky(scene, dir, 0, {"platen.strain_rate=1000 1/s", "stop.strain=0.08"}).status == 0);
  const auto in = read_fragment_input(dir + "/run.h5", "end");
  const auto fr = find_fragments(in);
  // Independent: adjacency lists and a breadth-first search labelling each sphere by its component.
  const std::size_t n = in.particles();
  std::vector<std::vector<std::size_t>> adj(n);
  for (std::size_t b = 0; b < in.bond_i.size(); ++b)
    if (in.bond_intact[b]) {
      adj[in.bond_i[b]].push_back(in.bond_j[b]);
      adj[in.bond_j[b]].push_back(in.bond_i[b]);
    }
  std::vector<int> label(n, -1);
  int components = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (label[s] >= 0) continue;
    std::queue<std::size_t> q;
    q.push(s);
    label[s] = components;
    while (!q.empty()) {
      const auto a = q.front();
      q.pop();
      for (auto b : adj[a])
        if (label[b] < 0) {
          label[b] = components;
          q.push(b);
        }
    }
    ++components;
  }
  CHECK(fr.size() == static_cast<std::size_t>(components));
  double mass = 0.0, total = 0.0;
  for (double m : in.mass_kg) total += m;
  for (const auto& f : fr) {
    mass += f.mass_kg;
    for (auto i : f.members) CHECK(label[i] == label[f.members.front()]);  // one component each
  }
  CHECK(mass == Approx(total).epsilon(1e-12));
  INFO(fr.size() << " fragments of " << n << " spheres");
  CHECK(fr.size() > n / 2);  // pulverised: most spheres alone (measured 2,749 of 2,968)
  // The peak comes before most of the breakage: fewer fragments there.
  CHECK(find_fragments(read_fragment_input(dir + "/run.h5", "peak")).size() < fr.size());
  // The command writes its tables; a missing snapshot is bad input naming what the file has.
  FragmentsOptions o;
  o.run = dir + "/run.h5";
  o.output = dir + "/frag";
  CHECK(fragments_command(o) == 0);
  CHECK(std::filesystem::file_size(dir + "/frag-passing.csv") > 0);
  o.snapshot = "middle";
  CHECK_THROWS_WITH(read_fragment_input(o.run, o.snapshot), Catch::Contains("no snapshot \"middle\" (it has: end, initial, peak)"));
}
