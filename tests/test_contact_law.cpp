// The contact law of docs/model.md section 2, checked one pair at a time against its own definition:
// failure thresholds of eq. 4 and 6, and objectivity of the shear force under rigid rotation.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/contact_law.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

template <int D>
struct Pair {
  using Vec = typename Dim<D>::Vec;
  using Ang = typename Dim<D>::Ang;
  Vec xa = Vec::Zero(), xb = Vec::Zero(), va = Vec::Zero(), vb = Vec::Zero();
  Ang wa = Dim<D>::zero_ang(), wb = Dim<D>::zero_ang();
  double ra = 1e-3, rb = 0.8e-3;
  bool bonded = true;
  double u0 = 0.0;
  typename Dim<D>::Shear fs = Dim<D>::zero_shear();
  PairForce<D> out{};
  Vec shear_vector() const { return Dim<D>::shear_vector(fs, (xb - xa).normalized()); }
  PairEvents step(const InterfaceParams& p, double dt) {
    PairEvents ev;
    PairKinematics<D> k{xa, xb, va, vb, wa, wb, ra, rb};
    if (!contact_law<D, true, true>(k, p, bonded, u0, fs, dt, out, ev)) out.on_b.setZero();
    return ev;
  }
  // Normal force on B along the normal, positive in compression.
  double fn() const { return out.on_b.dot((xb - xa).normalized()); }
  double fs_norm() const {
    const Vec n = (xb - xa).normalized();
    return (out.on_b - out.on_b.dot(n) * n).norm();
  }
};

const InterfaceParams mortar = test::interface(11.2e9, 0.2, 18.0, 48e6, 24e6);

}  // namespace

TEMPLATE_TEST_CASE_SIG("a bond breaks in tension when F_n crosses -T R^2, then never carries tension", "[contact]",
                       ((int D), D), 2, 3) {
  Pair<D> p;
  const double r_min = std::min(p.ra, p.rb);
  const double d0 = p.ra + p.rb - 1e-6;  // bonded with a small initial overlap
  p.xb[0] = d0;
  p.u0 = p.ra + p.rb - d0;
  const double kn = mortar.E_c_Pa * 2 * p.ra * p.rb / (p.ra + p.rb);
  const double dx = 2e-9;  // separation increment per step
  const double limit = mortar.T_Pa * r_min * r_min;
  double last_intact = 0.0;
  int steps = 0;
  while (p.bonded && steps < 100000) {
    p.xb[0] += dx;
    const auto ev = p.step(mortar, 1e-8);
    if (p.bonded) last_intact = p.fn();
    else REQUIRE(ev.broke == FailureMode::tensile);
    ++steps;
  }
  REQUIRE_FALSE(p.bonded);
  // It broke within one step's force increment of the strength: last intact force above -T R^2,
  // and one more increment would have crossed it.
  CHECK(last_intact >= -limit);
  CHECK(last_intact - kn * dx < -limit);
  // Afterwards: no tension at any separation, compression only when overlapping.
  for (double d : {p.ra + p.rb + 1e-5, p.ra + p.rb + 1e-7, p.ra + p.rb + 1e-9}) {
    p.xb[0] = d;
    p.step(mortar, 1e-8);
    CHECK(p.fn() == 0.0);
  }
  // The contact left by the bond is stress-free at the bond's initial overlap U_0 = 1e-6: none at
  // U < U_0, K_n (U - U_0) beyond (so breaking releases energy instead of creating it).
  p.xb[0] = p.ra + p.rb - 0.5e-6;
  p.step(mortar, 1e-8);
  CHECK(p.fn() == 0.0);
  p.xb[0] = p.ra + p.rb - 1.1e-6;
  p.step(mortar, 1e-8);
  CHECK(p.fn() == Approx(kn * 1e-7).epsilon(1e-6));
  CHECK_FALSE(p.bonded);
}

