// The step pipeline is assembled from what the scene needs (principle 3): a scene without bonds,
// shear stiffness, walls, damping or gravity has no stage for them.
#include <catch2/catch.hpp>

#include "io/run_file_reader.hpp"
#include "run/scene_run.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

Simulation<2> pair_of_spheres(double nu, double mu_deg, bool bond) {
  Simulation<2> sim;
  test::single_material(sim, 2500.0, test::interface(1e9, nu, mu_deg, 1e6, 1e6));
  test::add_sphere(sim, Dim<2>::Vec(0, 0), 1e-3);
  test::add_sphere(sim, Dim<2>::Vec(2e-3, 0), 1e-3);
  if (bond) sim.bonds.add(0, 1, 0, 0.0);
  return sim;
}

std::string reason(const Simulation<2>& sim, const std::string& name) {
  for (const auto& s : sim.pipeline.stages())
    if (s.name == name) return s.reason;
  return "";
}

}  // namespace

TEST_CASE("a frictionless, unbonded scene without walls pays only for normal contacts", "[pipeline]") {
  auto sim = pair_of_spheres(0.0, 0.0, false);
  sim.initialise();
  CHECK(sim.pipeline.has("contact_forces"));
  CHECK_THAT(reason(sim, "contact_forces"), Catch::Contains("normal-only") && !Catch::Contains("bonded"));
  CHECK_THAT(reason(sim, "integrate"), Catch::Contains("translation only"));
  CHECK_FALSE(sim.needs_rotation());
  for (const char* absent : {"cundall_damping", "wall_forces", "move_walls", "gravity", "gravity_work"})
    CHECK_FALSE(sim.pipeline.has(absent));
  CHECK_THAT(sim.pipeline.explain(), Catch::Contains("not in the pipeline") && Catch::Contains("alpha_d = 0"));
}

TEST_CASE("friction without bonds adds shear springs and rotation, not breakage", "[pipeline]") {
  auto sim = pair_of_spheres(0.2, 18.0, false);
  sim.initialise();
  CHECK(sim.needs_rotation());
  CHECK_THAT(reason(sim, "contact_forces"), Catch::Contains("shear springs") && !Catch::Contains("bonded"));
}

TEST_CASE("bonds, walls, damping and gravity each add their stage", "[pipeline]") {
  auto sim = pair_of_spheres(0.2, 18.0, true);
  Wall<2> w;
  w.name = "floor";
  w.normal = Dim<2>::Vec(0, 1);
  w.point = Dim<2>::Vec(0, -1e-3);
  w.E_c_Pa = 1e9;
  sim.walls.push_back(w);
  sim.damping_alpha = 0.05;
  sim.gravity_m_s2 = Dim<2>::Vec(0, -9.81);
  sim.initialise();
  CHECK_THAT(reason(sim, "contact_forces"), Catch::Contains("bonded"));
  for (const char* present : {"damp_and_integrate", "wall_forces", "move_walls", "gravity", "gravity_work"})
    CHECK(sim.pipeline.has(present));
  // Without rigid clumps damping runs inside the integration pass, not as a pass of its own.
  CHECK_FALSE(sim.pipeline.has("cundall_damping"));
  CHECK_FALSE(sim.pipeline.has("integrate"));
  CHECK_THAT(reason(sim, "damp_and_integrate"), Catch::Contains("alpha_d = 0.05") && Catch::Contains("one pass"));
  // Stages run in hook order: forces before the ledger sample before integration.
  std::vector<std::string> order;
  for (const auto& s : sim.pipeline.stages()) order.push_back(s.name);
  auto at = [&](const std::string& n) { return std::find(order.begin(), order.end(), n) - order.begin(); };
  CHECK(at("contact_forces") < at("wall_forces"));
  CHECK(at("wall_forces") < at("energy_ledger"));
  CHECK(at("energy_ledger") < at("damp_and_integrate"));
  // Every stage is timed: after a few steps each has calls and the table lists it.
  for (int k = 0; k < 10; ++k) sim.advance();
  for (const auto& s : sim.pipeline.stages())
    if (s.every == 1) CHECK(s.calls == 10);
  CHECK_THAT(sim.pipeline.timing_table(1.0), Catch::Contains("damp_and_integrate"));
}

