// Calibration: the update rule, the overrides it writes, and a real calibration of a small
// mortar plate to E and f_c both 25 % higher. The test's independent number is the similarity of the
// bonded model: scaling every contact modulus and every bond strength by k multiplies every force by
// k at the same displacements (eqs. 1-6), so E and f_c grow by k and the strains stay; the factors it
// lands on must both be 1.25, up to inertia (the same masses under k times the forces) and the
// specimen's round-off noise.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "calibrate_command.hpp"
#include "calibration.hpp"
#include "run/run_summary.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

std::string pascals(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g Pa", v);
  return b;
}

// Runs the calibration (its table goes to stdout; `log` holds what went through std::cout); returns
// its status and the fields of the last row of calibration.csv.
int calibrate_quiet(CalibrateOptions o, std::string& log, std::vector<std::string>& last_row, int& rows) {
  o.program = KOLSKY_BINARY;
  std::ostringstream out;
  auto* old = std::cout.rdbuf(out.rdbuf());
  const int status = calibrate_command(o);
  std::cout.rdbuf(old);
  log = out.str();
  std::ifstream csv(o.output_dir + "/calibration.csv");
  std::string line, last;
  rows = 0;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    last = line;
    ++rows;
  }
  last_row.clear();
  std::stringstream fields(last);
  for (std::string x; std::getline(fields, x, ',');) last_row.push_back(x);
  return status;
}

// Runs a calibration that must converge; returns the factors of its last iteration (stiffness,
// strength, tension ratio).
std::vector<double> converged_factors(const CalibrateOptions& o, int* iterations = nullptr) {
  std::string log;
  std::vector<std::string> last;
  int rows = 0;
  const int status = calibrate_quiet(o, log, last, rows);
  REQUIRE(status == 0);
  REQUIRE(last.size() > 3);
  if (iterations) *iterations = rows;
  return {std::stod(last[1]), std::stod(last[2]), std::stod(last[3])};
}

}  // namespace

TEST_CASE("calibration steps multiply each factor by target / measured, and write the interfaces' overrides",
          "[calibrate]") {
  CalibrationTarget t;
  t.E_Pa = 30e9;
  t.f_c_Pa = 40e6;
  t.tolerance = 0.02;
  CalibrationStep s;
  s.stiffness_factor = 2.0;
  s.strength_factor = 0.5;
  s.E_Pa = 20e9;
  s.f_c_Pa = 50e6;
  CHECK_FALSE(s.converged(t));
  const auto n = next_step({s}, t);
  CHECK(n.stiffness_factor == Approx(3.0));
  CHECK(n.strength_factor == Approx(0.4));
  CHECK(n.tension_ratio == 1.0);  // no tension target: T follows C
  s.E_Pa = 30.5e9;
  s.f_c_Pa = 39.5e6;
  CHECK(s.converged(t));
  s.f_c_Pa.reset();
  CHECK_THROWS_WITH(next_step({s}, t), Catch::Contains("no E or no f_c"));

  // With a tension target the ratio T / C moves f_t / f_c: proportionally at the first step, then by
  // the secant of the last two (here f_t / f_c grew as ratio^0.5, so the secant's slope is 0.5).
  t.f_t_Pa = 4e6;  // f_t / f_c = 0.1 wanted
  CalibrationStep a;
  a.E_Pa = 30e9;
  a.f_c_Pa = 40e6;
  a.f_t_Pa = 2e6;  // 0.05 measured
  const auto b = next_step({a}, t);
  CHECK(b.tension_ratio == Approx(2.0));
  CHECK(b.strength_factor == Approx(1.0));
  CalibrationStep b_run = b;
  b_run.E_Pa = 30e9;
  b_run.f_c_Pa = 40e6;
  b_run.f_t_Pa = 2e6 * std::sqrt(2.0);
  const auto c = next_step({a, b_run}, t);
  CHECK(c.tension_ratio == Approx(4.0));  // ratio^0.5 = 2 needs ratio 4

  InterfaceTable table;
  auto named = [](const char* name, double E, double C, double T) {
    InterfaceParams p;
    p.name = name;
    p.E_c_Pa = E;
    p.nu_c = 0.2;
    p.tan_mu = 0.32;
    p.C_Pa = C;
    p.T_Pa = T;
    return p;
  };
  table.add_interface(named("mortar", 11.2e9, 48e6, 24e6));
  table.add_interface(named("aggregate", 22.4e9, 96e6, 48e6));
  CalibrationStep f;
  f.stiffness_factor = 2.0;
  f.strength_factor = 0.5;
  // With [concrete] only the mortar is set: the aggregate and the ITZ are factors of it.
  CHECK(calibration_overrides(table, true, f) ==
        std::vector<std::string>{"concrete.mortar.E_c=2.24e+10 Pa", "concrete.mortar.C=24000000 Pa",
                                 "concrete.mortar.T=12000000 Pa"});
  const auto all = calibration_overrides(table, false, f);
  REQUIRE(all.size() == 6);
  CHECK(all[3] == "interfaces.aggregate.E_c=4.48e+10 Pa");
  CHECK(all[5] == "interfaces.aggregate.T=24000000 Pa");
  f.tension_ratio = 1.5;  // T x strength x ratio, C x strength
  CHECK(calibration_overrides(table, false, f)[2] == "interfaces.mortar.T=18000000 Pa");
  CHECK(calibration_overrides(table, false, f)[1] == "interfaces.mortar.C=24000000 Pa");
}