TEMPLATE_TEST_CASE_SIG("a bond breaks in shear when |F_s| crosses C R^2 + F_n tan(mu)", "[contact]", ((int D), D),
                       2, 3) {
  Pair<D> p;
  const double r_min = std::min(p.ra, p.rb);
  p.xb[0] = p.ra + p.rb;
  p.u0 = 0.0;
  p.xb[0] -= 2e-7;  // held in compression: F_n = K_n 2e-7
  const double kn = mortar.E_c_Pa * 2 * p.ra * p.rb / (p.ra + p.rb);
  const double ks = mortar.nu_c * kn;
  const double dt = 1e-8, v = 0.1;  // tangential sliding speed of B
  p.vb[1] = v;
  double last_intact = 0.0, fn_at_break = 0.0;
  int steps = 0;
  while (p.bonded && steps < 100000) {
    p.step(mortar, dt);
    if (p.bonded) {
      last_intact = p.fs_norm();
      fn_at_break = p.fn();
    }
    ++steps;
  }
  REQUIRE_FALSE(p.bonded);
  const double strength = mortar.C_Pa * r_min * r_min + fn_at_break * mortar.tan_mu;  // eq. 4
  CHECK(last_intact <= strength);
  CHECK(last_intact + ks * v * dt > strength);  // within one step's increment K_s v dt
  // Continues as a frictional contact on the Coulomb cone, eq. 5.
  for (int k = 0; k < 100; ++k) {
    p.step(mortar, dt);
    CHECK(p.fs_norm() == Approx(p.fn() * mortar.tan_mu).epsilon(1e-12));
  }
}

TEMPLATE_TEST_CASE_SIG("a bonded pair rotated rigidly by 90 degrees keeps |F_s| and F_n", "[contact]", ((int D), D),
                       2, 3) {
  using Vec = typename Dim<D>::Vec;
  Pair<D> p;
  const InterfaceParams strong = test::interface(11.2e9, 0.2, 18.0, 1e15, 1e15);  // cannot break
  p.xb[0] = p.ra + p.rb - 3e-7;
  p.u0 = 1e-7;  // F_n = K_n 2e-7
  // Build up a shear force with a tangential displacement (along y, and along z in 3D).
  const double dt = 1e-8;
  p.vb[1] = 0.02;
  if constexpr (D == 3) p.vb[2] = 0.01;
  for (int k = 0; k < 50; ++k) p.step(strong, dt);
  p.vb.setZero();
  p.step(strong, dt);
  const double fn0 = p.fn(), fs0 = p.fs_norm();
  const Vec fs_start = p.shear_vector();
  REQUIRE(fs0 > 0.0);
  // Rigid rotation about z through the pair's midpoint: positions on the exact circle, velocities
  // omega x (x - c) and spins omega, so the relative velocity at the contact point is zero.
  const Vec c = 0.5 * (p.xa + p.xb);
  const Vec a0 = p.xa - c, b0 = p.xb - c;
  const int n = 20000;
  const double omega = (M_PI / 2) / (n * dt);
  for (int k = 1; k <= n; ++k) {
    const double th = omega * k * dt;
    auto rot = [&](const Vec& r) {
      Vec q = r;
      q[0] = std::cos(th) * r[0] - std::sin(th) * r[1];
      q[1] = std::sin(th) * r[0] + std::cos(th) * r[1];
      return q;
    };
    p.xa = c + rot(a0);
    p.xb = c + rot(b0);
    if constexpr (D == 2) {
      p.wa = p.wb = omega;
      p.va = Dim<2>::cross(omega, Vec(p.xa - c));
      p.vb = Dim<2>::cross(omega, Vec(p.xb - c));
    } else {
      const Vec w(0, 0, omega);
      p.wa = p.wb = w;
      p.va = w.cross(p.xa - c);
      p.vb = w.cross(p.xb - c);
    }
    p.step(strong, dt);
  }
  // 1e-9 relative: the rotation of the spring preserves its norm exactly, so only round-off may
  // accumulate over the steps; a first-order turning error would be of order (omega dt)^2 per step.
  CHECK(std::abs(p.fn() - fn0) <= 1e-9 * std::abs(fn0));
  CHECK(std::abs(p.fs_norm() - fs0) <= 1e-9 * fs0);
  // The shear force turned with the pair: its in-plane part by 90 degrees, its z part unchanged.
  Vec expect = fs_start;
  expect[0] = -fs_start[1];
  expect[1] = fs_start[0];
  // 2D: the tangent is one line, so projection is the exact rotation (round-off only). 3D: the
  // projection onto the new tangent plane is first order; its error per step is at most
  // (omega dt)^2 of |F_s|, so n (omega dt)^2 = 1.2e-4 bounds the direction after n steps.
  const double bound = D == 2 ? 1e-9 : n * std::pow(omega * dt, 2);
  CHECK((p.shear_vector() - expect).norm() <= bound * fs0);
}