namespace {

std::vector<std::string> stage_names(const std::string& scene, const std::vector<std::string>& overrides = {}) {
  SceneRun<2> run(parse_scene(std::string(KOLSKY_SOURCE_DIR) + "/cases/" + scene, overrides));
  std::vector<std::string> names;
  for (const auto& s : run.sim.pipeline.stages()) names.push_back(s.name + ": " + s.reason);
  return names;
}

bool has_stage(const std::vector<std::string>& names, const std::string& stage, const std::string& text = "") {
  for (const auto& n : names)
    if (n.rfind(stage + ": ", 0) == 0 && n.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("concrete scenes: rigid clumps, platen, bars and the pulse shaper each add their stage only when asked for",
          "[pipeline][concrete]") {
  const auto breakable = stage_names("compression/small-2d.toml");
  const auto rigid = stage_names("compression/small-2d.toml", {"concrete.aggregates=rigid"});
  const auto shpb = stage_names("shpb/small-2d.toml");
  const auto shaped = stage_names("shpb/small-2d.toml", {"shpb.pulse_shaper.diameter=36 mm", "shpb.pulse_shaper.thickness=1 mm"});
  INFO("breakable: " << breakable.size() << " stages, rigid " << rigid.size() << ", SHPB " << shpb.size());
  for (const char* clump_stage : {"rigid_clump_forces", "rigid_clump_integrate"}) {
    CHECK_FALSE(has_stage(breakable, clump_stage));
    CHECK(has_stage(rigid, clump_stage));
    CHECK_FALSE(has_stage(shpb, clump_stage));
  }
  // Platen loading has its monitor and curve, the bar has none of them; the bars only in an SHPB scene.
  for (const char* platen_stage : {"platen_monitor", "platen_curve"}) {
    CHECK(has_stage(breakable, platen_stage));
    CHECK_FALSE(has_stage(shpb, platen_stage));
  }
  CHECK_FALSE(has_stage(breakable, "shpb_bars"));
  CHECK(has_stage(shpb, "shpb_bars"));
  CHECK_FALSE(has_stage(shpb, "shpb_bars", "pulse shaper"));
  CHECK(has_stage(shaped, "shpb_bars", "pulse shaper"));
  // Damping runs inside the integration pass, except with rigid clumps, whose bodies take the damped
  // member forces in between: there it is a pass of its own, on the free spheres.
  CHECK(has_stage(breakable, "damp_and_integrate", "alpha_d"));
  CHECK_FALSE(has_stage(breakable, "cundall_damping"));
  CHECK(has_stage(rigid, "cundall_damping", "free spheres"));
  CHECK(has_stage(rigid, "integrate"));
  CHECK_FALSE(has_stage(rigid, "damp_and_integrate"));
  // No ramp asked for, no ramp stage.
  CHECK_FALSE(has_stage(breakable, "platen_ramp"));
  CHECK(has_stage(stage_names("compression/small-2d.toml", {"platen.ramp_time=10 us"}), "platen_ramp"));
}

TEST_CASE("pores and mass scaling add no stage, and a stage that is not in the pipeline costs no time", "[pipeline][concrete]") {
  // Pores are holes in the packing and mass scaling rescales the masses once: neither is a step stage,
  // so the pipelines of the small concrete with and without them are the same, stage for stage.
  // (Names only: the reasons quote numbers such as the skin, which follow the spheres.)
  auto names = [](std::vector<std::string> v) {
    for (auto& n : v) n = n.substr(0, n.find(": "));
    return v;
  };
  const auto base = names(stage_names("compression/small-2d.toml"));
  CHECK(names(stage_names("compression/small-2d.toml", {"mesostructure.pore_fraction=0"})) == base);
  CHECK(names(stage_names("compression/small-2d.toml", {"mass_scaling.factor=10", "mass_scaling.reference_stress=5 MPa",
                                                        "mass_scaling.allow_above_limit=true"})) == base);
  // The per-stage timers of a short run: every stage of the pipeline ran and was timed, and a scene
  // without friction, bonds, damping or walls has no such timer at all (it cannot pay for them).
  SceneRun<2> run(parse_scene(std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml",
                              {"damping.alpha=0", "stop.steps=20"}));
  run.runner.progress = false;
  run.runner.run();
  for (const auto& s : run.sim.pipeline.stages()) {
    INFO(s.name);
    CHECK(s.calls > 0);
    CHECK(s.calls <= 20);
  }
  CHECK_FALSE(run.sim.pipeline.has("cundall_damping"));
  CHECK_FALSE(run.sim.pipeline.has("damp_and_integrate"));
  CHECK_THAT(run.sim.pipeline.timing_table(1.0), !Catch::Contains("damp"));
}

TEST_CASE("outputs nobody asked for are not written: strain snapshots and dispersed gauges only on request", "[pipeline][output]") {
  const auto dir = test::temp_dir("unasked");
  const std::string small = std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml";
  REQUIRE(test::run_kolsky(small, dir + "/plain", 0, {"stop.strain=0.002"}).status == 0);
  REQUIRE(test::run_kolsky(small, dir + "/asked", 0, {"stop.strain=0.002", "platen.snapshot_strains=[0.001]"}).status == 0);
  const auto plain = RunFileReader(dir + "/plain/run.h5").children("/snapshots");
  const auto asked = RunFileReader(dir + "/asked/run.h5").children("/snapshots");
  CHECK(plain == std::vector<std::string>{"end", "initial", "peak"});
  CHECK(asked.size() == plain.size() + 1);
  const std::string bar = std::string(KOLSKY_SOURCE_DIR) + "/cases/shpb/small-2d.toml";
  REQUIRE(test::run_kolsky(bar, dir + "/bar", 0, {"stop.time=\"40 us\""}).status == 0);
  CHECK_FALSE(RunFileReader(dir + "/bar/run.h5").has_dataset("/shpb/gauges_nondispersive/incident_strain"));
}

TEST_CASE("stages of one hook run in the order added, and one added ahead runs before them", "[pipeline]") {
  Pipeline p;
  std::string ran;
  auto stage = [&](const std::string& name, Hook hook) { return Stage{name, "", hook, [&ran, name](std::int64_t) { ran += name; }}; };
  p.add(stage("f", Hook::forces));
  p.add(stage("a", Hook::sample));
  p.add(stage("b", Hook::sample));
  p.add(stage("i", Hook::integrate));
  p.add_ahead(stage("s", Hook::sample));  // e.g. what a split run shares before the samples read it
  p.add_ahead(stage("n", Hook::neighbours));
  p.run_step(0);
  CHECK(ran == "nfsabi");
}
