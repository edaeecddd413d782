#pragma once
// The formulas of the cohesive-frictional contact law (docs/model.md section 2, eqs. 1-6) that more than
// one kernel needs: the stiffnesses, the strengths, the Coulomb limit, and the energies a spring
// stores and a slip dissipates. The scalar law (contact_law.hpp), the SIMD lanes (contact_batch.hpp),
// the walls, the stable time step and the energy ledger all take them from here. They are templates
// on the number type, so that a SIMD register of pairs computes them with the scalar law's operations
// in its order (and so to its round-off).
namespace kolsky::contact {

// Eq. 3: K_n = E_c 2 R_A R_B / (R_A + R_B); r_sum = R_A + R_B, which every caller has at hand.
template <class T>
[[gnu::always_inline]] inline T normal_stiffness(const T& E_c, const T& r_a, const T& r_b, const T& r_sum) {
  return E_c * 2.0 * r_a * r_b / r_sum;
}

// Two springs of stiffness a and b in series, doubled: 2 a b / (a + b), the rule YADE combines two
// materials' stiffnesses E R with (contact_conventions.hpp); eq. 3 is it with a = E R_A, b = E R_B.
template <class T>
[[gnu::always_inline]] inline T harmonic_stiffness(const T& a, const T& b) {
  return 2.0 * a * b / (a + b);
}

// A sphere against a plane (a wall, a bar face): eq. 3 with R_B -> infinity, K_n = E_c 2 R.
template <class T>
[[gnu::always_inline]] inline T wall_normal_stiffness(const T& E_c, const T& r) {
  return 2.0 * E_c * r;
}

// Eq. 3: K_s = nu_c K_n (nu_c is a stiffness ratio, not a Poisson ratio).
template <class T>
[[gnu::always_inline]] inline T shear_stiffness(const T& nu_c, const T& k_n) {
  return nu_c * k_n;
}

// Eq. 6: a bond breaks in tension below F_n = -T R^2, R = min(R_A, R_B).
template <class T>
[[gnu::always_inline]] inline T tensile_strength(const T& T_Pa, const T& r_min) {
  return T_Pa * r_min * r_min;
}

// Eqs. 4 and 6: a bond holds while |F_s| <= C R^2 + F_n tan(mu_c) (F_n positive in compression).
template <class T>
[[gnu::always_inline]] inline T bond_shear_strength(const T& C_Pa, const T& r_min, const T& f_n, const T& tan_mu) {
  return C_Pa * r_min * r_min + f_n * tan_mu;
}

// Eq. 5: a frictional contact slides when |F_s| exceeds F_n tan(mu_c).
template <class T>
[[gnu::always_inline]] inline T coulomb_limit(const T& f_n, const T& tan_mu) {
  return f_n * tan_mu;
}

// Energy of a linear spring of stiffness k compressed by u: k u^2 / 2 (the normal springs).
template <class T>
[[gnu::always_inline]] inline T spring_energy(const T& k, const T& u) {
  return 0.5 * k * u * u;
}

// The same energy from the spring's force: |F|^2 / (2 k) (the shear springs; a normal spring's
// energy when a bond breaks). `force2` is |F|^2.
template <class T>
[[gnu::always_inline]] inline T spring_energy_from_force(const T& force2, const T& k) {
  return 0.5 * force2 / k;
}

// What a slip on the Coulomb cone turns into heat: the trapezoidal work of the trial increment
// (F_s,prev + F_s) . (F_trial - F_s) / (2 K_s), the work into the spring minus what it keeps, which
// closes the leapfrog energy ledger exactly. `work_dot` is that dot product.
template <class T>
[[gnu::always_inline]] inline T slip_dissipation(const T& work_dot, const T& k_s) {
  return 0.5 * work_dot / k_s;
}

}  // namespace kolsky::contact