TEST_CASE("calibrating a mortar plate to E and f_c 25 % higher lands on factors 1.25 and 1.25", "[calibrate]") {
  // 10 mm plate at 10 1/s: ~36 wave transits before the peak, a quasi-static test.
  const auto scene = test::write_scene(test::platen_scene(2, 10.0, "post_peak_fraction = 0.7\n", 24, 48, 10.0, 0.01), "cal");
  const auto dir = test::temp_dir("calibrate");
  REQUIRE(test::run_kolsky(scene, dir + "/plain").status == 0);
  const auto plain = read_run_summary(dir + "/plain/run.h5");
  REQUIRE(plain.E_Pa);
  REQUIRE_FALSE(plain.apparent);

  CalibrateOptions o;
  o.scene_path = scene;
  o.E = pascals(1.25 * *plain.E_Pa);
  o.f_c = pascals(1.25 * plain.strength());
  o.tolerance = 0.03;  // above the plate's round-off noise (~2 % on f_c); below it no calibration converges
  o.output_dir = dir + "/cal";
  int rows = 0;
  const auto k = converged_factors(o, &rows);
  CHECK(rows >= 2);  // the first run is the plain scene, 20 % low on both
  CHECK(rows <= 3);  // proportional relations: Newton converges in one step, two with the noise
  // Within 4 %: the calibration's own tolerance (3 %) on E and f_c, plus the noise of a brittle peak.
  CHECK(k[0] == Approx(1.25).epsilon(0.04));
  CHECK(k[1] == Approx(1.25).epsilon(0.04));
  std::ifstream res(o.output_dir + "/calibrated.txt");
  std::stringstream r;
  r << res.rdbuf();
  CHECK(r.str().find("interfaces.mortar.E_c=") != std::string::npos);

  // A scene without a platen, and a target that is not a pressure: exit status 2.
  o.E = "30 mm";
  CHECK(calibrate_command(o) == 2);
  o.E = "30 GPa";
  o.scene_path = std::string(KOLSKY_SOURCE_DIR) + "/cases/shpb/small-2d.toml";
  CHECK(calibrate_command(o) == 2);
}

