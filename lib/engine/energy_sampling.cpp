// The energy ledger's sample: kinetic and elastic energy now, the largest overlap (docs/model.md section 7).
#include "simulation.hpp"

#include <algorithm>
#include <cmath>

#include "contact_formulas.hpp"
#include "damped_leapfrog.hpp"
#include "sums_in_blocks.hpp"
#include "wall_shape.hpp"

namespace kolsky {

// ---------------------------------------------------------------------------------------------
// Ledger sampling

template <int D>
void Simulation<D>::sample_energy() {
  const auto& P = particles;
  const double dt = dt_s;
  const bool rot = needs_rotation_;
  const bool damped_here = damping_in_integrate_;
  const double alpha = damping_alpha;
  // Kinetic: 1/2 m v(n-1/2).v(n+1/2) with v(n+1/2) as the integrator will compute it. When damping
  // runs inside integrate(), this step's forces are damped here on a copy as integrate() will damp
  // them, and what that dissipates is booked now (integrate() then books nothing this step), so the
  // sample sees the ledger of the whole step. Both sums keep the blocks of sum_in_blocks.
  struct KineticAcc {
    double kinetic = 0.0, damping = 0.0;
  };
  const KineticAcc k_acc = sum_in_blocks<KineticAcc>(
      [&](std::size_t b, std::size_t e, KineticAcc& out) {
        double s = 0.0, damping = 0.0;
        for (std::size_t i = b; i < e; ++i) {
          if (P.inv_mass[i] == 0.0) continue;  // a rigid clump member: its body carries the energy
          Vec f = P.force[i];
          double particle = 0.0;  // damping of this particle, summed as integrate() sums it
          if (damped_here)
            for (int k = 0; k < D; ++k)
              particle += cundall_damp(f[k], P.velocity[i][k], 0.5 * dt * P.inv_mass[i], alpha, dt);
          const Vec v_plus = P.velocity[i] + (dt * P.inv_mass[i]) * f;
          s += 0.5 * P.mass[i] * P.velocity[i].dot(v_plus);
          if (rot) {
            Ang t = P.torque[i];
            if (damped_here)
              for (int k = 0; k < Dim<D>::rot_dofs; ++k)
                particle += cundall_damp(ang_component(t, k), ang_component(P.angular_velocity[i], k),
                                         0.5 * dt * P.inv_inertia[i], alpha, dt);
            const Ang w_plus = P.angular_velocity[i] + (dt * P.inv_inertia[i]) * t;
            s += 0.5 / P.inv_inertia[i] * Dim<D>::dot_ang(P.angular_velocity[i], w_plus);
          }
          damping += particle;
        }
        out.kinetic = s;
        out.damping = damping;
      },
      [](KineticAcc& total, const KineticAcc& part) {
        total.kinetic += part.kinetic;
        total.damping += part.damping;
      });
  ledger.kinetic_J = k_acc.kinetic;
  if (damped_here && damping_booked_step_ != step) {
    ledger.damping_J += k_acc.damping;
    damping_booked_step_ = step;
  }
  if (has_rigid_clumps()) ledger.kinetic_J += clumps.kinetic_energy(dt);
  // What the pairs store: summed by the force stage if it ran on this step (it does on the steps the
  // ledger samples), otherwise by a pass over the list here; one definition, pair_energy.hpp.
  PairEnergySum a = pair_energy_step_ == step ? pair_energy_ : pair_energy_by_pass();
  for (const auto& w : walls) {
    // The wall's candidates are in index order: a block's are a contiguous run of them.
    const auto& cand = w.candidates;
    a.add(with_wall_shape(w, [&]<class Surface>() {
      return sum_in_blocks<PairEnergySum>(
          [&](std::size_t b, std::size_t e, PairEnergySum& acc) {
            Vec normal;
            for (auto c = std::lower_bound(cand.begin(), cand.end(), static_cast<int>(b)); c != cand.end() && *c < static_cast<int>(e); ++c) {
              const int i = *c;
              const double r = P.radius[i];
              const double overlap = r + w.bedding(static_cast<std::size_t>(i)) - Surface::distance(w, P.position[i], normal);
              if (overlap <= 0.0 && !w.is_glued(static_cast<std::size_t>(i))) continue;
              const double kn = Surface::normal_stiffness(w, r, w.contact_modulus_Pa(P.phase[i]));
              acc.normal_J += contact::spring_energy(kn, overlap);
              if (w.frictional())
                acc.shear_J += contact::spring_energy_from_force(Dim<D>::norm2(w.shear_force_N[i]), contact::shear_stiffness(w.nu_c, kn));
              acc.max_overlap = std::max(acc.max_overlap, overlap / r);
            }
          },
          [](PairEnergySum& t, const PairEnergySum& part) { t.add(part); });
    }));
  }
  ledger.elastic_normal_J = a.normal_J;
  ledger.elastic_shear_J = a.shear_J;
  max_overlap_ratio = a.max_overlap;
  if (!ledger.has_initial) {
    ledger.initial_J = ledger.kinetic_J + a.normal_J + a.shear_J;
    ledger.has_initial = true;
  }
  ledger.sampled_error = ledger.relative_error();
  ledger.sampled_step = step;
}

template <int D>
PairEnergySum Simulation<D>::pair_energy_by_pass() const {
  const auto& P = particles;
  auto pass = [&]<bool Shear>() {
    return sum_in_blocks<PairEnergySum>(
        [&](std::size_t b, std::size_t e, PairEnergySum& acc) {
          for (std::size_t i = b; i < e; ++i)
            for (auto p = pairs.row_start[i]; p < pairs.row_start[i + 1]; ++p) {
              const std::size_t j = pairs.j[p];
              add_pair_energy<D, Shear>((P.position[j] - P.position[i]).squaredNorm(), P.radius[i], P.radius[j], pairs.bond[p],
                                        bonds.initial_overlap_m.data(), pair_params(p),
                                        pairs.shear_force_N[p], acc);
            }
        },
        [](PairEnergySum& t, const PairEnergySum& part) { t.add(part); });
  };
  return needs_shear_ ? pass.template operator()<true>() : pass.template operator()<false>();
}

template void Simulation<2>::sample_energy();
template void Simulation<3>::sample_energy();
template PairEnergySum Simulation<2>::pair_energy_by_pass() const;
template PairEnergySum Simulation<3>::pair_energy_by_pass() const;

}  // namespace kolsky
