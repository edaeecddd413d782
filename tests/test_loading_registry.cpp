// A loading written and registered in this file alone (a "toy" press: one wall squeezing the specimen
// at a constant speed against a fixed one) runs through everything the lab's own loadings do: scene
// parsing with its own keys and stop rule, --explain, a whole `kolsky run`, /summary read back, the
// DIF table and `kolsky dif`. Nothing outside this file knows its name.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "dif_command.hpp"
#include "dif_table.hpp"
#include "io/run_file_reader.hpp"
#include "run/loading_registry.hpp"
#include "run/run_summary.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

struct ToySpec {
  double speed_m_s = 0.0;
  std::optional<double> stop_displacement_m;
};

template <int D>
class ToyPress final : public Loading<D> {
 public:
  ToyPress(const ToySpec& spec, const LoadingContext& c) : spec_(spec), specimen_(c.specimen) {}

  void add_to(Simulation<D>& sim) override {
    const double E = sim.interfaces.max_modulus_Pa();
    bottom_ = sim.walls.size();
    sim.walls.push_back(axis_wall<D>("toy_anvil", 1, specimen_.box_min[1], true, E));
    top_ = sim.walls.size();
    Wall<D> ram = axis_wall<D>("toy_ram", 1, specimen_.box_max[1], false, E);
    ram.velocity_m_s[1] = -spec_.speed_m_s;
    sim.walls.push_back(ram);
  }

  void attach(Simulation<D>& sim, SeriesRecorder& recorder, std::vector<StopCondition>& stops) override {
    sim_ = &sim;
    sim.pipeline.add({"toy_peak", "the toy's peak stress every step", Hook::after_forces,
                      [this](std::int64_t) { peak_Pa_ = std::max(peak_Pa_, stress_Pa()); }});
    recorder.add({"toy_stress", "Pa", "ram force / loaded area"}, [this] { return stress_Pa(); });
    recorder.add({"toy_strain", "", "ram travel / height"}, [this] { return strain(); });
    if (spec_.stop_displacement_m)
      stops.push_back({[this]() -> std::optional<std::string> {
                         if (-sim_->walls[top_].displacement_m[1] >= *spec_.stop_displacement_m) return "toy ram travel reached";
                         return std::nullopt;
                       },
                       [this] { return -sim_->walls[top_].displacement_m[1] / *spec_.stop_displacement_m; }});
  }

  std::optional<double> expected_steps(double dt_s) const override {
    if (!spec_.stop_displacement_m) return std::nullopt;
    return *spec_.stop_displacement_m / spec_.speed_m_s / dt_s;
  }

  std::string header() const override { return "toy press: ram at " + num(spec_.speed_m_s) + " m/s\n"; }

  std::vector<std::pair<std::string, double>> start_attributes() const override { return {{"toy_speed_m_s", spec_.speed_m_s}}; }

  void save_state(StateWriter& out) const override { out.put("toy_peak_Pa", peak_Pa_); }
  void restore_state(StateReader& in) override { in.get("toy_peak_Pa", peak_Pa_); }

  Measurement finish(RunFile& file, const RunEnd&, std::vector<std::string>& lines) override {
    file.set_number_attribute("/meta", "toy_peak_stress_Pa", peak_Pa_);
    lines.push_back("  toy press: peak stress " + num(peak_Pa_ / 1e6) + " MPa");
    Measurement m = measures();
    m.strength_Pa = peak_Pa_;
    m.rate_per_s = spec_.speed_m_s / height();
    m.indicators = "none";
    m.curve_strain = "/series/toy_strain";
    m.curve_stress = "/series/toy_stress";
    m.strain_series = "toy_strain";
    return m;
  }

  static Measurement measures() {
    Measurement m;
    m.test = "toy";
    m.title = "toy press";
    m.strength_symbol = "f_c";
    m.reference_candidate = true;
    return m;
  }

 private:
  double height() const { return specimen_.box_max[1] - specimen_.box_min[1]; }
  double stress_Pa() const { return -sim_->walls[top_].force_on_particles_N[1] / specimen_.cross_section_m2(1); }
  double strain() const { return -sim_->walls[top_].displacement_m[1] / height(); }

  ToySpec spec_;
  SpecimenReport specimen_;
  Simulation<D>* sim_ = nullptr;
  std::size_t bottom_ = 0, top_ = 0;
  double peak_Pa_ = 0.0;
};

