// A sphere sliding on a frictional wall under gravity (docs/model.md section 2, walls). Classical result:
// friction decelerates the centre and spins the sphere up until it rolls, at v = 5/7 v0, after
// t = 2 v0 / (7 mu g); the energy lost, 2/7 of 1/2 m v0^2, is what the ledger books as friction.
#include <catch2/catch.hpp>
#include <cmath>

#include "support.hpp"

using namespace kolsky;

TEMPLATE_TEST_CASE_SIG("sliding on a wall: shear force on the Coulomb limit, friction ledger = energy lost",
                       "[friction][energy]", ((int D), D), 2, 3) {
  using Vec = typename Dim<D>::Vec;
  Simulation<D> sim;
  test::single_material(sim, 2500.0, test::interface(1e9, 0.2, 0.0, 0.0, 0.0));
  const double r = 1e-3, v0 = 0.05, g = 9.81, mu_deg = 20.0;
  const double m = 2500.0 * 4.0 / 3.0 * M_PI * r * r * r;
  const double kn = 1e9 * 2 * r;
  const double u_eq = m * g / kn;  // rests at its equilibrium overlap: no normal oscillation
  Vec x = Vec::Zero();
  x[1] = r - u_eq;
  test::add_sphere(sim, x, r, Vec(Vec::Unit(0) * v0));
  Wall<D> floor;
  floor.name = "floor";
  floor.normal = Vec::Unit(1);
  floor.E_c_Pa = 1e9;
  floor.nu_c = 0.2;
  floor.tan_mu = std::tan(mu_deg * M_PI / 180);
  sim.walls.push_back(floor);
  sim.gravity_m_s2 = Vec(-g * Vec::Unit(1));
  sim.time_step.safety_factor = 0.1;
  sim.sample_every = 1;
  sim.initialise();
  const double mu = std::tan(mu_deg * M_PI / 180);
  const double t_slide = 2 * v0 / (7 * mu * g);
  int sliding_samples = 0;
  while (sim.time_s < 0.8 * t_slide) {
    sim.advance();
    const auto& w = sim.walls[0];
    const double fn = w.force_on_particles_N[1];
    const double fs = std::abs(w.force_on_particles_N[0]);
    // While sliding, |F_s| = F_n tan(mu) (eq. 5). 1e-9: round-off of the scaling to the cone.
    if (sim.time_s > 0.1 * t_slide) {
      CHECK(fs == Approx(mu * fn).epsilon(1e-9));
      ++sliding_samples;
    }
  }
  REQUIRE(sliding_samples > 100);
  while (sim.time_s < 3 * t_slide) sim.advance();
  // Rolling without slip: v = 5/7 v0. 1e-3: the normal spring's small oscillation about u_eq.
  CHECK(sim.particles.velocity[0][0] == Approx(5.0 / 7.0 * v0).epsilon(1e-3));
  const double lost = 0.5 * m * v0 * v0 - sim.ledger.kinetic_J;  // height and normal spring unchanged
  CHECK(lost == Approx(2.0 / 7.0 * 0.5 * m * v0 * v0).epsilon(1e-3));
  // The ledger's friction term equals the mechanical energy lost, within 1e-3: the slip work is
  // trapezoidal, exact for the leapfrog; the normal spring's small oscillation is what is left
  // (measured 5.7e-5).
  const double mech_lost = sim.ledger.input_J() - sim.ledger.stored_J();
  CHECK(sim.ledger.friction_J == Approx(mech_lost).epsilon(1e-3));
}
