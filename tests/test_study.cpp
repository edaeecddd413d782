// The accuracy study: the ladders it plans, and a real study of a small mortar plate whose
// costs follow from the engine's own rules (steps ~ 1 / safety factor; mass scaling by k shortens
// the run by sqrt(k)) and whose skin ladder changes nothing but the rebuild count.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "accuracy_study.hpp"
#include "io/figure_python.hpp"
#include "report_command.hpp"
#include "study_command.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

// The knobs a loading adds, from a scene of it, for a base run at step dt.
std::vector<Knob> loading_knobs(const std::string& scene_path, double dt_s, std::vector<VaryKey>* vary = nullptr) {
  const auto parsed = parse_scene(scene_path);
  if (vary) *vary = parsed.loading->vary_keys();
  return parsed.loading->study_knobs(StudyBase{dt_s, 0.5, false});
}

StudyFacts platen_facts() {
  StudyFacts f;
  f.generated = true;
  f.r_min_m = 0.3e-3;
  f.r_max_m = 0.6e-3;
  f.min_gap_m = 0.6e-3;
  f.damping_alpha = 0.05;
  f.safety_factor = 0.5;
  f.stable_dt_s = 4.3e-8;
  f.prescribed_rate_per_s = 10.0;
  f.loading_knobs = loading_knobs(test::write_scene(test::platen_scene(2, 6.0, ""), "study-facts"), f.stable_dt_s,
                                  &f.loading_vary_keys);
  return f;
}

const Knob& knob(const std::vector<Knob>& ks, const std::string& name) {
  for (const auto& k : ks)
    if (k.name == name) return k;
  FAIL("no knob " << name);
  return ks.front();
}

int study_quiet(StudyOptions o, std::string* text = nullptr) {
  o.program = KOLSKY_BINARY;
  const auto r = test::captured([&] { return study_command(o); });
  if (text) *text = r.out + r.err;
  return r.status;
}

