#pragma once
// The 3D contact law of contact_law.hpp (docs/model.md eqs. 1-5) for touching pairs a register at a time
// (std::experimental::simd from libstdc++: 8 lanes with AVX-512, 4 with AVX2, 2 with SSE in an
// x86-64-v2 build). The force stage first sorts the pairs of a few rows into touching ones, which are
// queued here with what that test already computed (dx, |dx|^2, the radii), and the rest, which carry
// no force; so no lane is spent on a pair that does not touch. The lanes compute the common path
// without branches — an intact bond within its strength, a frictional contact sticking or sliding —
// and flag a lane whose bond breaks or yields this step: that pair goes through the scalar law, which
// owns the rare bookkeeping (released energy, the contact a broken bond leaves, a plastic stretch). The arithmetic is the scalar
// law's, operation for operation, so a lane agrees with it to round-off (fused multiply-adds may be
// placed differently); the order of the force sums is fixed by the pair list, so results stay
// bit-identical for any thread count.
#include <algorithm>
#include <cstdint>
#include <Eigen/Core>
#include <experimental/simd>

#include "contact_formulas.hpp"
#include "interface_table.hpp"
#include "pair_energy.hpp"

namespace kolsky {

namespace stdx = std::experimental;

class TouchingPairQueue {
 public:
  // The build's register width: 8 doubles with AVX-512, 4 with AVX2, 2 with SSE (a 4-wide simd
  // emulated on SSE ran 2x slower than the scalar law).
  using V = stdx::native_simd<double>;
  static constexpr int kLanes = static_cast<int>(V::size());
  static constexpr int kCapacity = 64;  // pairs queued before they are computed: stays in L1

  int size() const { return count_; }
  bool full() const { return count_ == kCapacity; }
  void clear() { count_ = 0; }

  void push(std::int32_t pair, std::int32_t i, std::int32_t j, std::uint8_t iface, const double dx[3], double d2,
            double r_i, double r_j, bool bonded, double reference_m) {
    const int k = count_++;
    pair_[k] = pair;
    i_[k] = i;
    j_[k] = j;
    iface_[k] = iface;
    for (int c = 0; c < 3; ++c) dx_[c][k] = dx[c];
    d2_[k] = d2;
    r_i_[k] = r_i;
    r_j_[k] = r_j;
    bonded_[k] = static_cast<double>(bonded);
    reference_[k] = reference_m;
  }
  // The law's values of the pair pushed last, when they may not be its interface's (compute with
  // OwnParams reads these instead of the table).
  void set_last_params(const ContactParams* params) { params_[count_ - 1] = params; }

  // Runs the law on every queued pair. v, w: velocities and angular velocities (3 doubles per
  // particle); shear: the pairs' springs (3 doubles per pair), read only: the caller writes the
  // new springs of the pairs that did not break. Energy: also what each pair stores (pair_energy.hpp).
  template <bool Bonds, bool Energy = false, bool OwnParams = false>
  void compute(const double* __restrict v, const double* __restrict w, const double* __restrict shear,
               const InterfaceParams* __restrict ifaces, double dt) {
    // Pad the last group with copies of the last pair: valid memory, results never read.
    const int padded = (count_ + kLanes - 1) / kLanes * kLanes;
    for (int k = count_; k < padded; ++k) {
      copy_entry(k, count_ - 1);
      if constexpr (OwnParams) params_[k] = params_[count_ - 1];
    }
    for (int k = 0; k < padded; k += kLanes) lanes<Bonds, Energy, OwnParams>(k, v, w, shear, ifaces, dt);
  }

  // Results of queued pair k.
  std::int32_t pair(int k) const { return pair_[k]; }
  std::int32_t i(int k) const { return i_[k]; }
  std::int32_t j(int k) const { return j_[k]; }
  // The pair's bond breaks or yields this step: the scalar law owns it (the lanes wrote nothing).
  bool to_scalar(int k) const { return breaks_[k] != 0.0; }
  Eigen::Vector3d force_on_j(int k) const { return column(force_, k); }  // on i: minus
  // The torques are -l_a n x F_s on i and -l_b n x F_s on j: one cross product and two arms.
  Eigen::Vector3d torque_i(int k) const { return -arm_i_[k] * column(n_cross_spring_, k); }
  Eigen::Vector3d torque_j(int k) const { return -arm_j_[k] * column(n_cross_spring_, k); }
  Eigen::Vector3d shear_spring(int k) const { return column(spring_, k); }  // the pair's new spring
  double friction_J(int k) const { return friction_[k]; }
  // What pair k stores, as add_pair_energy counts it (computed with Energy).
  void add_stored_energy(int k, PairEnergySum& acc) const {
    acc.normal_J += normal_J_[k];
    acc.shear_J += shear_J_[k];
    acc.max_overlap = std::max(acc.max_overlap, overlap_ratio_[k]);
  }

