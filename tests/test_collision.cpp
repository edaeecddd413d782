// Two spheres in normal contact with alpha_d = 0 (docs/model.md sections 2-3): a linear spring, so the
// contact lasts half a period, pi sqrt(m_eff / K_n), and the leapfrog ledger conserves energy.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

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
  // 0.5 %: leapfrog's frequency error (omega dt)^2 / 24 is 0.33 % at omega dt = 0.28, and the crossings
  // interpolated between steps add O(dt^2) more.
  CHECK((t_out - t_in) == Approx(expected).epsilon(0.005));
  // Elastic rebound: both spheres leave with the speed they came with (no damping). Contact begins
  // and ends between steps, which costs the explicit scheme an energy error that depends on where
  // the steps fall; measured 0.12 % in speed at omega dt = 0.28. Tolerance 0.5 %, the phase error's
  // bound above (the same error of the scheme shows in both).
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
  // 1e-6: for a linear spring the product energy is an invariant of the leapfrog, so only round-off
  // remains (a first-order scheme would drift by ~omega dt = 0.1 here).
  CHECK(worst < 1e-6);
  // It did oscillate through compression and tension of the bond.
  CHECK(u_max > u0);
  CHECK(u_min < u0);
}

namespace {

// Two spheres bouncing between two frictionless walls over a fixed simulated time. Between two
// moments when nothing touches, the stored energy may change only by what the contacts in between
// left behind; returns those changes (relative to the first free energy), the largest drift from it,
// and the number of sphere-sphere collisions.
struct Bounces {
  std::vector<double> event_errors;
  double worst_drift = 0.0;
  int collisions = 0;
};

template <int D>
Bounces bounce_between_walls(double safety_factor, double duration_s) {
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
  Bounces out;
  bool touching = false, was_free = false;
  double e0 = -1, e_last_free = -1;
  const int steps = static_cast<int>(duration_s / sim.dt_s);
  worst_energy_drift(sim, steps, [&](const Simulation<D>& s) {
    const auto& x = s.particles.position;
    const bool now = 2 * r > (x[1] - x[0]).norm();
    out.collisions += now && !touching;
    touching = now;
    bool free = !now;
    for (const auto& w : s.walls)
      for (int i = 0; i < 2; ++i) free = free && (x[i] - w.point).dot(w.normal) > r;
    if (free) {
      const double e = s.ledger.stored_J();
      if (e0 < 0) e0 = e;
      if (!was_free && e_last_free > 0) out.event_errors.push_back((e - e_last_free) / e0);
      e_last_free = e;
      out.worst_drift = std::max(out.worst_drift, std::abs(e - e0) / e0);
    }
    was_free = free;
  });
  REQUIRE(sim.ledger.work_walls_J == 0.0);  // fixed walls do no work
  return out;
}

double rms(const std::vector<double>& x) {
  double s = 0.0;
  for (double e : x) s += e * e;
  return std::sqrt(s / static_cast<double>(x.size()));
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("repeated collisions: the energy error contacts leave behind vanishes with the step",
                       "[collision][energy]", ((int D), D), 2, 3) {
  // A contact that opens or closes between steps costs the explicit scheme an energy error that
  // depends on where the steps fall: about (omega dt)^2 of the energy per event, with a sign and size
  // set by the phase. Over the ~200 sphere-sphere (and ~400 sphere-wall) collisions of this run the
  // errors add up like a random walk, so the largest drift of one run is a single random draw (runs
  // differing only by round-off, e.g. with and without fused multiply-add, measured 13 % and 6 % at
  // safety factor 0.2). The RMS error per event is an average over hundreds of events instead, and
  // it is what must follow dt^2: a 4x smaller step must cut it at least 8x (16x expected; measured
  // 15-17x). At 0.05 the drift must stay below 5 % (measured 1.3-2.8 %).
  const double duration = 0.065;  // s
  const Bounces coarse = bounce_between_walls<D>(0.2, duration);
  const Bounces fine = bounce_between_walls<D>(0.05, duration);
  const double rms_coarse = rms(coarse.event_errors), rms_fine = rms(fine.event_errors);
  INFO("RMS energy error per event " << rms_coarse << " at safety factor 0.2 (" << coarse.event_errors.size()
                                     << " events), " << rms_fine << " at 0.05 (" << fine.event_errors.size()
                                     << "); drift " << coarse.worst_drift << " and " << fine.worst_drift << "; "
                                     << coarse.collisions << " and " << fine.collisions << " collisions");
  REQUIRE(coarse.collisions > 150);
  REQUIRE(fine.event_errors.size() > 300);
  CHECK(rms_fine < rms_coarse / 8);
  CHECK(fine.worst_drift < 0.05);
}