TEST_CASE("calibrating with a Brazilian disc: E, f_c and f_t all 25 % higher land on 1.25, 1.25 and ratio 1", "[calibrate][brazilian]") {
  // The plate of the test above and the disc of cases/tension/brazilian-2d.toml share the mortar
  // interface; by similarity the three targets at 1.25 x the plain values need every factor 1.25 and
  // no change of T / C.
  const auto scene = test::write_scene(test::platen_scene(2, 10.0, "post_peak_fraction = 0.7\n", 24, 48, 10.0, 0.01), "cal3");
  const std::string disc = std::string(KOLSKY_SOURCE_DIR) + "/cases/tension/brazilian-2d.toml";
  const auto dir = test::temp_dir("calibrate-tension");
  REQUIRE(test::run_kolsky(scene, dir + "/plain").status == 0);
  REQUIRE(test::run_kolsky(disc, dir + "/disc").status == 0);
  const auto plain = read_run_summary(dir + "/plain/run.h5"), split = read_run_summary(dir + "/disc/run.h5");
  REQUIRE(plain.E_Pa);
  REQUIRE(split.test == "brazilian");
  REQUIRE_FALSE(split.apparent);  // split through the centre, and not wave dominated
  CalibrateOptions o;
  o.scene_path = scene;
  o.tension_scene = disc;
  o.E = pascals(1.25 * *plain.E_Pa);
  o.f_c = pascals(1.25 * plain.strength());
  o.f_t = pascals(1.25 * split.strength());
  o.tolerance = 0.06;  // the plate's f_c moves by up to 5 % for a 1 % change of the factors (round-off noise)
  o.output_dir = dir + "/cal";
  int rows = 0;
  const auto k = converged_factors(o, &rows);
  CHECK(rows <= 3);  // similarity: the first step lands within the tolerance, a second one with the noise
  CHECK(k[0] == Approx(1.25).epsilon(0.04));
  CHECK(k[1] == Approx(1.25).epsilon(0.04));
  // 8 %: this disc's f_t moves by 5-7 % with round-off alone (measured between the x86-64-v2 and the
  // FMA build), and a second secant step fits T / C to that noise (1.074 measured with FMA).
  CHECK(k[2] == Approx(1.0).epsilon(0.08));

  // --f-t without a Brazilian scene, or with a compression scene as the tension scene: exit 2.
  o.tension_scene.clear();
  CHECK(calibrate_command(o) == 2);
  o.tension_scene = scene;
  CHECK(calibrate_command(o) == 2);
}

TEST_CASE("calibrating the small concrete sets the mortar, and aggregate and ITZ follow by their factors", "[calibrate][concrete]") {
  // cases/compression/small-2d.toml at 10 1/s (12 wave transits before its peak): targets 20 % above
  // its own E and f_c; with [concrete] only concrete.mortar.* is set, and the specimen's aggregate and
  // ITZ interfaces scale with it (Table 1's factors), so similarity gives factors 1.2 and 1.2.
  const std::string scene = std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml";
  const auto dir = test::temp_dir("calibrate-concrete");
  const std::vector<std::string> set = {"stop.strain=0.006"};
  REQUIRE(test::run_kolsky(scene, dir + "/plain", 0, set).status == 0);
  const auto plain = read_run_summary(dir + "/plain/run.h5");
  REQUIRE(plain.E_Pa);
  CalibrateOptions o;
  o.scene_path = scene;
  o.overrides = set;
  o.E = pascals(1.2 * *plain.E_Pa);
  o.f_c = pascals(1.2 * plain.strength());
  o.tolerance = 0.05;  // the concrete's f_c noise at this size (study: a few %)
  o.output_dir = dir + "/cal";
  int rows = 0;
  const auto k = converged_factors(o, &rows);
  CHECK(rows <= 3);  // similarity: the first step (factors exactly 1.2) lands within 5 % (measured 4.5 %)
  CHECK(k[0] == Approx(1.2).epsilon(0.06));
  CHECK(k[1] == Approx(1.2).epsilon(0.06));
  std::ifstream res(o.output_dir + "/calibrated.txt");
  std::stringstream r;
  r << res.rdbuf();
  CHECK_THAT(r.str(), Catch::Contains("concrete.mortar.E_c=") && !Catch::Contains("interfaces."));
}
