// Spheres against planar walls (MODEL.md section 2: a plane is a sphere of infinite radius).
#include "simulation.hpp"

#include <cmath>

#include "block_reduce.hpp"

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
      double friction_J = 0.0;
    };
    const double kn_per_r = 2.0 * w.E_c_Pa;  // K_n = E_c,wall 2R
    Acc acc = block_reduce<Acc>(
        cand.size(),
        [&](std::size_t b, std::size_t e, Acc& a) {
          for (std::size_t c = b; c < e; ++c) {
            const int i = cand[c];
            const double r = P.radius[i];
            const double overlap = r - (P.position[i] - w.point).dot(w.normal);
            const double kn = kn_per_r * r;
            if (overlap <= 0.0) {
              if constexpr (Friction) {
                auto& fs = w.shear_force_N[i];
                if (Dim<D>::norm2(fs) > 0.0) {
                  a.friction_J += 0.5 * Dim<D>::norm2(fs) / (w.nu_c * kn);
                  fs = Dim<D>::zero_shear();
                }
              }
              continue;
            }
            const double fn = kn * overlap;
            Vec f = fn * w.normal;
            if constexpr (Friction) {
              const double ks = w.nu_c * kn;
              Ang w_half;
              if constexpr (D == 3) w_half = 0.5 * P.angular_velocity[i];
              else w_half = 0.0;
              using S = Dim<D>;
              auto& fs = w.shear_force_N[i];
              const auto fs_prev = S::rotate_shear(fs, w.normal, w_half, dt);
              const Vec arm = -(r - 0.5 * overlap) * w.normal;
              const Vec v_rel = P.velocity[i] + Dim<D>::cross(P.angular_velocity[i], arm) - w.velocity_m_s;
              const typename S::Shear trial = fs_prev - (ks * dt) * S::tangential(v_rel, w.normal);
              const double limit = fn * w.tan_mu;
              const double t2 = S::norm2(trial);
              if (t2 > limit * limit) {
                fs = trial * (limit / std::sqrt(t2));
                a.friction_J += 0.5 * S::dot_shear(fs_prev + fs, trial - fs) / ks;
              } else {
                fs = trial;
              }
              const Vec fs_vec = S::shear_vector(fs, w.normal);
              f += fs_vec;
              P.torque[i] += Dim<D>::cross(arm, fs_vec);
            }
            P.force[i] += f;
            a.force += f;
          }
        },
        [](Acc& t, const Acc& p) {
          t.force += p.force;
          t.friction_J += p.friction_J;
        });
    w.previous_force_N = w.force_on_particles_N;
    w.force_on_particles_N = acc.force;
    // Trapezoidal work over the step that just ended (exact for the leapfrog ledger).
    const double work = 0.5 * (w.previous_force_N + w.force_on_particles_N).dot(w.last_move_m);
    w.work_J += work;
    ledger.work_walls_J += work;
    ledger.friction_J += acc.friction_J;
  }
}

template void Simulation<2>::wall_forces<true>();
template void Simulation<2>::wall_forces<false>();
template void Simulation<3>::wall_forces<true>();
template void Simulation<3>::wall_forces<false>();

}  // namespace kolsky