 private:
  using M = V::mask_type;
  static constexpr auto aligned = stdx::vector_aligned;

  static Eigen::Vector3d column(const double (&a)[3][kCapacity], int k) { return {a[0][k], a[1][k], a[2][k]}; }

  void copy_entry(int to, int from) {
    pair_[to] = pair_[from];
    i_[to] = i_[from];
    j_[to] = j_[from];
    iface_[to] = iface_[from];
    for (int c = 0; c < 3; ++c) dx_[c][to] = dx_[c][from];
    d2_[to] = d2_[from];
    r_i_[to] = r_i_[from];
    r_j_[to] = r_j_[from];
    bonded_[to] = bonded_[from];
    reference_[to] = reference_[from];
  }

  struct V3 {
    V x, y, z;
  };
  [[gnu::always_inline]] static V dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
  [[gnu::always_inline]] static V3 cross(const V3& a, const V3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  }
  [[gnu::always_inline]] static V3 scaled(const V& s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
  [[gnu::always_inline]] static V3 minus(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  [[gnu::always_inline]] static V3 plus(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  // Component c of 3-vectors stored at base[3 * index[lane] + c].
  [[gnu::always_inline]] static V3 gather3(const double* __restrict base, const std::int32_t* index) {
    std::int32_t o[kLanes];
    for (int l = 0; l < kLanes; ++l) o[l] = 3 * index[l];
    return {V([&](auto l) { return base[o[l]]; }), V([&](auto l) { return base[o[l] + 1]; }),
            V([&](auto l) { return base[o[l] + 2]; })};
  }
  [[gnu::always_inline]] void store3(double (&to)[3][kCapacity], int k, const V3& a) {
    a.x.copy_to(&to[0][k], aligned);
    a.y.copy_to(&to[1][k], aligned);
    a.z.copy_to(&to[2][k], aligned);
  }

  template <bool Bonds, bool Energy, bool OwnParams>
  [[gnu::always_inline]] void lanes(int k, const double* __restrict v, const double* __restrict w, const double* __restrict shear,
             const InterfaceParams* __restrict ifaces, double dt) {
    const std::uint8_t* it = &iface_[k];
    auto params = [&](auto l) -> const ContactParams& {
      if constexpr (OwnParams) return *params_[k + l];
      else return ifaces[it[l]];
    };
    // Lanes of one interface (a specimen of one phase, most lanes in a mesostructure's mortar) read
    // its values once; lanes of several gather them.
    bool one_interface = !OwnParams;
    if constexpr (!OwnParams)
      for (int l = 1; l < kLanes; ++l) one_interface &= it[l] == it[0];
    auto value = [&](auto field) {
      return one_interface ? V(field(ifaces[it[0]])) : V([&](auto l) { return field(params(l)); });
    };
    const V E = value([](const ContactParams& c) { return c.E_c_Pa; });
    const V nu = value([](const ContactParams& c) { return c.nu_c; });
    const V tan_mu = value([](const ContactParams& c) { return c.tan_mu; });
    const V3 dx{V(&dx_[0][k], aligned), V(&dx_[1][k], aligned), V(&dx_[2][k], aligned)};
    const V d2(&d2_[k], aligned), r_a(&r_i_[k], aligned), r_b(&r_j_[k], aligned);
    const V reference(&reference_[k], aligned);
    const M is_bond = Bonds ? V(&bonded_[k], aligned) > 0.0 : M(false);

    // Normal part (eqs. 1, 3): the scalar law's operations in its order.
    const V r_sum = r_a + r_b;
    const V kn = contact::normal_stiffness(E, r_a, r_b, r_sum);
    const V ks = contact::shear_stiffness(nu, kn);
    const V inv_d2 = 1.0 / d2;
    const V d = stdx::sqrt(d2);
    const V inv_d = d * inv_d2;
    const V3 n = scaled(inv_d, dx);
    const V overlap = r_sum - d;
    const V r_min = stdx::min(r_a, r_b);
    const V fn = kn * (overlap - reference);
    M breaks(false);
    if constexpr (Bonds) {
      // Eq. 6, or the first yield of a bond that yields (the lanes carry no plastic state).
      const V T = value([](const ContactParams& c) { return c.first_tension_Pa(); });
      breaks = is_bond && fn < -contact::tensile_strength(T, r_min);
    }

    // The spring turned into the current tangent plane and twisted with the mean spin (Dim<3>).
    const V3 fs = gather3(shear, &pair_[k]);
    const V3 w_a = gather3(w, &i_[k]), w_b = gather3(w, &j_[k]);
    const V3 w_mean = scaled(V(0.5), plus(w_a, w_b));
    const V norm2 = dot(fs, fs);
    V3 t = minus(fs, scaled(dot(fs, n), n));
    t = plus(t, scaled(dot(w_mean, n) * dt, cross(n, t)));
    const V t2 = dot(t, t);
    V keep = stdx::sqrt(norm2 * t2) * (1.0 / t2);
    stdx::where(!(t2 > 0.0), keep) = 0.0;  // no spring (or one along n): nothing to keep
    const V3 fs_prev = scaled(keep, t);

    // Slip at the contact point and the trial spring (eq. 2).
    const V l_a = r_a - 0.5 * overlap, l_b = r_b - 0.5 * overlap;
    const V3 v_a = gather3(v, &i_[k]), v_b = gather3(v, &j_[k]);
    const V3 v_rel = minus(minus(v_b, v_a), cross(plus(scaled(l_a, w_a), scaled(l_b, w_b)), n));
    const V3 v_t = minus(v_rel, scaled(dot(v_rel, n), n));
    const V3 trial = minus(fs_prev, scaled(ks * dt, v_t));
    const V trial2 = dot(trial, trial);

    if constexpr (Bonds) {
      const V C = value([](const ContactParams& c) { return c.C_Pa; });
      const V strength = contact::bond_shear_strength(C, r_min, fn, tan_mu);  // eq. 4
      breaks = breaks || (is_bond && (trial2 > strength * strength || strength < 0.0));
    }
    // Coulomb limit of a frictional contact (eq. 5).
    const V limit = contact::coulomb_limit(fn, tan_mu);
    const M slides = !is_bond && trial2 > limit * limit;
    V3 spring = trial;
    V friction = 0.0;
    if (stdx::any_of(slides)) {
      V scale = limit / stdx::sqrt(trial2);
      stdx::where(!(trial2 > 0.0), scale) = 0.0;
      const V3 capped = scaled(scale, trial);
      stdx::where(slides, spring.x) = capped.x;
      stdx::where(slides, spring.y) = capped.y;
      stdx::where(slides, spring.z) = capped.z;
      // Trapezoidal work into the spring minus what it stores, as in the scalar law.
      const V dissipated = contact::slip_dissipation(dot(plus(fs_prev, spring), minus(trial, spring)), ks);
      stdx::where(slides && ks > 0.0, friction) = dissipated;
    }

    const V3 f = plus(scaled(fn, n), spring);
    const V3 nxf = cross(n, spring);
    store3(force_, k, f);
    store3(n_cross_spring_, k, nxf);
    l_a.copy_to(&arm_i_[k], aligned);
    l_b.copy_to(&arm_j_[k], aligned);
    store3(spring_, k, spring);
    friction.copy_to(&friction_[k], aligned);
    V flag = 0.0;
    stdx::where(breaks, flag) = 1.0;
    flag.copy_to(&breaks_[k], aligned);
    if constexpr (Energy) {
      // add_pair_energy's terms: u beyond the reference, nothing for a contact that does not touch.
      const V u = overlap - reference;
      V normal = contact::spring_energy(kn, u), shear_J = contact::spring_energy_from_force(dot(spring, spring), ks);
      V ratio = u / r_min;
      stdx::where(!(nu > 0.0), shear_J) = 0.0;
      const M stores = is_bond || u > 0.0;
      stdx::where(!stores, normal) = 0.0;
      stdx::where(!stores, shear_J) = 0.0;
      stdx::where(!stores, ratio) = 0.0;
      normal.copy_to(&normal_J_[k], aligned);
      shear_J.copy_to(&shear_J_[k], aligned);
      ratio.copy_to(&overlap_ratio_[k], aligned);
    }
  }

  int count_ = 0;
  std::int32_t pair_[kCapacity], i_[kCapacity], j_[kCapacity];
  std::uint8_t iface_[kCapacity];
  const ContactParams* params_[kCapacity];  // with OwnParams only
  alignas(64) double dx_[3][kCapacity], d2_[kCapacity], r_i_[kCapacity], r_j_[kCapacity];
  alignas(64) double bonded_[kCapacity], reference_[kCapacity];
  alignas(64) double force_[3][kCapacity], n_cross_spring_[3][kCapacity], arm_i_[kCapacity], arm_j_[kCapacity];
  alignas(64) double spring_[3][kCapacity], friction_[kCapacity], breaks_[kCapacity];
  alignas(64) double normal_J_[kCapacity], shear_J_[kCapacity], overlap_ratio_[kCapacity];
};

}  // namespace kolsky
