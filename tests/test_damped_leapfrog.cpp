// The integration pass runs Cundall damping (eq. 7) and the leapfrog a SIMD register of degrees of
// freedom at a time (damped_leapfrog.hpp), with the per-particle factors spread over the lanes. It
// must be the scalar loop to the bit — positions, velocities, the forces and torques it leaves at
// zero, the damping energy and the largest displacement — in 2D and 3D, with and without damping
// and rotation, for a particle count that is not a multiple of the lane width. The scalar loop
// itself is checked against closed forms by the ledger tests (test_energy_ledger.cpp).
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "engine/damped_leapfrog.hpp"

using namespace kolsky;

namespace {

struct State {
  std::vector<double> x, v, f, w, t, im, iI, ref;
  LeapfrogArrays arrays() {
    return {x.data(), v.data(), f.data(), w.data(), t.data(), im.data(), iI.data(), ref.data()};
  }
};

State random_state(int D, int R, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.5, 2.0);
  State s;
  auto fill = [&](std::vector<double>& a, std::size_t size, double scale) {
    a.resize(size);
    for (auto& z : a) z = scale * u(rng);
  };
  fill(s.x, D * n, 1e-2);
  fill(s.v, D * n, 1e-1);
  fill(s.f, D * n, 1e-3);
  fill(s.w, R * n, 1e2);
  fill(s.t, R * n, 1e-7);
  s.im.resize(n);
  s.iI.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.im[i] = 1e5 * pos(rng);
    s.iI[i] = 1e12 * pos(rng);
  }
  s.ref = s.x;
  for (auto& z : s.ref) z += 1e-5 * u(rng);
  // Some degrees of freedom at rest with no force: v_now = 0, the branch without a damping force.
  for (std::size_t k = 0; k < s.v.size(); k += 7) s.v[k] = s.f[k] = 0.0;
  for (std::size_t k = 0; k < s.w.size(); k += 5) s.w[k] = s.t[k] = 0.0;
  return s;
}

template <int D, int R, bool Damped, bool Rotation>
void compare(std::size_t n) {
  const double dt = 3e-8, alpha = 0.05;
  State lanes = random_state(D, R, n, 17 + n), scalar = lanes;
  const LeapfrogSums a = damped_leapfrog<D, R, Damped, Rotation>(0, n, lanes.arrays(), dt, alpha);
  const LeapfrogSums b = damped_leapfrog_scalar<D, R, Damped, Rotation>(0, n, scalar.arrays(), dt, alpha);
  INFO("D " << D << ", damped " << Damped << ", rotation " << Rotation << ", " << n << " particles");
  // Exact equality: the lanes do the scalar loop's operations in its order.
  CHECK(a.damping_J == b.damping_J);
  CHECK(a.max_d2 == b.max_d2);
  CHECK(lanes.x == scalar.x);
  CHECK(lanes.v == scalar.v);
  CHECK(lanes.w == scalar.w);
  CHECK(lanes.f == std::vector<double>(D * n, 0.0));
  if (Rotation) CHECK(lanes.t == std::vector<double>(R * n, 0.0));
  else CHECK(lanes.t == scalar.t);  // untouched without rotation
  // And the step did something: positions moved, damping dissipated.
  CHECK(lanes.x != random_state(D, R, n, 17 + n).x);
  if (Damped) CHECK(a.damping_J > 0.0);
  CHECK(a.max_d2 > 0.0);
}

}  // namespace

TEST_CASE("the damped leapfrog on SIMD lanes is the scalar loop to the bit", "[integrate]") {
  for (std::size_t n : {1u, 3u, 64u, 1003u}) {
    compare<2, 1, true, true>(n);
    compare<2, 1, false, true>(n);
    compare<2, 1, true, false>(n);
    compare<2, 1, false, false>(n);
    compare<3, 3, true, true>(n);
    compare<3, 3, false, true>(n);
    compare<3, 3, true, false>(n);
    compare<3, 3, false, false>(n);
  }
}