class ToyScene final : public LoadingScene {
 public:
  ToyScene(SceneReader& r, const EngineScene&) {
    spec_.speed_m_s = r.quantity("toy.speed", Unit::velocity, {0.0, 1e3, true});
    if (r.has("toy.stop_travel")) spec_.stop_displacement_m = r.quantity("toy.stop_travel", Unit::length, {0.0, 1.0, true});
  }
  Measurement measures() const override { return ToyPress<2>::measures(); }
  std::unique_ptr<Loading<2>> build_2d(const LoadingContext& c) const override { return std::make_unique<ToyPress<2>>(spec_, c); }
  std::unique_ptr<Loading<3>> build_3d(const LoadingContext& c) const override { return std::make_unique<ToyPress<3>>(spec_, c); }
  bool has_stop_condition() const override { return spec_.stop_displacement_m.has_value(); }

 private:
  ToySpec spec_;
};

const RegisterLoading kToy{{"toy", "a test's press", [](SceneReader& r, const EngineScene& e) -> std::unique_ptr<LoadingScene> {
                              return std::make_unique<ToyScene>(r, e);
                            }, ""}};

std::string toy_scene(const std::string& speed) {
  // The test suite's 6 mm bonded mortar plate with the platen replaced by the toy press.
  std::string t = test::platen_scene(2, 6.0, "");
  t.replace(t.find("[platen]"), t.find("[stop]") - t.find("[platen]"), "[toy]\nspeed = \"" + speed + "\"\nstop_travel = \"3 um\"\n");
  t.replace(t.find("[stop]\nstrain"), std::string::npos, "");
  return t;
}

}  // namespace

TEST_CASE("a loading registered from one file runs, explains itself and is tabled", "[loading]") {
  const auto dir = test::temp_dir("toy-loading");
  const auto slow = test::write_scene(toy_scene("0.06 m/s"), "toy-slow");
  const auto fast = test::write_scene(toy_scene("0.6 m/s"), "toy-fast");
  REQUIRE(loading_registry().find("toy"));

  // The scene: its own keys and stop rule; an unknown key of its section is refused like any other.
  const auto parsed = parse_scene(slow);
  CHECK(parsed.loading_name == "toy");
  CHECK(parsed.loading->has_stop_condition());
  CHECK_THROWS_WITH(parse_scene(slow, {"toy.sped=1"}), Catch::Contains("unknown key 'toy.sped'"));

  // --explain names the toy's stage and header.
  const auto explained = test::run_kolsky(slow, dir + "/explain", 0, {}, true);
  REQUIRE(explained.status == 0);
  CHECK_THAT(explained.out, Catch::Contains("toy press: ram at 0.06 m/s") && Catch::Contains("toy_peak") &&
                                Catch::Contains("toy_ram"));

  // The run: its console line, its own /meta, and /summary as the tables read it.
  const auto run = test::run_kolsky(slow, dir + "/slow");
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK_THAT(run.out, Catch::Contains("toy ram travel reached") && Catch::Contains("toy press: peak stress"));
  REQUIRE(test::run_kolsky(fast, dir + "/fast").status == 0);
  const auto s = read_run_summary(dir + "/slow/run.h5");
  CHECK(s.loading == "toy");
  CHECK(s.test == "toy");
  const RunFileReader f(dir + "/slow/run.h5");
  CHECK(f.number("/meta", "toy_speed_m_s") == 0.06);
  CHECK(s.strength() == f.number("/meta", "toy_peak_stress_Pa"));
  // The peak tracked every step bounds every sampled stress, and the largest sample comes within a
  // sample interval of it (the elastic plate's stress rises by ~1/1000 of its peak per sample here).
  const auto stress = f.doubles("/series/toy_stress");
  const double sampled = *std::max_element(stress.begin(), stress.end());
  CHECK(s.strength() >= sampled);
  CHECK(sampled == Approx(s.strength()).epsilon(0.01));
  CHECK(s.rate() == Approx(0.06 / 6e-3).epsilon(0.05));  // speed / height (the plate is 6 mm, within a sphere)

  // The DIF table and `kolsky dif`: the slow toy run is the default reference.
  const auto f_fast = read_run_summary(dir + "/fast/run.h5");
  const std::vector<RunSummary> runs = {s, f_fast};
  const RunSummary* ref = default_reference(runs);
  REQUIRE(ref);
  CHECK(ref->path == s.path);
  const auto table = make_dif_table(runs, *ref, DifOptions{});
  REQUIRE(table.rows.size() == 2);
  CHECK(table.rows[1].dif == Approx(f_fast.strength() / s.strength()));
  DifCommandOptions o;
  o.inputs = {dir + "/slow", dir + "/fast"};
  o.output = dir + "/dif";
  const auto dif = test::captured([&] { return dif_command(o); });
  INFO(dif.out << dif.err);
  CHECK(dif.status == 0);
  CHECK_THAT(dif.out, Catch::Contains("toy") && Catch::Contains("reference (the slowest completed toy press run)"));
  CHECK(std::filesystem::exists(dir + "/dif.h5"));
}
