// The stable time step of docs/model.md section 3, dt = min_i sqrt(m_i / k_i) with k_i the sum of the
// normal stiffnesses acting on i, against a serial loop written here: the per-particle sums must be
// the serial loop's on 1 and 2 threads (the engine sums them in parallel in an order that
// reproduces the serial one, so the time step, and with it every result, does not depend on the
// thread count), and the step must be the minimum the formula gives.
#include <omp.h>

#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>
#include <memory>
#include <vector>

#include "run/scene_run.hpp"
#include "support.hpp"

using namespace kolsky;

TEMPLATE_TEST_CASE_SIG("the stiffness sums behind the stable step are the serial loop's on any thread count",
                       "[stability][threads]", ((int D), D), 2, 3) {
  // Several force blocks (over 2,048 spheres, so the sums run in parallel) and contacts beside the
  // bonds: the seed's strengths at 1000 1/s, 400 steps.
  const auto path = test::write_scene(test::platen_scene(D, D == 2 ? 20.0 : 5.0, "", 24, 48, 1000.0, 0.01), "time-step");
  auto run = std::make_unique<SceneRun<D>>(parse_scene(path));
  auto& sim = run->sim;
  const std::size_t n = sim.particles.size();
  REQUIRE(n > 2048);
  for (int k = 0; k < 400; ++k) sim.advance();
  REQUIRE(sim.rebuilds >= 2);

  // The serial loop: every bonded or touching pair adds K_n = E_c 2 R_i R_j / (R_i + R_j) (eq. 1)
  // and K_s = nu_c K_n to both of its spheres, rows in ascending i.
  const auto& x = sim.particles.position;
  const auto& r = sim.particles.radius;
  const auto& P = sim.pairs;
  std::vector<double> kn(n, 0.0), ks(n, 0.0);
  std::size_t touching = 0, bonded = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (auto p = P.row_start[i]; p < P.row_start[i + 1]; ++p) {
      const std::size_t j = P.j[p];
      const bool bond = P.bond[p] >= 0;
      if (!bond && (x[j] - x[i]).squaredNorm() >= (r[i] + r[j]) * (r[i] + r[j])) continue;
      (bond ? bonded : touching) += 1;
      const auto& ip = sim.interfaces[P.interface_type[p]];
      const double k = ip.E_c_Pa * 2.0 * r[i] * r[j] / (r[i] + r[j]);
      kn[i] += k;
      kn[j] += k;
      ks[i] += ip.nu_c * k;
      ks[j] += ip.nu_c * k;
    }
  INFO(bonded << " bonds and " << touching << " touching contacts");
  REQUIRE(touching > 50);

  const int threads_before = omp_get_max_threads();
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    std::vector<double> kn_sim, ks_sim;
    sim.pair_stiffness_sums(kn_sim, ks_sim);
    // K_n sums to the bit: each term is a quotient, so only the order of the sum can change them.
    // K_s terms are products that the compiler may fuse into the sum (FMA) in one loop and not in
    // the other: 4 ulp per particle, for the same order (the sums have a handful of terms).
    std::size_t kn_differ = 0, ks_differ = 0;
    for (std::size_t i = 0; i < n; ++i) {
      kn_differ += kn_sim[i] != kn[i];
      ks_differ += std::abs(ks_sim[i] - ks[i]) > 4 * DBL_EPSILON * ks[i];
    }
    INFO(threads << " thread(s)");
    CHECK(kn_differ == 0);
    CHECK(ks_differ == 0);

    // The step itself: the formula with the walls' K_n = E_wall 2 R and K_s = nu_wall K_n, a floor of
    // one contact of the stiffest interface (E_max R) and the rotational limit sqrt(0.4 m / K_s).
    double e_max = sim.interfaces.max_modulus_Pa();
    for (const auto& w : sim.walls) e_max = std::max(e_max, w.E_c_Pa);
    double dt = INFINITY;
    for (std::size_t i = 0; i < n; ++i) {
      double kn_i = kn[i], ks_i = ks[i];
      for (const auto& w : sim.walls)
        if ((x[i] - w.point).dot(w.normal) < r[i]) {
          kn_i += w.E_c_Pa * 2.0 * r[i];
          ks_i += w.nu_c * w.E_c_Pa * 2.0 * r[i];
        }
      kn_i = std::max(kn_i, e_max * r[i]);
      const double m = sim.particles.mass[i];
      dt = std::min({dt, std::sqrt(m / kn_i), ks_i > 0.0 ? std::sqrt(0.4 * m / ks_i) : INFINITY});
    }
    CHECK(std::abs(sim.critical_dt() - dt) <= 4 * DBL_EPSILON * dt);  // the K_s sums' ulps, as above
  }
  omp_set_num_threads(threads_before);
}
