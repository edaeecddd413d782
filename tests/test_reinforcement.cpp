// Reinforcing bars: the ribbed profile's geometry, the bar packed inside it and the matrix around
// it, and the axial force the record reads along the bar against the equilibrium of the bar's own
// free body (the forces the matrix exerts on it).
#include <catch2/catch.hpp>
#include <random>

#include "engine/pair_force.hpp"
#include "run/scene_run.hpp"
#include "specimen/reinforcement.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

ReinforcementSpec ribbed_spec() {
  ReinforcementSpec b;
  b.name = "bar";
  b.axis = 0;
  b.position_m = {4e-3};
  b.diameter_m = 3e-3;
  b.rib_height_m = 0.4e-3;
  b.rib_width_m = 0.6e-3;
  b.rib_spacing_m = 3e-3;
  b.r_min_m = 0.08e-3;
  b.r_max_m = 0.14e-3;
  return b;
}

// Distance from (s, rho) to the profile's boundary by brute force: the outline's segments sampled
// every 0.1 um (independent of RibbedBar's nearest-rectangle search).
template <int D>
double distance_to_profile(const RibbedBar<D>& bar, double s, double rho) {
  double best = INFINITY;
  const double h = 1e-7;
  for (double t = bar.start_m; t <= bar.end_m; t += h) {
    const double top = bar.profile_radius(t);
    best = std::min(best, std::hypot(s - t, rho - top));
    // The ribs' flanks: vertical segments from the core to the rib's top.
    if (bar.profile_radius(t) != bar.profile_radius(t + h))
      for (double q = bar.core_radius_m; q <= bar.outer_radius_m(); q += h) best = std::min(best, std::hypot(s - t, rho - q));
  }
  return best;
}

std::string pull_scene() {
  // A 20 x 8 mm block of stiff, strong mortar around a ribbed 3 mm bar (strong bonds: the test is
  // about equilibrium, not about breaking).
  return "dimension = 2\nseed = 4\n" + test::mortar_and_steel("1 GPa", "3 GPa", "1 GPa") + R"(
[particles]
source = "generate"
bond_range = 1.02

[particles.generate]
size = ["20 mm", "8 mm"]
r_min = "0.2 mm"
r_max = "0.4 mm"
phase = "mortar"

[reinforcement.bar]
diameter = "3 mm"
position = ["4 mm"]
rib_height = "0.4 mm"
rib_width = "0.6 mm"
rib_spacing = "3 mm"
r_min = "0.08 mm"
r_max = "0.14 mm"
station_spacing = "1 mm"

[damping]
alpha = 0.3

[stop]
steps = 1000000
)";
}

}  // namespace

TEST_CASE("a ribbed bar's profile: its ribs, its measure, and the nearest centres inside and outside it", "[reinforcement]") {
  const auto spec = ribbed_spec();
  const auto bar = make_ribbed_bar<2>(spec, {20e-3, 8e-3});
  // Ribs every 3 mm from the middle (10 mm), each wholly on the 0-20 mm bar: 1, 4, ..., 19 mm.
  REQUIRE(bar.ribs_m.size() == 7);
  CHECK(bar.ribs_m.front() == Approx(1e-3));
  CHECK(bar.ribs_m.back() == Approx(19e-3));
  // Area: the 3 x 20 mm strip and 7 lugs of 0.4 x 0.6 mm on each face.
  CHECK(bar.measure() == Approx(3e-3 * 20e-3 + 7 * 2 * 0.4e-3 * 0.6e-3).epsilon(1e-12));
  const auto bar3 = make_ribbed_bar<3>(spec, {20e-3, 8e-3, 8e-3});
  const double R = 1.5e-3, Ro = 1.9e-3;
  CHECK(bar3.measure() == Approx(M_PI * R * R * 20e-3 + 7 * M_PI * (Ro * Ro - R * R) * 0.6e-3).epsilon(1e-12));

  // push_out leaves a centre at least r from the profile (brute-force distance); confine puts a
  // sphere wholly inside it.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> s_of(0.5e-3, 19.5e-3), y_of(1.5e-3, 6.5e-3);
  const double r = 0.25e-3;
  int moved = 0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector2d x(s_of(rng), y_of(rng));
    const Eigen::Vector2d out = bar.push_out(x, r);
    moved += out != x;
    const double d = distance_to_profile(bar, out[0], std::abs(out[1] - 4e-3));
    INFO("from (" << x.transpose() * 1e3 << ") mm to (" << out.transpose() * 1e3 << ") mm");
    CHECK_FALSE(bar.contains(out));
    CHECK(d >= r - 2e-7);  // the brute force's sampling step
    const Eigen::Vector2d in = bar.confine(x, 0.1e-3);
    CHECK(bar.contains(in, 0.1e-3 - 1e-15));
  }
  CHECK(moved > 100);  // most of the points tried were near or in the bar
}

