#pragma once
// Particle store: structure of arrays, one array per field (as LAMMPS keeps its atoms).
// Index i is the particle's slot in memory (spatially sorted); id[i] is its number in the
// specimen as built or imported, used in every output.
#include <cmath>
#include <cstdint>
#include <vector>

#include "dimension.hpp"

namespace kolsky {

template <int D>
struct ParticleStore {
  using Vec = typename Dim<D>::Vec;
  using Ang = typename Dim<D>::Ang;

  std::vector<Vec> position;
  std::vector<Vec> velocity;  // at the half step n+1/2 (leapfrog)
  std::vector<Ang> angular_velocity;
  std::vector<Vec> force;
  std::vector<Ang> torque;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inv_mass;
  std::vector<double> inv_inertia;
  std::vector<std::uint8_t> phase;
  std::vector<std::int32_t> clump;  // -1: not part of a clump
  std::vector<std::int32_t> id;

  std::size_t size() const { return position.size(); }

  void resize(std::size_t n) {
    position.assign(n, Vec::Zero());
    velocity.assign(n, Vec::Zero());
    angular_velocity.assign(n, Dim<D>::zero_ang());
    force.assign(n, Vec::Zero());
    torque.assign(n, Dim<D>::zero_ang());
    radius.assign(n, 0.0);
    mass.assign(n, 0.0);
    inv_mass.assign(n, 0.0);
    inv_inertia.assign(n, 0.0);
    phase.assign(n, 0);
    clump.assign(n, -1);
    id.assign(n, 0);
  }

  // The store made of the given slots, in the given order (a permutation, or a subset).
  ParticleStore select(const std::vector<std::int32_t>& slots) const {
    ParticleStore q;
    q.resize(slots.size());
    for (std::size_t s = 0; s < slots.size(); ++s) {
      const auto o = static_cast<std::size_t>(slots[s]);
      q.position[s] = position[o];
      q.velocity[s] = velocity[o];
      q.angular_velocity[s] = angular_velocity[o];
      q.force[s] = force[o];
      q.torque[s] = torque[o];
      q.radius[s] = radius[o];
      q.mass[s] = mass[o];
      q.inv_mass[s] = inv_mass[o];
      q.inv_inertia[s] = inv_inertia[o];
      q.phase[s] = phase[o];
      q.clump[s] = clump[o];
      q.id[s] = id[o];
    }
    return q;
  }

  // Keeps the given slots, in the given order (a permutation, or a subset): as select(), in place,
  // one array at a time, so that a store of millions of spheres is never held twice.
  void take(const std::vector<std::int32_t>& slots) {
    auto take_one = [&](auto& v) {
      std::remove_reference_t<decltype(v)> kept(slots.size());
      for (std::size_t s = 0; s < slots.size(); ++s) kept[s] = v[static_cast<std::size_t>(slots[s])];
      v.swap(kept);
    };
    take_one(position);
    take_one(velocity);
    take_one(angular_velocity);
    take_one(force);
    take_one(torque);
    take_one(radius);
    take_one(mass);
    take_one(inv_mass);
    take_one(inv_inertia);
    take_one(phase);
    take_one(clump);
    take_one(id);
  }

  // docs/model.md section 1: m = rho 4/3 pi R^3 and I = 2/5 m R^2, in 2D too.
  void set_sphere_mass(std::size_t i, double density_kg_m3) {
    const double r = radius[i];
    mass[i] = density_kg_m3 * 4.0 / 3.0 * M_PI * r * r * r;
    inv_mass[i] = 1.0 / mass[i];
    inv_inertia[i] = 1.0 / (0.4 * mass[i] * r * r);
  }
};

// Mean sphere diameter and mean particle density (mass / sphere volume, masses as scaled) of a
// specimen: the grain size and density of its inertial number.
template <int D>
void grain_size_and_density(const ParticleStore<D>& p, double& diameter_m, double& density_kg_m3) {
  double r_sum = 0.0, mass = 0.0, volume = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    r_sum += p.radius[i];
    mass += p.mass[i];
    volume += 4.0 / 3.0 * M_PI * p.radius[i] * p.radius[i] * p.radius[i];
  }
  diameter_m = p.size() ? 2.0 * r_sum / static_cast<double>(p.size()) : 0.0;
  density_kg_m3 = volume > 0.0 ? mass / volume : 0.0;
}

}  // namespace kolsky
