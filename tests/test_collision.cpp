// Two spheres in normal contact with alpha_d = 0 (MODEL.md sections 2-3): a linear spring, so the
// contact lasts half a period, pi sqrt(m_eff / K_n), and the leapfrog ledger conserves energy.
#include <catch2/catch.hpp>
#include <cmath>

#include "support.hpp"

using namespace kolsky;

namespace {

template <int D>
void two_spheres(Simulation<D>& sim, double r, double v, double strength_Pa = 0.0) {
  using Vec = typename Dim<D>::Vec;
  test::single_material(sim, 2500.0, test::interface(1e9, 0.0, 0.0, strength_Pa, strength_Pa));
  test::add_sphere(sim, Vec::Zero(), r, Vec(Vec::Unit(0) * v));
  test::add_sphere(sim, Vec(Vec::Unit(0) * (2 * r + 1e-5)), r, Vec(-Vec::Unit(0) * v));
  sim.sample_every = 1;
}

// Runs `steps` steps and returns the largest relative change of the stored (kinetic + elastic)
// energy; `each` sees the simulation after every step.
template <int D, class Each>
double worst_energy_drift(Simulation<D>& sim, int steps, Each&& each) {
  double e0 = -1, worst = 0;
  for (int k = 0; k < steps; ++k) {
    sim.advance();
    const double e = sim.ledger.stored_J();
    if (e0 < 0) e0 = e;
    worst = std::max(worst, std::abs(e - e0) / e0);
    each(sim);
  }
  return worst;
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
  // and ends between steps, which costs the explicit scheme an energy error that depends on where
  // the steps fall; measured 0.12 % in speed at omega dt = 0.28. Tolerance 0.5 %, the bound
  // for the contact duration.
  CHECK(std::abs(sim.particles.velocity[0][0]) == Approx(v).epsilon(5e-3));
}

TEMPLATE_TEST_CASE_SIG("two bonded spheres in normal contact conserve energy to 1e-6 over 1e5 steps at safety factor 0.2",
                       "[collision][energy]", ((int D), D), 2, 3) {
  // A bond keeps the pair in contact, in tension and compression alike: a linear spring, for which
  // the leapfrog product energy 1/2 m v(n-1/2).v(n+1/2) + 1/2 K_n (U - U_0)^2 is an exact invariant.
  Simulation<D> sim;
  const double r = 1e-3, v = 0.1;
  two_spheres(sim, r, v, 1e15);  // a bond that cannot break
  const double u0 = 2 * r - (sim.particles.position[1] - sim.particles.position[0]).norm();
  sim.bonds.add(0, 1, 0, u0);
  sim.time_step.safety_factor = 0.2;
  sim.initialise();
  double u_min = 1, u_max = -1;
  const double worst = worst_energy_drift(sim, 100000, [&](const Simulation<D>& s) {
    const double u = 2 * r - (s.particles.position[1] - s.particles.position[0]).norm();
    u_min = std::min(u_min, u);
    u_max = std::max(u_max, u);
  });
  INFO("largest relative energy change " << worst);
  CHECK(worst < 1e-6);  // the bound
  // It did oscillate through compression and tension of the bond.
  CHECK(u_max > u0);
  CHECK(u_min < u0);
}

namespace {

// Two spheres bouncing between two frictionless walls over a fixed simulated time; returns the
// largest relative change of the energy measured while nothing touches (what the collisions leave
// behind), and the number of sphere-sphere collisions.
template <int D>
std::pair<double, int> bounce_between_walls(double safety_factor, double duration_s) {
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
  sim.time_step.safety_factor = safety_factor;
  sim.initialise();
  int collisions = 0;
  bool touching = false;
  double e0 = -1, worst = 0;
  const int steps = static_cast<int>(duration_s / sim.dt_s);
  worst_energy_drift(sim, steps, [&](const Simulation<D>& s) {
    const auto& x = s.particles.position;
    const bool now = 2 * r > (x[1] - x[0]).norm();
    collisions += now && !touching;
    touching = now;
    bool free = !now;
    for (const auto& w : s.walls)
      for (int i = 0; i < 2; ++i) free = free && (x[i] - w.point).dot(w.normal) > r;
    if (free) {
      if (e0 < 0) e0 = s.ledger.stored_J();
      worst = std::max(worst, std::abs(s.ledger.stored_J() - e0) / e0);
    }
  });
  REQUIRE(sim.ledger.work_walls_J == 0.0);  // fixed walls do no work
  return {worst, collisions};
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("repeated collisions: the energy error contacts leave behind vanishes with the step",
                       "[collision][energy]", ((int D), D), 2, 3) {
  // A contact that opens or closes between steps costs the explicit scheme an energy error that
  // depends on where the steps fall, and over many collisions these errors wander. Measured over
  // the same ~200 sphere-sphere (and ~400 sphere-wall) collisions: drift 54 % at safety factor 0.4,
  // 13 % at 0.2, 2.4 % at 0.1, 1.3 % at 0.05, 0.08 % at 0.025 - about (omega dt)^2 on average, but
  // with random phases. Two halvings of the step must cut it at least 4x (16x expected for dt^2;
  // measured 10x), and at 0.05 it must be below 5 %.
  const double duration = 0.065;  // s
  const auto [coarse, n_coarse] = bounce_between_walls<D>(0.2, duration);
  const auto [fine, n_fine] = bounce_between_walls<D>(0.05, duration);
  INFO("drift " << coarse << " at safety factor 0.2, " << fine << " at 0.05, " << n_coarse << " collisions");
  REQUIRE(n_coarse > 150);
  // The same motion, resolved better: the count follows the mean speed, which the coarse run's energy
  // drift changes by up to about drift/2 (13 % drift: 224 against 208 collisions measured), plus a
  // few collisions of phase.
  CHECK(std::abs(n_fine - n_coarse) <= n_coarse * coarse / 2 + 5);
  CHECK(fine < coarse / 4);
  CHECK(fine < 0.05);
}
