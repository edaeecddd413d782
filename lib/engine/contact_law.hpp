#pragma once
// The cohesive-frictional contact law of docs/model.md section 2 (eqs. 1-6; YADE's CohFrictMat), for one
// pair A-B, in two parts as YADE splits it: the geometry of the contact (normal, overlap, the arms to
// the contact point, the slip velocity there) and the law on it (normal force, bond failure, the
// shear spring on the Coulomb cone). A sphere against a wall (wall_contacts.cpp) has a geometry of
// its own and the same frictional law. The formulas both use are contact_formulas.hpp. Template
// flags choose the variant once per run: without bonds there is no breakage code, without shear no
// tangential spring and no torque.
#include <algorithm>
#include <cmath>

#include "bond_table.hpp"
#include "contact_formulas.hpp"
#include "dimension.hpp"
#include "interface_table.hpp"
#include "pair_stiffness.hpp"

namespace kolsky {

// What happened in one pair during one step; summed per block for the energy ledger.
struct PairEvents {
  double friction_J = 0.0;      // dissipated by Coulomb sliding
  double bond_release_J = 0.0;  // elastic energy released when a bond broke
  double plastic_J = 0.0;       // dissipated by a yielding bond's plastic stretch
  FailureMode broke = FailureMode::intact;
};

// Where a yielding bond's state lives (its U_0 and plastic stretch in the BondTable), for the law to
// update; null for a bond that cannot yield, and for a caller that only reads the force.
struct BondSlots {
  double* u0_m = nullptr;
  double* stretch_m = nullptr;
};

// A yielding bond in tension (InterfaceParams::yields): the return to the hardened yield force
// F_y = T_yield R^2 + H p (H = h K_n / (1 - h), p the plastic stretch) of a trial force above it,
// by a plastic increment dp = (F_trial - F_y) / (K_n + H) that moves U_0 by -dp. fn is the normal
// force (positive in compression); returns the energy the trial spring gives up,
// (F_trial^2 - F^2) / (2 K_n), what the ledger books as plastic work.
[[gnu::always_inline]] inline double yield_bond(const ContactParams& p, double kn, double r_min, double& fn,
                                                BondSlots slots) {
  const double hardening = p.hardening < 1.0 ? p.hardening * kn / (1.0 - p.hardening) : 0.0;
  const double f_y = contact::tensile_strength(p.T_yield_Pa, r_min) + hardening * *slots.stretch_m;
  if (!(-fn > f_y)) return 0.0;
  const double dp = (-fn - f_y) / (kn + hardening);
  const double f_after = f_y + hardening * dp;
  const double released = contact::spring_energy_from_force(fn * fn, kn) - contact::spring_energy_from_force(f_after * f_after, kn);
  *slots.stretch_m += dp;
  *slots.u0_m -= dp;
  fn = -f_after;
  return released;
}

template <int D>
struct PairKinematics {
  using Vec = typename Dim<D>::Vec;
  using Ang = typename Dim<D>::Ang;
  const Vec& x_a;
  const Vec& x_b;
  const Vec& v_a;
  const Vec& v_b;
  const Ang& w_a;
  const Ang& w_b;
  double r_a, r_b;
};

template <int D>
struct PairForce {
  typename Dim<D>::Vec on_b;    // force on B (on A: minus)
  typename Dim<D>::Ang torque_a;
  typename Dim<D>::Ang torque_b;
};

// The geometry of a touching pair: unit normal A -> B, overlap U = R_A + R_B - d (> 0 in
// compression), and the arms l_a n and -l_b n from the centres to the contact point, the middle of
// the overlap.
template <int D>
struct PairGeometry {
  typename Dim<D>::Vec n;
  double overlap, l_a, l_b;
};

// From the centre-to-centre vector dx (A to B), |dx|^2 and the radii.
template <int D>
[[gnu::always_inline]] inline PairGeometry<D> pair_geometry(const typename Dim<D>::Vec& dx, double d2, double r_a,
                                                            double r_b, double r_sum) {
  // 1/d2 and sqrt(d2) are independent, so the divider and the square-root unit work side by side
  // instead of one after the other (this is on the critical path of every pair).
  const double inv_d2 = 1.0 / d2;
  const double d = std::sqrt(d2);
  const double inv_d = d * inv_d2;
  PairGeometry<D> g;
  g.n = dx * inv_d;
  g.overlap = r_sum - d;
  g.l_a = r_a - 0.5 * g.overlap;
  g.l_b = r_b - 0.5 * g.overlap;
  return g;
}

// Eq. 2: the spring F_s,prev (already turned into the current tangent plane) loaded by the slip
// increment at the contact point, F_s = F_s,prev + K_s dX_s with dX_s = -v_slip dt (v_slip: B's
// velocity relative to A's at the contact point, tangential).
template <int D>
[[gnu::always_inline]] inline typename Dim<D>::Shear trial_spring(const typename Dim<D>::Shear& fs_prev, double ks,
                                                                  double dt, const typename Dim<D>::Shear& v_slip) {
  return fs_prev - (ks * dt) * v_slip;
}

// Eq. 5 on a frictional contact: the trial spring (|trial|^2 = trial2) scaled back to the cone of
// radius `limit` when it is outside. Returns whether it slid; the heat of the slip is then
// contact::slip_dissipation of (fs_prev + fs) . (trial - fs).
template <int D>
[[gnu::always_inline]] inline bool coulomb_slide(const typename Dim<D>::Shear& trial, double trial2, double limit,
                                                 typename Dim<D>::Shear& fs) {
  using S = Dim<D>;
  if (trial2 > limit * limit) {
    fs = trial2 > 0.0 ? typename S::Shear(trial * (limit / std::sqrt(trial2))) : S::zero_shear();
    return true;
  }
  fs = trial;
  return false;
}

// One pair, one step. `bonded` and `fs` are the pair's state and are updated in place. `u0` is the
// bond's initial overlap U_0 for an intact bond, and for a frictional contact its stress-free
// overlap: 0 for a new contact, max(U_0, 0) for the contact left by a broken bond, so that a bond
// made on overlapping spheres does not push them apart with K_n U_0 once it breaks (with U itself as
// the reference, that would create energy at every such break: docs/model.md section 2); U_0 itself
// under the signed convention, and none at all after a tensile break under delete_on_tensile_break
// (contact_conventions.hpp).
// A bond that yields (`slots` set) has its U_0 and plastic stretch updated in place first (yield_bond).
// Returns false when the pair does not touch (no force). Conventions = false: a run of the default
// conventions (pair_stiffness.hpp), whose law reads none of the others.
template <int D, bool Bonds, bool Shear, bool Conventions = true>
[[gnu::always_inline]] inline bool contact_law(const PairKinematics<D>& k, const ContactParams& p, bool& bonded,
                                               double u0, typename Dim<D>::Shear& fs, double dt, PairForce<D>& out,
                                               PairEvents& ev, BondSlots slots = {}) {
  using Vec = typename Dim<D>::Vec;
  using Ang = typename Dim<D>::Ang;
  using S = Dim<D>;
  const Vec dx = k.x_b - k.x_a;
  const double d2 = dx.squaredNorm();
  const double r_sum = k.r_a + k.r_b;
  const bool is_bond = Bonds && bonded;

  const double u_ref = is_bond ? 0.0 : broken_bond_reference<Conventions>(p, u0);  // frictional reference
  if (!is_bond && d2 >= (r_sum - u_ref) * (r_sum - u_ref)) {
    // A frictional contact that separates is deleted; what its shear spring held is lost to friction.
    // Most pairs of the list are such neighbours with no spring: no stiffness, no division for them.
    if constexpr (Shear) {
      const double fs2 = S::norm2(fs);
      if (fs2 > 0.0) {
        const double ks = pair_shear_stiffness<Conventions>(p, pair_normal_stiffness<Conventions>(p, k.r_a, k.r_b, r_sum), k.r_a, k.r_b);
        if (ks > 0.0) ev.friction_J += contact::spring_energy_from_force(fs2, ks);
        fs = S::zero_shear();
      }
    }
    return false;
  }
  const double kn = pair_normal_stiffness<Conventions>(p, k.r_a, k.r_b, r_sum);
  const double ks = pair_shear_stiffness<Conventions>(p, kn, k.r_a, k.r_b);
  const PairGeometry<D> g = pair_geometry<D>(dx, d2, k.r_a, k.r_b, r_sum);
  const Vec& n = g.n;
  const double overlap = g.overlap;
  const double r_min = std::min(k.r_a, k.r_b);
  // Normal force, positive in compression: eq. 1 with U - U_0 for a bond.
  double fn = kn * (is_bond ? overlap - u0 : overlap - u_ref);
  if constexpr (Bonds)
    if (is_bond && slots.u0_m && p.yields()) [[unlikely]] {
      ev.plastic_J += yield_bond(p, kn, r_min, fn, slots);
      u0 = *slots.u0_m;
    }
  const double u_after = broken_bond_reference<Conventions>(p, u0);  // reference of the contact a broken bond leaves

  double stored_before = 0.0;  // elastic energy the bond held, for the ledger when it breaks
  if constexpr (Bonds) {
    if (is_bond && fn < -contact::tensile_strength(p.T_Pa, r_min)) {  // tensile failure (eq. 6)
      bonded = false;
      ev.broke = FailureMode::tensile;
      stored_before = contact::spring_energy_from_force(fn * fn, kn);
      if (Conventions && p.deletes_on_tensile_break) [[unlikely]] {
        // No contact is left (the caller makes the pair a new one): all the bond held is released.
        ev.bond_release_J += stored_before;
        if constexpr (Shear) {
          if (ks > 0.0) ev.bond_release_J += contact::spring_energy_from_force(S::norm2(fs), ks);
          fs = S::zero_shear();
        }
        return false;
      }
      fn = overlap > u_after ? kn * (overlap - u_after) : 0.0;  // continues as frictional, if touching
      if constexpr (!Shear) ev.bond_release_J += stored_before - contact::spring_energy_from_force(fn * fn, kn);
      if (overlap <= u_after) {
        if constexpr (Shear) {
          ev.bond_release_J += stored_before + (ks > 0.0 ? contact::spring_energy_from_force(S::norm2(fs), ks) : 0.0);
          fs = S::zero_shear();
        }
        return false;
      }
    }
  }

  Vec f = fn * n;
  if constexpr (Shear) {
    Ang w_mean;
    if constexpr (D == 3) w_mean = 0.5 * (k.w_a + k.w_b);
    else w_mean = 0.0;
    const auto fs_prev = S::rotate_shear(fs, n, w_mean, dt);
    const auto v_t = S::contact_slip_velocity(k.v_b - k.v_a, k.w_a, k.w_b, g.l_a, g.l_b, n);
    const typename S::Shear fs_trial = trial_spring<D>(fs_prev, ks, dt, v_t);
    const double trial2 = S::norm2(fs_trial);

    bool frictional = !is_bond || ev.broke != FailureMode::intact;
    if (Bonds && !frictional) {
      const double strength = contact::bond_shear_strength(p.C_Pa, r_min, fn, p.tan_mu);  // eq. 4
      if (trial2 > strength * strength || strength < 0.0) {
        // Shear failure: the bond breaks and the contact continues as frictional.
        bonded = false;
        ev.broke = FailureMode::shear;
        stored_before = contact::spring_energy_from_force(fn * fn, kn) +
                        (ks > 0.0 ? contact::spring_energy_from_force(trial2, ks) : 0.0);
        fn = overlap > u_after ? kn * (overlap - u_after) : 0.0;
        f = fn * n;
        frictional = true;
        if (overlap <= u_after) {
          fs = S::zero_shear();
          ev.bond_release_J += stored_before;
          return false;
        }
      } else {
        fs = fs_trial;
      }
    }
    if (frictional) {
      const double limit = contact::coulomb_limit(fn, p.tan_mu);  // eq. 5
      if (coulomb_slide<D>(fs_trial, trial2, limit, fs) && ks > 0.0 && ev.broke == FailureMode::intact)
        ev.friction_J += contact::slip_dissipation(S::dot_shear(fs_prev + fs, fs_trial - fs), ks);
      if (ev.broke != FailureMode::intact) {
        // Released = what the bond held (its trial shear spring included) - what the contact keeps.
        const double shear_held =
            ev.broke == FailureMode::tensile && ks > 0.0 ? contact::spring_energy_from_force(trial2, ks) : 0.0;
        const double kept = contact::spring_energy_from_force(fn * fn, kn) +
                            (ks > 0.0 ? contact::spring_energy_from_force(S::norm2(fs), ks) : 0.0);
        ev.bond_release_J += stored_before + shear_held - kept;
      }
    }
    f += S::shear_vector(fs, n);
    // Torques about each centre from the force at the contact point: arm x force.
    const auto nxf = S::normal_cross_shear(fs, n);
    out.torque_a = -g.l_a * nxf;
    out.torque_b = -g.l_b * nxf;
  }
  out.on_b = f;
  return true;
}

}  // namespace kolsky
