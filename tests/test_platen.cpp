// Platen compression (MODEL.md sections 6, 7): far below the wave-dominated regime the specimen is
// in equilibrium, so the top and bottom platen forces agree, the elastic response is linear in strain,
// and strain is the platen displacement over H0. A ramp-in follows its stated linear law.
#include <catch2/catch.hpp>
#include <cmath>

#include "scene_run.hpp"
#include "support.hpp"

using namespace kolsky;

TEST_CASE("a slow platen test is in equilibrium and linear elastic before damage", "[platen]") {
  // Unbreakable bonds, 1 1/s to a strain of 2e-4: about 40 wave transits of the 6 mm specimen.
  const auto path = test::write_scene(
      test::platen_scene(2, 6.0, "[damping]\nalpha = 0.05\n[output]\nsample_every = 50\n", 1e6, 1e6, 1.0, 2e-4),
      "platen");
  const auto parsed = parse_scene(path);
  SceneRun<2> run(parsed);
  run.runner.progress = false;
  REQUIRE_FALSE(run.runner.run().aborted());
  const auto& rows = run.recorder.rows();
  const int c_strain = run.recorder.column("strain"), c_top = run.recorder.column("stress_top"),
            c_bottom = run.recorder.column("stress_bottom"), c_stress = run.recorder.column("stress"),
            c_time = run.recorder.column("time");
  REQUIRE(rows.size() > 50);
  const auto& last = rows.back();
  // Strain = v t / H0 exactly (no ramp).
  CHECK(last[c_strain] == Approx(1.0 * last[c_time]).epsilon(1e-9));
  // Equilibrium: top and bottom agree within 2 % (the wave term rho c v / sigma is ~1e-3 here).
  CHECK(std::abs(last[c_top] - last[c_bottom]) < 0.02 * last[c_stress]);
  // Linear: the stress at half the final strain is half the final stress, within 5 % (the first
  // transits of the loading wave and the seating of the platens on the rough surfaces).
  const auto half = std::min_element(rows.begin(), rows.end(), [&](const auto& a, const auto& b) {
    return std::abs(a[c_strain] - 0.5 * last[c_strain]) < std::abs(b[c_strain] - 0.5 * last[c_strain]);
  });
  const double secant_half = (*half)[c_stress] / (*half)[c_strain];
  const double secant_end = last[c_stress] / last[c_strain];
  CHECK(secant_half == Approx(secant_end).epsilon(0.05));
  CHECK(secant_end > 0.0);
  // The peak tracked every step is at least every sampled stress.
  for (const auto& r : rows) CHECK(run.platen->peak().stress_Pa >= r[c_stress]);
}

TEST_CASE("a platen ramp-in raises the speed linearly to rate * H0", "[platen]") {
  std::string text = test::platen_scene(2, 6.0, "", 24, 48, 10.0, 1e-3);
  text.replace(text.find("[platen]\n"), 9, "[platen]\nramp_time = \"20 us\"\n");
  const auto parsed = parse_scene(test::write_scene(text, "ramp"));
  SceneRun<2> run(parsed);
  run.runner.progress = false;
  CHECK(run.sim.pipeline.has("platen_ramp"));
  const double v_full = run.platen->platen_speed_m_s();
  auto& top = run.sim.walls[1];
  REQUIRE(top.name == "top");
  while (run.sim.time_s < 10e-6) run.sim.advance();
  // Speed set for the step that starts now: (t + dt) / ramp of the full speed; 1e-9: round-off.
  CHECK(-top.velocity_m_s[1] == Approx(v_full * (run.sim.time_s) / 20e-6).epsilon(1e-9));
  while (run.sim.time_s < 30e-6) run.sim.advance();
  CHECK(-top.velocity_m_s[1] == Approx(v_full).epsilon(1e-12));
  // Displacement after the ramp: v (t - ramp/2), as the integral of the linear ramp (one step's
  // worth of tolerance).
  const double expect = v_full * (run.sim.time_s - 10e-6);
  CHECK(-top.displacement_m[1] == Approx(expect).margin(2 * v_full * run.sim.dt_s));
}