TEST_CASE("a bar packed in a block: its spheres fill its profile and ribs, the matrix's stay out of it", "[reinforcement]") {
  const auto parsed = parse_scene(test::write_scene(pull_scene(), "bar-block"));
  SceneRun<2> run(parsed);
  const auto& rep = run.specimen;
  REQUIRE(rep.bars.size() == 1);
  const auto& b = rep.bars[0];
  const auto bar = make_ribbed_bar<2>(parsed.engine.reinforcement[0], parsed.engine.particles.box_m);
  const auto& P = run.sim.particles;
  const auto steel = static_cast<std::uint8_t>(run.sim.interfaces.phase_index("steel"));
  std::vector<int> per_rib(bar.ribs_m.size(), 0);
  std::size_t bar_spheres = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool in_bar = P.id[i] >= b.first_id && P.id[i] < b.first_id + static_cast<std::int32_t>(b.spheres);
    CHECK(in_bar == (P.phase[i] == steel));
    if (in_bar) {
      ++bar_spheres;
      CHECK(bar.contains(P.position[i], P.radius[i] - 1e-12));
      if (bar.radial(P.position[i]) > bar.core_radius_m)
        for (std::size_t k = 0; k < bar.ribs_m.size(); ++k)
          if (std::abs(P.position[i][0] - bar.ribs_m[k]) < 0.5 * bar.rib_width_m) ++per_rib[k];
    } else {
      // A matrix sphere reaches into the profile by at most the bar's smallest radius.
      CHECK_FALSE(bar.contains(P.position[i]));
      CHECK(bar.push_out(P.position[i], P.radius[i] - b.r_min_m - 1e-9) == P.position[i]);
    }
  }
  CHECK(bar_spheres == b.spheres);
  for (int c : per_rib) CHECK(c >= 3);  // a 0.4 x 0.6 mm lug holds several spheres of 0.16-0.28 mm
  // The packing's target fraction of the profile (the default 0.80), to the last sphere's share.
  CHECK(b.sphere_measure / b.profile_measure == Approx(0.80).margin(0.005));
  // The two packings meet: bar-matrix bonds along both faces (at least one per matrix sphere's
  // width along each, 2 x 20 mm / 0.6 mm).
  CHECK(rep.bonds_per_interface[run.sim.interfaces.interface_index("steel-itz")] >= 2 * 20 / 0.6);
}