// study.csv as rows of named fields, quotes removed (no quoted commas in the fields read here).
std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  std::vector<std::string> head;
  std::stringstream h(line);
  for (std::string c; std::getline(h, c, ',');) head.push_back(c);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(f, line)) {
    std::map<std::string, std::string> r;
    std::stringstream s(line);
    std::size_t k = 0;
    for (std::string c; k < head.size() && std::getline(s, c, ','); ++k)
      r[head[k]] = c.size() >= 2 && c.front() == '"' ? c.substr(1, c.size() - 2) : c;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST_CASE("the study's ladders run coarse to fine with the finest as the reference", "[study]") {
  const auto ks = default_knobs(platen_facts());
  const auto& dt = knob(ks, "dt");
  REQUIRE(dt.values.size() == 4);  // 0.9 0.5 0.2 0.1: the paper's step (1e-9 s) would be 43 x the steps
  CHECK(dt.values.front().label == "0.9");
  CHECK(dt.values.back().label == "0.1");
  CHECK(dt.values.back().reference);
  CHECK(dt.values[1].overrides.empty());  // 0.5 is the base run itself
  CHECK(dt.note.find("43") != std::string::npos);

  // At 100 1/s the paper's 1e-10 s is ~430 x; at 1 1/s (1e-8 s) it is 4.3 x and joins the ladder by its step.
  auto slow = platen_facts();
  slow.prescribed_rate_per_s = 1.0;
  const auto slow_knobs = default_knobs(slow, {"dt"});
  const auto& dt_slow = knob(slow_knobs, "dt");
  REQUIRE(dt_slow.values.size() == 5);
  CHECK(dt_slow.values[3].label == "paper");  // 1e-8 / 8.6e-8 = s 0.116: between 0.2 and 0.1
  CHECK(dt_slow.values[3].overrides == std::vector<std::string>{"time_step.rule=paper"});

  const auto& res = knob(ks, "resolution");
  REQUIRE(res.values.size() == 4);
  CHECK(res.values.back().label == "0.7");
  CHECK(res.values.back().reference);
  // Radii scaled, the mesostructure pinned to the base's min_gap.
  CHECK(res.values.front().overrides ==
        std::vector<std::string>{"particles.generate.r_min=0.0006 m", "particles.generate.r_max=0.0012 m",
                                 "mesostructure.min_gap=0.0006 m"});
  CHECK(knob(ks, "damping").values.back().label == "0");
  CHECK(knob(ks, "samples").values.back().label == "10000");  // finest: the most rows
  CHECK(knob(ks, "noise").values.size() == 4);
  for (const auto& k : ks) CHECK(k.name != "bars");  // a platen case has no bars
  // 2D: the default skin is 0.3 mean radii, the base run; in 3D the engine chooses it, so the base
  // run is "auto" and every fixed skin, 0.3 too, is set (mean radius 0.45 mm here).
  const auto& skin_2d = knob(ks, "skin");
  REQUIRE(skin_2d.values.size() == 4);
  CHECK(skin_2d.values[2].label == "0.3");
  CHECK(skin_2d.values[2].overrides.empty());
  auto solid = platen_facts();
  solid.dimension = 3;
  const auto solid_knobs = default_knobs(solid, {"skin"});
  const auto& skin_3d = knob(solid_knobs, "skin");
  REQUIRE(skin_3d.values.size() == 5);
  CHECK(skin_3d.values.front().label == "auto");
  CHECK(skin_3d.values.front().overrides.empty());
  CHECK(skin_3d.values[3].label == "0.3");
  REQUIRE(skin_3d.values[3].overrides.size() == 1);
  CHECK_THAT(skin_3d.values[3].overrides[0], Catch::StartsWith("neighbours.skin="));
  CHECK(std::stod(skin_3d.values[3].overrides[0].substr(16)) == Approx(0.3 * 0.45e-3));
  CHECK(skin_3d.values.back().label == "0.1");
  CHECK(skin_3d.values.back().reference);

  // An SHPB scene (steel bars, c_0 = sqrt(210 GPa / 7850 kg/m^3) = 5172 m/s; c_0 dt = 0.22 mm, so the
  // default 1 mm cell is n = 1) adds its bars and no mass scaling.
  auto shpb = platen_facts();
  shpb.prescribed_rate_per_s.reset();
  shpb.loading_knobs = loading_knobs(std::string(KOLSKY_SOURCE_DIR) + "/cases/shpb/small-2d.toml", shpb.stable_dt_s,
                                     &shpb.loading_vary_keys);
  const auto sk = default_knobs(shpb);
  const auto& bars = knob(sk, "bars");
  REQUIRE(bars.values.size() == 3);  // n = 4, 2, 1: Courant 1 is exact and the reference
  CHECK(bars.values.back().label == "1");
  CHECK(bars.values.back().reference);
  CHECK(bars.values.back().overrides.empty());
  REQUIRE(bars.values.front().overrides.size() == 1);
  const double c0 = std::sqrt(210e9 / 7850.0), cell = c0 * shpb.stable_dt_s / 4.0;  // n = 4: c_0 dt / 4
  CHECK_THAT(bars.values.front().overrides[0], Catch::StartsWith("shpb.max_cell="));
  CHECK(std::stod(bars.values.front().overrides[0].substr(14)) == Approx(cell).epsilon(1e-5));
  for (const auto& k : sk) CHECK(k.name != "mass_scaling");

  // --vary: known keys ordered coarse to fine; an unknown key keeps the given order, first = reference.
  const auto v = knob_from_vary("neighbours.skin=0.1 mm,\"0.5 mm\",0.0002", platen_facts());
  REQUIRE(v.values.size() == 3);
  CHECK(v.values.front().label == "0.5 mm");
  CHECK(v.values.back().label == "0.1 mm");
  CHECK(v.values.back().reference);
  const auto u = knob_from_vary("concrete.itz_factor=0.7,0.5", platen_facts());
  CHECK(u.values.front().reference);
  CHECK(u.values.back().overrides == std::vector<std::string>{"concrete.itz_factor=0.5"});
  CHECK_THROWS_WITH(knob_from_vary("damping.alpha=0.1", platen_facts()), Catch::Contains("at least two"));
  CHECK_THROWS_WITH(knob_from_vary("damping.alpha", platen_facts()), Catch::Contains("KEY=v1,v2"));
  CHECK_THROWS_WITH(default_knobs(platen_facts(), {"dtt"}), Catch::Contains("dt, resolution"));
}

TEST_CASE("a study of a small mortar plate: costs follow the engine's rules, the skin changes no result", "[study]") {
  const auto dir = test::temp_dir("study");
  std::filesystem::create_directories(dir);
  // The quick start's mortar at 10 x 10 mm, stopped at a strain past the peak (not by the chaotic
  // post-peak drop), so every run covers the same simulated time.
  std::ifstream q(std::string(KOLSKY_SOURCE_DIR) + "/cases/quickstart.toml");
  std::stringstream text;
  text << q.rdbuf();
  std::string scene = text.str();
  scene.replace(scene.find("[\"20 mm\", \"20 mm\"]"), 18, "[\"10 mm\", \"10 mm\"]");
  scene = scene.substr(0, scene.find("[stop]")) + "[stop]\nstrain = 0.003\n";
  const std::string path = dir + "/plate.toml";
  std::ofstream(path) << scene;

  StudyOptions o;
  o.scene_path = path;
  o.knobs = {"dt", "skin", "mass_scaling", "noise"};
  o.output_dir = dir + "/out";
  o.parallel_runs = 2;
  std::string log;
  REQUIRE(study_quiet(o, &log) == 0);
  INFO(log);
  const auto rows = read_csv(o.output_dir + "/study.csv");
  REQUIRE(rows.size() == 4 + 4 + 4 + 4);
  auto find = [&](const std::string& k, const std::string& v) {
    for (const auto& r : rows)
      if (r.at("knob") == k && r.at("value") == v) return r;
    FAIL("no row " << k << " " << v);
    return rows.front();
  };
  auto steps = [&](const std::string& k, const std::string& v) { return std::stod(find(k, v).at("steps")); };
  for (const auto& r : rows) {
    CHECK(r.at("status") == "completed");
    if (r.at("reference") == "1") CHECK(std::stod(r.at("error_f_c")) == 0.0);
  }
  // dt = s x limit, so steps x s is the same for every s: within 2 % (the limit is re-evaluated at
  // rebuilds, which fall at other strains for other steps).
  const double s01 = steps("dt", "0.1") * 0.1;
  for (const char* s : {"0.9", "0.5", "0.2"}) CHECK(steps("dt", s) * std::stod(s) == Approx(s01).epsilon(0.02));
  // Mass scaling by k: dt grows by sqrt(k), the run is sqrt(k) times shorter (2 %).
  CHECK(steps("mass_scaling", "100") * 10.0 == Approx(steps("mass_scaling", "1")).epsilon(0.02));
  // The skin decides which pairs are listed, never which touch: the same steps and f_c (0.1 %,
  // against a noise floor of percents: a chaotic difference would show).
  for (const char* s : {"1", "0.6", "0.3"}) {
    CHECK(steps("skin", s) == Approx(steps("skin", "0.1")).epsilon(0.01));
    CHECK(std::stod(find("skin", s).at("error_f_c")) < 1e-3);
  }
  // The recommendations name every knob but the noise, and the figure is drawn where matplotlib is.
  std::ifstream rec(o.output_dir + "/recommendations.txt");
  std::stringstream r;
  r << rec.rdbuf();
  for (const char* k : {"dt:", "skin:", "mass_scaling:", "noise floor"}) CHECK(r.str().find(k) != std::string::npos);
  if (!find_figure_python().empty()) CHECK(std::filesystem::exists(o.output_dir + "/study-10.png"));

  // A second call reruns nothing; one with another --set for every run reruns everything (the runs in
  // the directory are of other settings, though their names are the same).
  std::string again;
  REQUIRE(study_quiet(o, &again) == 0);
  CHECK(again.find(": running") == std::string::npos);
  o.knobs = {"noise"};
  o.overrides = {"stop.strain=0.0025"};
  REQUIRE(study_quiet(o, &again) == 0);
  CHECK(again.find("r10__base: running") != std::string::npos);
  CHECK(again.find("done already") == std::string::npos);
}

TEST_CASE("the study refuses what it cannot do, with exit status 2", "[study]") {
  StudyOptions o;
  o.scene_path = std::string(KOLSKY_SOURCE_DIR) + "/cases/shpb/small-2d.toml";
  o.rates = {"100"};
  std::string log;
  CHECK(study_quiet(o, &log) == 2);
  CHECK(log.find("its rate is the striker's") != std::string::npos);
  o.rates.clear();
  o.knobs = {"timestep"};
  CHECK(study_quiet(o, &log) == 2);
  CHECK(log.find("unknown knob \"timestep\"") != std::string::npos);
  o.knobs.clear();
  o.vary = {"damping.alpha=0.1,"};
  CHECK(study_quiet(o, &log) == 2);
  CHECK(log.find("empty value") != std::string::npos);
}
