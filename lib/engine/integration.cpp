// Gravity, Cundall damping (eq. 7) and the leapfrog of spheres and rigid clumps; moving walls.
#include "simulation.hpp"

#include <algorithm>
#include <cmath>

#include "damped_leapfrog.hpp"
#include "sums_in_blocks.hpp"

namespace kolsky {

template <int D>
void Simulation<D>::gravity_force() {
  const std::size_t b = rank_first_particle(), e = rank_end_particle();
#pragma omp parallel for schedule(static) if (e - b > kParallelMin)
  for (std::size_t i = b; i < e; ++i) particles.force[i] += particles.mass[i] * gravity_m_s2;
}

template <int D>
void Simulation<D>::damp_free_spheres() {
  // The damping pass of a specimen with rigid clumps: their members are damped with their body
  // (rigid_clump_forces), which needs the damped forces of the free spheres before integration.
  auto& P = particles;
  const double a = damping_alpha, dt = dt_s;
  double* __restrict F = P.force.data()->data();  // D doubles per particle
  const double* __restrict v = P.velocity.data()->data();
  const double* __restrict im = P.inv_mass.data();
  const double* __restrict iI = P.inv_inertia.data();
  const bool rot = needs_rotation_;
  ledger.damping_J += sum_in_blocks<double>([&](std::size_t b, std::size_t e, double& sum) {
    for (std::size_t i = b; i < e; ++i) {
      if (im[i] == 0.0) continue;  // damped with its rigid body
      const double h = 0.5 * dt * im[i];
      double particle = 0.0;  // per-particle partial sum: shorter dependency chain on `sum`
      for (int k = 0; k < D; ++k) particle += cundall_damp(F[D * i + k], v[D * i + k], h, a, dt);
      if (rot) {
        const double hr = 0.5 * dt * iI[i];
        for (int k = 0; k < Dim<D>::rot_dofs; ++k)
          particle += cundall_damp(ang_component(P.torque[i], k), ang_component(P.angular_velocity[i], k), hr, a, dt);
      }
      sum += particle;
    }
  }, [](double& total, double part) { total += part; });
}

// ---------------------------------------------------------------------------------------------
// Integration (leapfrog: v at half steps, x at whole steps)

template <int D>
template <bool Damped, bool Rotation>
void Simulation<D>::integrate() {
  // Leapfrog update, after Cundall damping of the same particle when Damped (the damping sum is
  // kept in the blocks of sum_in_blocks, so it is the same for any thread count). It also measures the
  // largest displacement since the last pair-list rebuild, so the neighbours stage does not read
  // every position again, and it leaves the forces and torques it has used at zero, where the next
  // force stage starts its sums (no pass of its own for that). Lanes: damped_leapfrog.hpp.
  auto& P = particles;
  if (P.size() == 0) return;
  constexpr int R = Dim<D>::rot_dofs;
  const double dt = dt_s, alpha = damping_alpha;
  const std::size_t h = holds_own_spheres() ? rank_first_particle() : 0;  // the first reference position held
  const LeapfrogSums sums = sum_in_blocks<LeapfrogSums>(
      [&](std::size_t b, std::size_t e, LeapfrogSums& out) {
        // The block's arrays from its first sphere on: a register covers the same spheres either way.
        const LeapfrogArrays block{P.position.data()->data() + D * b,
                                   P.velocity.data()->data() + D * b,
                                   P.force.data()->data() + D * b,
                                   &ang_component(P.angular_velocity[0], 0) + R * b,
                                   &ang_component(P.torque[0], 0) + R * b,
                                   P.inv_mass.data() + b,
                                   P.inv_inertia.data() + b,
                                   reference_position_.data()->data() + D * (b - h)};
        out = damped_leapfrog<D, R, Damped, Rotation>(0, e - b, block, dt, alpha);
      },
      [](LeapfrogSums& total, const LeapfrogSums& part) {
        total.damping_J += part.damping_J;
        total.max_d2 = std::max(total.max_d2, part.max_d2);
      });
  if constexpr (Damped)
    if (damping_booked_step_ != step) ledger.damping_J += sums.damping_J;  // else booked by the sample
  max_displacement2_ = sums.max_d2;
  pass_halo_spheres();
}

template <int D>
void Simulation<D>::rigid_clump_forces() {
  share_member_forces();  // split over ranks: every body's members, whichever rank computed them
  clumps.collect_forces(particles);
  drop_shared_member_forces();
  if (damping_alpha > 0.0) ledger.damping_J += clumps.damp(damping_alpha, dt_s);
}

template <int D>
void Simulation<D>::rigid_clump_integrate() {
  max_displacement2_ = std::max(max_displacement2_, clumps.integrate(dt_s, particles, reference_position_));
}

template <int D>
void Simulation<D>::gravity_work() {
  const auto& P = particles;
  const double dt = dt_s;
  ledger.work_body_J += sum_in_blocks<double>(
      [&](std::size_t b, std::size_t e, double& s) {
        for (std::size_t i = b; i < e; ++i) s += P.mass[i] * gravity_m_s2.dot(P.velocity[i]) * dt;
      },
      [](double& total, double part) { total += part; });
}

template <int D>
void Simulation<D>::move_walls() {
  // Trapezoidal work of the wall over the step that just ended uses the forces at both its ends;
  // the force at the new position is known only at the next step, so the work is booked there.
  double travel = 0.0;
  for (auto& w : walls) {
    const Vec dw = dt_s * w.velocity_m_s;
    w.point += dw;
    w.displacement_m += dw;
    w.last_move_m = dw;
    travel = std::max(travel, dw.norm());
  }
  wall_travel_since_rebuild_ += travel;
}

template void Simulation<2>::gravity_force();
template void Simulation<2>::damp_free_spheres();
template void Simulation<2>::integrate<true, true>();
template void Simulation<2>::integrate<true, false>();
template void Simulation<2>::integrate<false, true>();
template void Simulation<2>::integrate<false, false>();
template void Simulation<2>::rigid_clump_forces();
template void Simulation<2>::rigid_clump_integrate();
template void Simulation<2>::gravity_work();
template void Simulation<2>::move_walls();
template void Simulation<3>::gravity_force();
template void Simulation<3>::damp_free_spheres();
template void Simulation<3>::integrate<true, true>();
template void Simulation<3>::integrate<true, false>();
template void Simulation<3>::integrate<false, true>();
template void Simulation<3>::integrate<false, false>();
template void Simulation<3>::rigid_clump_forces();
template void Simulation<3>::rigid_clump_integrate();
template void Simulation<3>::gravity_work();
template void Simulation<3>::move_walls();

}  // namespace kolsky
