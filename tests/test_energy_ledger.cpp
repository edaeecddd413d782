// The energy ledger of MODEL.md section 7 on bonded specimens under platen compression: with bonds
// that cannot break the system is linear elastic up to geometry changes and contacts forming, so
// the work of the platens must reappear as kinetic + elastic (+ damping) energy.
#include <catch2/catch.hpp>
#include <cmath>

#include "scene_run.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

template <int D>
EnergyLedger run_elastic(double side_mm, const std::string& extra) {
  // T, C = 1e6 MPa: bonds that cannot break; the specimen stays elastic.
  const auto path = test::write_scene(test::platen_scene(D, side_mm, extra, 1e6, 1e6, 10.0, 5e-4), "ledger");
  const auto parsed = parse_scene(path);
  SceneRun<D> run(parsed);
  run.runner.progress = false;
  INFO(run.header());
  REQUIRE(run.specimen.particles > 800);
  REQUIRE(run.specimen.particles < 1300);
  const auto res = run.runner.run();
  REQUIRE_FALSE(res.aborted());
  return run.sim.ledger;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("an elastic bonded specimen closes the energy balance to 1e-4 of the work (alpha_d = 0)",
                       "[energy]", ((int D), D), 2, 3) {
  const auto L = run_elastic<D>(D == 2 ? 11.0 : 3.8, "");
  REQUIRE(L.work_walls_J > 0.0);
  INFO("work " << L.work_walls_J << " J, kinetic " << L.kinetic_J << " J, elastic " << L.elastic_normal_J + L.elastic_shear_J
               << " J, residual " << L.residual_J() << " J");
  CHECK(L.damping_J == 0.0);
  CHECK(L.bond_release_J == 0.0);
  CHECK(std::abs(L.residual_J()) < 1e-4 * L.work_walls_J);  // the bound
}

TEMPLATE_TEST_CASE_SIG("the damping term closes the energy balance when alpha_d > 0", "[energy]", ((int D), D), 2, 3) {
  const auto L = run_elastic<D>(D == 2 ? 11.0 : 3.8, "[damping]\nalpha = 0.05\n");
  INFO("work " << L.work_walls_J << " J, damping " << L.damping_J << " J, residual " << L.residual_J() << " J");
  // Damping takes a visible share of the work, and the ledger still closes.
  CHECK(L.damping_J > 1e-3 * L.work_walls_J);
  CHECK(std::abs(L.residual_J()) < 1e-4 * L.work_walls_J);
  // Without the damping term the books would be off by far more than the tolerance.
  CHECK(std::abs(L.residual_J() + L.damping_J) > 10 * std::abs(L.residual_J()));
}
