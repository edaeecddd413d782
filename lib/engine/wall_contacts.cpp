// Spheres against walls (docs/model.md section 2): the wall's own geometry (wall_shape.hpp: a plane is
// the pair's sphere A with an infinite radius, a roller one of the roller's radius in the plane across
// its axis; both without spin and with the wall's velocity: U = -distance from the surface, the arm to
// the contact point -(R - U/2) n) under the pair law's frictional part (contact_law.hpp: trial spring,
// Coulomb cone).
#include "simulation.hpp"

#include <algorithm>
#include <cmath>

#include "contact_law.hpp"
#include "sums_in_blocks.hpp"
#include "wall_shape.hpp"

namespace kolsky {

template <int D>
template <bool Friction>
void Simulation<D>::wall_forces() {
  auto& P = particles;
  const double dt = dt_s;
  for (auto& w : walls) {
    const auto& cand = w.candidates;
    struct Acc {
      Vec force = Vec::Zero();
      Vec broken_glue_force = Vec::Zero();  // what the glue that broke this step would have pushed
      double friction_J = 0.0, release_J = 0.0;
      std::size_t glue_broken = 0;
    };
    [[maybe_unused]] const bool along_axis_only = w.grips_along_axis_only && w.shape == WallShape::roller;
    // Friction per wall: a scene may mix frictional walls (a pinned support) with frictionless ones.
    const auto forces = [&]<class Surface, bool Frictional>() {
      // The candidates are in index order: a block's are a contiguous run of them.
      return sum_in_blocks<Acc>(
        [&](std::size_t b, std::size_t e, Acc& a) {
          for (auto c = std::lower_bound(cand.begin(), cand.end(), static_cast<int>(b)); c != cand.end() && *c < static_cast<int>(e); ++c) {
            const int i = *c;
            const double r = P.radius[i], bed = w.bedding(static_cast<std::size_t>(i));
            const double e_c = w.contact_modulus_Pa(P.phase[i]);
            Vec normal;
            double overlap, kn;
            bool glue = w.is_glued(static_cast<std::size_t>(i));
            if (glue) {
              overlap = r + bed - Surface::distance(w, P.position[i], normal);
              kn = Surface::normal_stiffness(w, r, e_c);
              if (w.glue_strength_Pa > 0.0 && -kn * overlap > w.glue_strength_Pa * r * r) {
                // The glue breaks: its springs' energy here is released, as a bond's, and the wall's
                // work over this step ends on the force they held here (so that the ledger closes).
                a.release_J += contact::spring_energy(kn, overlap);
                a.broken_glue_force += (kn * overlap) * normal;
                if constexpr (Frictional) {
                  a.release_J += contact::spring_energy_from_force(Dim<D>::norm2(w.shear_force_N[i]),
                                                                   contact::shear_stiffness(w.nu_c, kn));
                  a.broken_glue_force += Dim<D>::shear_vector(w.shear_force_N[i], normal);
                  w.shear_force_N[i] = Dim<D>::zero_shear();
                }
                w.glued[static_cast<std::size_t>(i)] = 0;
                ++a.glue_broken;
                glue = false;
              }
            }
            if (!glue && !Surface::touch(w, P.position[i], r + bed, e_c, overlap, normal, kn)) {
              if constexpr (Frictional) {
                auto& fs = w.shear_force_N[i];
                if (Dim<D>::norm2(fs) > 0.0) {
                  const double k_last = Surface::normal_stiffness(w, r, e_c);
                  a.friction_J += contact::spring_energy_from_force(Dim<D>::norm2(fs), contact::shear_stiffness(w.nu_c, k_last));
                  fs = Dim<D>::zero_shear();
                }
              }
              continue;
            }
            if (bed != 0.0) kn = Surface::normal_stiffness(w, r, e_c);  // the sphere's own, the layer only moves the contact
            const double fn = kn * overlap;
            Vec f = fn * normal;
            if constexpr (Frictional) {
              const double ks = contact::shear_stiffness(w.nu_c, kn);
              Ang w_half;
              if constexpr (D == 3) w_half = 0.5 * P.angular_velocity[i];
              else w_half = 0.0;
              using S = Dim<D>;
              auto& fs = w.shear_force_N[i];
              const auto fs_prev = S::rotate_shear(fs, normal, w_half, dt);
              const Vec arm = -(r - 0.5 * overlap) * normal;
              const Vec v_rel = P.velocity[i] + Dim<D>::cross(P.angular_velocity[i], arm) - w.velocity_m_s;
              typename S::Shear slip_velocity = S::tangential(v_rel, normal);
              if constexpr (D == 3)
                if (along_axis_only) slip_velocity = w.axis.dot(slip_velocity) * w.axis;
              const typename S::Shear trial = trial_spring<D>(fs_prev, ks, dt, slip_velocity);
              if (glue) fs = trial;  // glued: never slides
              else if (coulomb_slide<D>(trial, S::norm2(trial), contact::coulomb_limit(fn, w.tan_mu), fs))
                a.friction_J += contact::slip_dissipation(S::dot_shear(fs_prev + fs, trial - fs), ks);
              const Vec fs_vec = S::shear_vector(fs, normal);
              f += fs_vec;
              P.torque[i] += Dim<D>::cross(arm, fs_vec);
            }
            P.force[i] += f;
            a.force += f;
          }
        },
        [](Acc& t, const Acc& p) {
          t.force += p.force;
          t.broken_glue_force += p.broken_glue_force;
          t.friction_J += p.friction_J;
          t.release_J += p.release_J;
          t.glue_broken += p.glue_broken;
        },
        cand.size());
    };
    Acc acc = with_wall_shape(w, [&]<class Surface>() {
      if (Friction && w.frictional()) return forces.template operator()<Surface, Friction>();
      return forces.template operator()<Surface, false>();
    });
    w.previous_force_N = w.force_on_particles_N;
    w.force_on_particles_N = acc.force;
    // Trapezoidal work over the step that just ended (exact for the leapfrog ledger).
    const double work = 0.5 * (w.previous_force_N + w.force_on_particles_N + acc.broken_glue_force).dot(w.last_move_m);
    w.work_J += work;
    ledger.work_walls_J += work;
    ledger.friction_J += acc.friction_J;
    ledger.bond_release_J += acc.release_J;
    w.glue_broken += acc.glue_broken;
  }
}

template void Simulation<2>::wall_forces<true>();
template void Simulation<2>::wall_forces<false>();
template void Simulation<3>::wall_forces<true>();
template void Simulation<3>::wall_forces<false>();

}  // namespace kolsky
