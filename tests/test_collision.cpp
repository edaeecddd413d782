// Two spheres in normal contact with alpha_d = 0 (MODEL.md sections 2-3): a linear spring, so the
// contact lasts half a period, pi sqrt(m_eff / K_n), and the leapfrog ledger conserves energy.
#include <catch2/catch.hpp>
#include <cmath>

#include "support.hpp"

using namespace kolsky;

namespace {

template <int D>
void two_spheres(Simulation<D>& sim, double r, double v) {
  using Vec = typename Dim<D>::Vec;
  test::single_material(sim, 2500.0, test::interface(1e9, 0.0, 0.0, 0.0, 0.0));
  test::add_sphere(sim, Vec::Zero(), r, Vec(Vec::Unit(0) * v));
  test::add_sphere(sim, Vec(Vec::Unit(0) * (2 * r + 1e-5)), r, Vec(-Vec::Unit(0) * v));
  sim.sample_every = 1;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("two spheres in normal contact: duration pi sqrt(m_eff/K_n)", "[collision]", ((int D), D), 2,
                       3) {
  Simulation<D> sim;
  const double r = 1e-3, v = 0.1;
  two_spheres(sim, r, v);
  sim.time_step.safety_factor = 0.2;
  sim.initialise();
  const double m = sim.particles.mass[0];
  const double kn = 1e9 * 2 * r * r / (2 * r);
  const double expected = M_PI * std::sqrt(0.5 * m / kn);
  double t_in = -1, t_out = -1, u_prev = -1, t_prev = 0;
  for (int k = 0; k < 100000 && t_out < 0; ++k) {
    const double u = 2 * r - (sim.particles.position[1] - sim.particles.position[0]).norm();
    const double t = sim.time_s;
    // Linear interpolation of the overlap's zero crossings: O(dt^2) error.
    if (u_prev <= 0 && u > 0) t_in = t_prev + (t - t_prev) * (-u_prev) / (u - u_prev);
    if (t_in >= 0 && u_prev > 0 && u <= 0) t_out = t_prev + (t - t_prev) * u_prev / (u_prev - u);
    u_prev = u;
    t_prev = t;
    sim.advance();
  }
  REQUIRE(t_out > 0);
  // 0.5 %: the bound. Leapfrog's frequency error at omega dt = 0.28 is 0.33 %.
  CHECK((t_out - t_in) == Approx(expected).epsilon(0.005));
  // Elastic rebound: both spheres leave with the speed they came with (no damping). Contact begins
  // and ends between steps, which costs the explicit scheme up to (omega dt)^2 of the energy per
  // collision in the worst phase; measured 0.12 % in speed at omega dt = 0.28, bound 0.5 %.
  CHECK(std::abs(sim.particles.velocity[0][0]) == Approx(v).epsilon(5e-3));
}

TEMPLATE_TEST_CASE_SIG("two bonded spheres in normal contact conserve energy to 1e-6 over 1e5 steps at safety factor 0.2",
                       "[collision][energy]", ((int D), D), 2, 3) {
  // A bond keeps the pair in contact, in tension and compression alike: a linear spring, for which
  // the leapfrog product energy 1/2 m v(n-1/2).v(n+1/2) + 1/2 K_n (U - U_0)^2 is an exact invariant.
  using Vec = typename Dim<D>::Vec;
  Simulation<D> sim;
  const double r = 1e-3, v = 0.1;
  two_spheres(sim, r, v);
  sim.interfaces = InterfaceTable{};
  test::single_material(sim, 2500.0, test::interface(1e9, 0.0, 0.0, 1e15, 1e15));
  const double u0 = 2 * r - (sim.particles.position[1] - sim.particles.position[0]).norm();
  sim.bonds.add(0, 1, 0, u0);
  sim.time_step.safety_factor = 0.2;
  sim.initialise();
  double e0 = -1, worst = 0, u_min = 1, u_max = -1;
  for (int k = 0; k < 100000; ++k) {
    sim.advance();
    const double e = sim.ledger.stored_J();
    if (e0 < 0) e0 = e;
    worst = std::max(worst, std::abs(e - e0) / e0);
    const double u = 2 * r - (sim.particles.position[1] - sim.particles.position[0]).norm();
    u_min = std::min(u_min, u);
    u_max = std::max(u_max, u);
  }
  INFO("largest relative energy change " << worst);
  CHECK(worst < 1e-6);  // the bound
  // It did oscillate through compression and tension of the bond.
  CHECK(u_max > u0);
  CHECK(u_min < u0);
  (void)Vec::Zero();
}

TEMPLATE_TEST_CASE_SIG("repeated collisions between walls: energy drift per collision stays below (omega dt)^2",
                       "[collision][energy]", ((int D), D), 2, 3) {
  using Vec = typename Dim<D>::Vec;
  Simulation<D> sim;
  const double r = 1e-3, v = 0.1;
  two_spheres(sim, r, v);
  for (int side = 0; side < 2; ++side) {
    Wall<D> w;
    w.name = side ? "right" : "left";
    w.normal = Vec(Vec::Unit(0) * (side ? -1.0 : 1.0));
    w.point = Vec(Vec::Unit(0) * (side ? 3 * r + 2e-5 : -r - 1e-5));
    w.E_c_Pa = 1e9;
    sim.walls.push_back(w);
  }
  sim.time_step.safety_factor = 0.2;
  sim.initialise();
  const double omega_dt = std::sqrt(2 * 1e9 * r / sim.particles.mass[0]) * sim.dt_s;
  double e0 = -1, worst = 0;
  int contacts_begun = 0;
  bool touching = false;
  for (int k = 0; k < 100000; ++k) {
    sim.advance();
    const double e = sim.ledger.stored_J();
    if (e0 < 0) e0 = e;
    worst = std::max(worst, std::abs(e - e0) / e0);
    const bool now = 2 * r > (sim.particles.position[1] - sim.particles.position[0]).norm();
    contacts_begun += now && !touching;
    touching = now;
  }
  INFO("largest relative energy change " << worst << " after " << contacts_begun << " pair collisions");
  REQUIRE(contacts_begun > 50);
  // Errors of opening and closing contacts do not accumulate systematically: the drift after
  // hundreds of collisions stays within a few per-collision errors (omega dt)^2.
  CHECK(worst < 2 * omega_dt * omega_dt);
  CHECK(sim.ledger.work_walls_J == 0.0);  // fixed walls do no work
}
