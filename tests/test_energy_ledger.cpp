// The energy ledger of docs/model.md section 7 on bonded specimens under platen compression: with bonds
// that cannot break the system is linear elastic up to geometry changes and contacts forming, so
// the work of the platens must reappear as kinetic + elastic (+ damping) energy. The force stage's
// sums of what the pairs store agree with the sample's own pass.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <memory>

#include "run/scene_run.hpp"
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
  // 1e-4: the ledger is exact for linear springs; what remains is the geometry (normals turning,
  // contacts forming). Measured 2.4e-7 (2D) and 2.8e-6 (3D) of the work.
  CHECK(std::abs(L.residual_J()) < 1e-4 * L.work_walls_J);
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

TEMPLATE_TEST_CASE_SIG("a damped sphere falling freely: every sample books the damping of every step up to it",
                       "[energy]", ((int D), D), 2, 3) {
  // Gravity g on a free sphere, Cundall damping alpha (eq. 7): the force is m g (1 - alpha) and the
  // damping force alpha m g opposes the motion, so leapfrog gives v(k+1/2) = (k + 1) dt g (1 - alpha)
  // from rest, and step k dissipates alpha m g dt times the mean of v(k-1/2) and v(k+1/2). Through
  // step n that sums to alpha (1 - alpha) m g^2 dt^2 (n + 1)^2 / 2. The ledger sample of step n
  // (which the series records) must hold all of it, whether or not the damping pass has run yet.
  using Vec = typename Dim<D>::Vec;
  Simulation<D> sim;
  test::single_material(sim, 2500.0, test::interface(1e9, 0.2, 0.0, 0.0, 0.0));
  const double r = 1e-3, g = 9.81, alpha = 0.1;
  test::add_sphere(sim, Vec(Vec::Zero()), r, Vec(Vec::Zero()));
  sim.gravity_m_s2 = Vec(-g * Vec::Unit(1));
  sim.damping_alpha = alpha;
  sim.sample_every = 7;  // steps between samples are booked by the damping pass alone
  sim.initialise();
  const double m = sim.particles.mass[0], dt = sim.dt_s;
  int samples = 0;
  sim.pipeline.add({"test_probe", "damping at the sample", Hook::sample, [&](std::int64_t step) {
                      const double n1 = static_cast<double>(step + 1);
                      const double expected = alpha * (1.0 - alpha) * m * g * g * dt * dt * n1 * n1 / 2.0;
                      INFO("step " << step);
                      // 1e-12: round-off of a few hundred sums (one step's share is 1/(2n) of it).
                      CHECK(sim.ledger.damping_J == Approx(expected).epsilon(1e-12));
                      ++samples;
                    },
                    sim.sample_every});
  for (int k = 0; k < 300; ++k) sim.advance();
  CHECK(samples == 43);
  // After the last step (299) the books hold all 300 steps, booked once each.
  CHECK(sim.ledger.damping_J == Approx(alpha * (1.0 - alpha) * m * g * g * dt * dt * 300.0 * 300.0 / 2.0).epsilon(1e-12));
  CHECK(sim.particles.velocity[0][1] == Approx(-300.0 * dt * g * (1.0 - alpha)).epsilon(1e-12));
}

TEMPLATE_TEST_CASE_SIG("the force stage sums what the pairs store as the sample's own pass does", "[energy]", ((int D), D), 2,
                       3) {
  // The seed's strengths at 1000 1/s: bonds break, contacts form and slide, so every kind of pair
  // (intact bond, broken bond's contact, plain contact, pair out of reach; in 3D the lanes and the
  // scalar law) is in the sums. With the ledger sampling every step, a stage after it recomputes the
  // sums by a pass over the list at the same state. They differ only in the order of the additions:
  // a sum of N positive terms moves by at most N eps relative (N about 10^4 pairs here: 2e-12).
  const auto path = test::write_scene(test::platen_scene(D, D == 2 ? 6.0 : 2.6, "", 24, 48, 1000.0, 0.01), "stored");
  auto run = std::make_unique<SceneRun<D>>(parse_scene(path));
  auto& sim = run->sim;
  sim.pipeline.find("energy_ledger")->every = 1;
  std::int64_t compared = 0;
  double worst = 0.0;
  sim.pipeline.add({"compare", "test", Hook::sample, [&](std::int64_t step) {
                      if (!sim.pipeline.runs_at("energy_ledger", step)) return;
                      const PairEnergySum* summed = sim.pair_energy_summed(step);
                      REQUIRE(summed);
                      const PairEnergySum pass = sim.pair_energy_by_pass();
                      worst = std::max({worst, std::abs(summed->normal_J - pass.normal_J) / pass.normal_J,
                                        std::abs(summed->shear_J - pass.shear_J) / std::max(pass.shear_J, 1e-300),
                                        std::abs(summed->max_overlap - pass.max_overlap) / pass.max_overlap});
                      ++compared;
                    }});
  std::int64_t broken = 0;
  for (int k = 0; k < 3000; ++k) sim.advance();
  for (auto b : sim.broken) broken += b;
  INFO("steps compared " << compared << ", bonds broken " << broken << ", worst relative difference " << worst);
  CHECK(compared == 3000);
  CHECK(broken > 10);
  CHECK(worst < 2e-12);
  // Off the sampled steps the force stage sums nothing: the sample falls back on the pass.
  sim.pipeline.find("energy_ledger")->every = 7;
  REQUIRE(sim.step % 7 != 0);
  sim.advance();
  CHECK(sim.pair_energy_summed(sim.step - 1) == nullptr);
}