TEST_CASE("a 3D ribbed bar packed in a prism: its spheres inside its rings and core, the matrix's outside", "[reinforcement]") {
  const auto parsed = parse_scene(test::write_scene("dimension = 3\nseed = 6\n" + test::mortar_and_steel("24 MPa", "3 GPa", "16.8 MPa") + R"(
[particles]
source = "generate"
bond_range = 1.03
[particles.generate]
size = ["15 mm", "8 mm", "8 mm"]
r_min = "0.4 mm"
r_max = "0.6 mm"
phase = "mortar"
[reinforcement.bar]
diameter = "3 mm"
position = ["4 mm", "4 mm"]
rib_height = "0.4 mm"
rib_width = "0.8 mm"
rib_spacing = "3 mm"
r_min = "0.2 mm"
r_max = "0.3 mm"
[stop]
steps = 10
)", "bar-prism"));
  SceneRun<3> run(parsed);
  const auto& b = run.specimen.bars.at(0);
  const auto bar = make_ribbed_bar<3>(parsed.engine.reinforcement[0], parsed.engine.particles.box_m);
  REQUIRE(bar.ribs_m.size() == 5);  // 1.5, 4.5, ..., 13.5 mm: wholly on the 15 mm bar
  const auto& P = run.sim.particles;
  std::vector<int> per_rib(bar.ribs_m.size(), 0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool in_bar = P.id[i] >= b.first_id && P.id[i] < b.first_id + static_cast<std::int32_t>(b.spheres);
    if (in_bar) {
      CHECK(bar.contains(P.position[i], P.radius[i] - 1e-12));
      if (bar.radial(P.position[i]) > bar.core_radius_m)
        for (std::size_t k = 0; k < bar.ribs_m.size(); ++k)
          if (std::abs(P.position[i][0] - bar.ribs_m[k]) < 0.5 * bar.rib_width_m) ++per_rib[k];
    } else {
      CHECK(bar.push_out(P.position[i], P.radius[i] - b.r_min_m - 1e-9) == P.position[i]);
    }
  }
  // A ring of 0.4 x 0.8 mm around a 3 mm core holds spheres of 0.4-0.6 mm all round it.
  for (int c : per_rib) CHECK(c >= 5);
  // The 3D default fraction of the profile, 0.50, to the last sphere's share; the packing relaxed.
  CHECK(b.sphere_measure / b.profile_measure == Approx(0.50).margin(0.005));
  INFO("residual overlap " << run.specimen.generator_max_overlap << " of a radius after " << run.specimen.generator_sweeps << " sweeps");
  CHECK(run.specimen.generator_converged);
  CHECK(run.specimen.bonds_per_interface[run.sim.interfaces.interface_index("steel-itz")] > 100);
  REQUIRE(run.reinforcement != nullptr);
  CHECK(run.reinforcement->stations(0).size() == 9);  // every 1.5 mm, none within 0.6 mm of an end
}

TEST_CASE("a bar pulled out of a block: its axial force at every station balances the matrix's pull on the bar beyond it",
          "[reinforcement]") {
  const auto parsed = parse_scene(test::write_scene(pull_scene(), "bar-pull"));
  SceneRun<2> run(parsed);
  auto& sim = run.sim;
  auto& P = sim.particles;
  const auto& b = run.specimen.bars.at(0);
  REQUIRE(run.reinforcement != nullptr);
  const double L = 20e-3;
  auto in_bar = [&](std::size_t i) { return P.id[i] >= b.first_id && P.id[i] < b.first_id + static_cast<std::int32_t>(b.spheres); };
  // The block held at its left face; the bar's right end gripped and pulled 5 um to the right, then
  // held while the damping settles the block.
  std::vector<std::size_t> grip;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool held = !in_bar(i) && P.position[i][0] < 1e-3;
    const bool gripped = in_bar(i) && P.position[i][0] > L - 0.5e-3;
    if (held || gripped) {
      P.inv_mass[i] = 0.0;
      P.inv_inertia[i] = 0.0;
      P.velocity[i].setZero();
    }
    if (gripped) grip.push_back(i);
  }
  // The grips' work is not a wall's, so the ledger would see energy without work: no watchdog here.
  sim.pipeline.find("watchdog")->run = [](std::int64_t) {};
  const double v = 0.05, pull = 5e-6;
  const auto pull_steps = static_cast<std::int64_t>(pull / v / sim.dt_s);
  for (auto i : grip) P.velocity[i] = Eigen::Vector2d(v, 0.0);
  for (std::int64_t s = 0; s < pull_steps; ++s) sim.advance();
  for (auto i : grip) P.velocity[i].setZero();
  for (int s = 0; s < 30000; ++s) sim.advance();

  const auto N = run.reinforcement->axial_forces()[0];
  const auto& stations = run.reinforcement->stations(0);
  REQUIRE(stations.size() >= 15);
  // The matrix's force on the bar's spheres left of each station (pairs with one bar and one matrix sphere).
  std::vector<double> matrix_pull(stations.size(), 0.0);
  for (std::size_t i = 0; i < P.size(); ++i)
    for (auto p = sim.pairs.row_start[i]; p < sim.pairs.row_start[i + 1]; ++p) {
      const auto j = static_cast<std::size_t>(sim.pairs.j[p]);
      if (in_bar(i) == in_bar(j)) continue;
      const Eigen::Vector2d f_j = pair_force_on_j<2>(sim, i, p);
      const std::size_t bar_sphere = in_bar(i) ? i : j;
      const double on_bar = in_bar(j) ? f_j[0] : -f_j[0];
      for (std::size_t k = 0; k < stations.size(); ++k)
        if (P.position[bar_sphere][0] < stations[k]) matrix_pull[k] += on_bar;
    }
  double N_max = 0.0;
  for (double n : N) N_max = std::max(N_max, n);
  REQUIRE(N_max > 1.0);  // newtons: the pull loaded the bar
  for (std::size_t k = 0; k < stations.size(); ++k) {
    if (stations[k] > L - 1.5e-3) continue;  // the grip's own spheres are not the free body's
    INFO("station " << stations[k] * 1e3 << " mm: N = " << N[k] << " N, matrix on the bar beyond it " << -matrix_pull[k] << " N");
    // The free body of the bar left of the station: N + (matrix's force on it) = sum m a, which the
    // settling leaves at a small fraction of the load (measured: 1e-5 of N_max after 30,000 steps).
    CHECK(N[k] == Approx(-matrix_pull[k]).margin(1e-3 * N_max));
  }
  // The pull is carried into the block along the bar: N falls from the gripped end towards the
  // held face (measured 3.1 N to 0.92 N), where the block holds what is left.
  CHECK(N.front() < 0.5 * N[stations.size() - 3]);
  // The series columns read the profile at the samples: the last one's largest force is the bar's.
  REQUIRE_FALSE(run.recorder.rows().empty());
  CHECK(run.recorder.rows().back()[run.recorder.column("bar_axial_force_max")] == Approx(N_max).epsilon(0.02));
}
