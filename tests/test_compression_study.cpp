// The compression study's qualitative findings (Nitka & Tejchman) on the small
// 2D concrete (cases/compression/small-2d.toml, about 3,000 spheres): f_c rises with the strain rate
// from 1 to 1000 1/s; at <= 10 1/s the broken fractions rank ITZ > mortar > aggregate; more bonds
// break at 1000 1/s than at 1 1/s; stiffer aggregates break less. Rigid aggregates: the paper finds
// them 20-30 % weaker; this model finds them stronger (README, "Concrete specimens"), so that is not
// asserted here; what a rigid inclusion must do in any model is (no aggregate cracks, a stiffer
// specimen).
#include <catch2/catch.hpp>
#include <map>

#include "run/scene_run.hpp"
#include "support.hpp"
#include "stress_strain.hpp"

using namespace kolsky;

namespace {

struct StudyRun {
  double f_c = 0.0, E = 0.0;
  std::map<std::string, double> broken_percent;  // per interface, tensile + shear
  double broken_percent_all = 0.0;
};

StudyRun run_small(const std::vector<std::string>& overrides) {
  const auto parsed = parse_scene(std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml", overrides);
  SceneRun<2> run(parsed);
  run.runner.progress = false;
  const auto res = run.runner.run();
  INFO(res.status);
  REQUIRE_FALSE(res.aborted());
  StudyRun s;
  const auto& pl = test::platen_of(run);
  REQUIRE(pl.arrival_time_s());
  s.f_c = pl.peak().stress_Pa;
  const auto m = stress_strain_metrics(pl.curve_strain(), pl.curve_stress_Pa(), 0.1, 0.4, pl.curve_arrival_index());
  s.E = m.E_Pa.value_or(0.0);
  const auto& t = run.sim.interfaces.interfaces();
  std::vector<double> initial(t.size(), 0.0);
  for (auto k : run.sim.bonds.interface_type) initial[k] += 1.0;
  double all = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double b = static_cast<double>(run.sim.broken[2 * k] + run.sim.broken[2 * k + 1]);
    all += b;
    if (initial[k] > 0.0) s.broken_percent[t[k].name] = 100.0 * b / initial[k];
  }
  s.broken_percent_all = 100.0 * all / static_cast<double>(run.sim.bonds.size());
  return s;
}

std::vector<std::string> at(const std::string& rate, std::vector<std::string> more = {}) {
  more.push_back("platen.strain_rate=\"" + rate + " 1/s\"");
  // At 1000 1/s the load needs a strain of about 0.025 to cross the specimen once: run to 0.08.
  if (rate == "1000") more.push_back("stop.strain=0.08");
  return more;
}

}  // namespace

TEST_CASE("small concrete: f_c rises with the strain rate, cracks rank ITZ > mortar > aggregate", "[study][concrete]") {
  // Measured (2x aggregate): f_c 4.99, 5.49, 13.0, 54.1 MPa at 1, 10, 100, 1000 1/s (the paper's
  // DIF from 1 to 10 1/s is 1.10: 1.05 is asked for).
  const auto r1 = run_small(at("1")), r10 = run_small(at("10")), r100 = run_small(at("100")), r1000 = run_small(at("1000"));
  INFO("f_c " << r1.f_c << ", " << r10.f_c << ", " << r100.f_c << ", " << r1000.f_c << " Pa");
  CHECK(r10.f_c > 1.05 * r1.f_c);
  CHECK(r100.f_c > 1.5 * r10.f_c);
  CHECK(r1000.f_c > 2.0 * r100.f_c);
  for (const auto* r : {&r1, &r10}) {
    INFO("broken % itz " << r->broken_percent.at("itz") << ", mortar " << r->broken_percent.at("mortar") << ", aggregate "
                         << r->broken_percent.at("aggregate"));
    CHECK(r->broken_percent.at("itz") > r->broken_percent.at("mortar"));
    CHECK(r->broken_percent.at("mortar") > r->broken_percent.at("aggregate"));
  }
  // Measured 7.6 % of all bonds at 1 1/s, 96.7 % at 1000 1/s (pulverised, as the paper's Fig. 13).
  INFO("broken % of all bonds " << r1.broken_percent_all << " at 1 1/s, " << r1000.broken_percent_all << " at 1000 1/s");
  CHECK(r1000.broken_percent_all > 3.0 * r1.broken_percent_all);
}

TEST_CASE("small concrete: stiffer aggregates break less, rigid ones never, and stiffen the specimen", "[study][concrete]") {
  // At 10 1/s, measured: aggregate bonds broken 1.8 % (2x), 0.047 % (5x), 0 (10x).
  const auto a2 = run_small(at("10")), a5 = run_small(at("10", {"concrete.aggregate_factor=5"}));
  const auto a10 = run_small(at("10", {"concrete.aggregate_factor=10"}));
  const auto rigid = run_small(at("10", {"concrete.aggregates=rigid"}));
  INFO("aggregate broken % " << a2.broken_percent.at("aggregate") << ", " << a5.broken_percent.at("aggregate") << ", "
                             << a10.broken_percent.at("aggregate"));
  CHECK(a2.broken_percent.at("aggregate") > 2.0 * a5.broken_percent.at("aggregate"));
  CHECK(a5.broken_percent.at("aggregate") >= a10.broken_percent.at("aggregate"));
  // Rigid aggregates have no bonds inside them to break, and an infinitely stiff inclusion raises
  // the specimen's modulus above the 2x one's (measured E 2.84 -> 3.91 GPa at 10 1/s).
  CHECK(rigid.broken_percent.count("aggregate") == 0);
  INFO("E " << a2.E << " (2x), " << rigid.E << " (rigid) Pa");
  CHECK(rigid.E > 1.2 * a2.E);
}
