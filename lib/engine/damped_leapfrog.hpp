#pragma once
// Cundall damping (docs/model.md eq. 7) and the leapfrog update of a range of particles, a SIMD register
// of degrees of freedom at a time. The particle arrays are contiguous doubles (D per position,
// velocity and force, rot_dofs per angular velocity and torque), so a register covers consecutive
// components of consecutive particles; the per-particle factors (dt/2m, dt/m, ...) are spread over
// the lanes to match. Every operation is the scalar loop's, lane by lane, so positions, velocities
// and the damping energy are the scalar loop's to the bit (the test compares both); the energy and
// the displacement of each particle are summed in scalar code in the scalar loop's order.
// Written for speed: the scalar loop was compute bound (it cost about the same per particle with
// 2,000 spheres in cache as with 200,000), not memory bound.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <experimental/simd>
#include <type_traits>

namespace kolsky {

// Degrees of freedom per register: 8 with AVX-512, 4 with AVX2, 2 with SSE.
inline constexpr int kLeapfrogLanes = static_cast<int>(std::experimental::native_simd<double>::size());

struct LeapfrogSums {
  double damping_J = 0.0;  // dissipated by damping this step
  double max_d2 = 0.0;     // largest squared displacement from the reference positions
};

// The arrays of one step, as contiguous doubles. f and t are left at zero after use.
struct LeapfrogArrays {
  double* x;
  double* v;
  double* f;
  double* w;
  double* t;
  const double* inv_mass;
  const double* inv_inertia;
  const double* reference;  // positions at the last pair-list rebuild, D per particle
};

// x as it is once stored: stops the compiler from fusing the product that made x into the sum x
// goes to (a fused multiply-add rounds once), so that scalar code sums the damping energies as the
// lanes do, which store them before summing.
[[gnu::always_inline]] inline double rounded(double x) {
#if defined(__x86_64__)
  asm("" : "+x"(x));
#else
  volatile double stored = x;
  x = stored;
#endif
  return x;
}

// One degree of freedom under Cundall damping: F_k (1 - alpha sgn(F_k v_k)), v_k the velocity at
// the current time, v_half + h F_k (h = dt / 2m or dt / 2I). Returns the energy it dissipates this
// step: the damping force times the mean of v(n-1/2) and v(n+1/2), which closes the ledger exactly
// for the leapfrog scheme. -alpha F sgn(F v) = -alpha |F| sgn(v): copysign and a mask, no integer
// compare or conversion. Scalar or simd.
template <class T>
[[gnu::always_inline]] inline T cundall_damp(T& f, const T& v_half, const T& h, double alpha, double dt) {
  namespace stdx = std::experimental;
  const T v_now = v_half + h * f;
  T df;
  if constexpr (std::is_same_v<T, double>) {
    df = v_now != 0.0 ? -std::copysign(alpha * std::abs(f), v_now) : 0.0;
  } else {
    df = -stdx::copysign(alpha * stdx::abs(f), v_now);
    stdx::where(v_now == 0.0, df) = 0.0;
  }
  f += df;
  if constexpr (std::is_same_v<T, double>) return rounded(-df * (v_half + h * f) * dt);
  else return -df * (v_half + h * f) * dt;
}

// The scalar loop over particles [b, e): the reference for the lanes, and their tail.
template <int D, int R, bool Damped, bool Rotation>
LeapfrogSums damped_leapfrog_scalar(std::size_t b, std::size_t e, const LeapfrogArrays& a, double dt,
                                    double alpha, LeapfrogSums sums = {}) {
  double* __restrict x = a.x;
  double* __restrict v = a.v;
  double* __restrict f = a.f;
  double* __restrict w = a.w;
  double* __restrict t = a.t;
  const double* __restrict im = a.inv_mass;
  const double* __restrict iI = a.inv_inertia;
  const double* __restrict ref = a.reference;
  for (std::size_t i = b; i < e; ++i) {
    if constexpr (Damped) {
      const double h = 0.5 * dt * im[i];
      double particle = 0.0;  // per-particle partial sum: shorter dependency chain
      for (int k = 0; k < D; ++k) particle += cundall_damp(f[D * i + k], v[D * i + k], h, alpha, dt);
      if constexpr (Rotation) {
        const double hr = 0.5 * dt * iI[i];
        for (int k = 0; k < R; ++k) particle += cundall_damp(t[R * i + k], w[R * i + k], hr, alpha, dt);
      }
      sums.damping_J += particle;
    }
    const double s = dt * im[i];
    double d2 = 0.0;
    for (int k = 0; k < D; ++k) {
      v[D * i + k] += s * f[D * i + k];
      x[D * i + k] += dt * v[D * i + k];
      f[D * i + k] = 0.0;
      const double d = x[D * i + k] - ref[D * i + k];
      d2 += d * d;
    }
    sums.max_d2 = std::max(sums.max_d2, d2);
    if constexpr (Rotation) {
      const double sr = dt * iI[i];
      for (int k = 0; k < R; ++k) {
        w[R * i + k] += sr * t[R * i + k];
        t[R * i + k] = 0.0;  // without rotation torques stay zero: nothing makes one
      }
    }
  }
  return sums;
}

// Particles [b, e) a register of degrees of freedom at a time; the last e - b mod L through the
// scalar loop.
template <int D, int R, bool Damped, bool Rotation>
LeapfrogSums damped_leapfrog(std::size_t b, std::size_t e, const LeapfrogArrays& a, double dt, double alpha) {
  namespace stdx = std::experimental;
  using V = stdx::native_simd<double>;
  constexpr int L = static_cast<int>(V::size());  // particles per group: D registers of positions
  constexpr auto unaligned = stdx::element_aligned;
  double* __restrict x = a.x;
  double* __restrict v = a.v;
  double* __restrict f = a.f;
  double* __restrict w = a.w;
  double* __restrict t = a.t;
  const double* __restrict im = a.inv_mass;
  const double* __restrict iI = a.inv_inertia;
  const double* __restrict ref = a.reference;
  LeapfrogSums sums;
  std::size_t i0 = b;
  for (; i0 + L <= e; i0 += L) {
    // Per-lane energies and displacements, summed per particle below in the scalar loop's order.
    alignas(64) double energy[(D + R) * L];
    alignas(64) double disp[D * L];
    for (int q = 0; q < D; ++q) {
      const std::size_t o = D * i0 + q * L;
      // Lane l of register q holds component (q L + l) % D of particle i0 + (q L + l) / D.
      const V inv_m([&](auto l) { return im[i0 + (q * L + l) / D]; });
      V ff(&f[o], unaligned), vv(&v[o], unaligned);
      if constexpr (Damped) {
        const V h = 0.5 * dt * inv_m;
        cundall_damp(ff, vv, h, alpha, dt).copy_to(&energy[q * L], unaligned);
      }
      vv += (dt * inv_m) * ff;
      const V xx = V(&x[o], unaligned) + dt * vv;
      vv.copy_to(&v[o], unaligned);
      xx.copy_to(&x[o], unaligned);
      V(0.0).copy_to(&f[o], unaligned);
      (xx - V(&ref[o], unaligned)).copy_to(&disp[q * L], unaligned);
    }
    if constexpr (Rotation) {
      for (int q = 0; q < R; ++q) {
        const std::size_t o = R * i0 + q * L;
        const V inv_i([&](auto l) { return iI[i0 + (q * L + l) / R]; });
        V tt(&t[o], unaligned), ww(&w[o], unaligned);
        if constexpr (Damped) {
          const V h = 0.5 * dt * inv_i;
          cundall_damp(tt, ww, h, alpha, dt).copy_to(&energy[(D + q) * L], unaligned);
        }
        ww += (dt * inv_i) * tt;
        ww.copy_to(&w[o], unaligned);
        V(0.0).copy_to(&t[o], unaligned);
      }
    }
    for (int p = 0; p < L; ++p) {
      if constexpr (Damped) {
        double particle = 0.0;
        for (int k = 0; k < D; ++k) particle += energy[D * p + k];
        if constexpr (Rotation)
          for (int k = 0; k < R; ++k) particle += energy[D * L + R * p + k];
        sums.damping_J += particle;
      }
      double d2 = 0.0;
      for (int k = 0; k < D; ++k) d2 += disp[D * p + k] * disp[D * p + k];
      sums.max_d2 = std::max(sums.max_d2, d2);
    }
  }
  return damped_leapfrog_scalar<D, R, Damped, Rotation>(i0, e, a, dt, alpha, sums);
}

}  // namespace kolsky
