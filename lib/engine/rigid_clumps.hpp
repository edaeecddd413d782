#pragma once
// Rigid clumps (aggregates = "rigid"): every clump id in the particle store becomes one rigid
// body made of its member spheres. The contact stages compute forces on the member spheres as usual;
// this stage sums them (with their moments about the body's centre) onto the body, integrates the
// body, and places the members where the body carries them. Members are marked by inv_mass = 0, so
// the sphere integrator and damping leave them alone and no pair inside one clump is ever made.
//
// Translation is leapfrog, as for spheres. Rotation in 3D integrates the world angular momentum L at
// half steps (exact for zero torque) and the orientation quaternion with two exponential-map
// rotations, q(n+1/2) predicted from L(n) and q(n+1) = exp(dt w(n+1/2)) q(n) (second order, unit
// length by construction; compare Omelyan's and YADE's aspherical integrators).
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "dimension.hpp"
#include "particles.hpp"

namespace kolsky {

template <int D> struct BodyRotation;
template <> struct BodyRotation<2> {
  using Orientation = double;  // angle about z
  using Inertia = double;      // I_zz about the centre
};
template <> struct BodyRotation<3> {
  using Orientation = Eigen::Quaterniond;  // body frame (principal axes) -> world
  using Inertia = Eigen::Vector3d;         // principal moments
};

template <int D>
class RigidClumps {
 public:
  using Vec = typename Dim<D>::Vec;
  using Ang = typename Dim<D>::Ang;
  using Orientation = typename BodyRotation<D>::Orientation;
  using Inertia = typename BodyRotation<D>::Inertia;

  // Makes one body of every clump id >= 0: mass properties of the union of its spheres (phase
  // densities; one density per clump), momentum of the members kept. Marks the members.
  void build(ParticleStore<D>& P, const std::vector<double>& density_of_phase);
  std::size_t size() const { return mass_kg.size(); }
  std::size_t member_count() const { return member_slot.size(); }

  // Sets a body's velocity and angular velocity (world frame) and its members' with it.
  void set_motion(std::size_t body, const Vec& v, const Ang& w, ParticleStore<D>& P);
  // Sum of member forces and moments about the centre, onto the bodies.
  void collect_forces(const ParticleStore<D>& P);
  // Cundall damping of each body degree of freedom (eq. 7, as for spheres); returns the energy it took.
  double damp(double alpha, double dt);
  // One leapfrog step of every body, members placed after it; returns the largest squared member
  // displacement from `reference` (the neighbour list's positions at its last rebuild).
  double integrate(double dt, ParticleStore<D>& P, const std::vector<Vec>& reference);
  // 1/2 v(n-1/2).M v(n+1/2) + the rotational counterpart, like the sphere ledger.
  double kinetic_energy(double dt) const;
  Vec linear_momentum() const;
  Ang angular_momentum_about_origin() const;  // L_body + c x M v
  // Stable step of the bodies for the summed member stiffness (docs/model.md section 3 for a rigid body):
  // 1 / sqrt(sum k / M + sum k |x_i - c|^2 / I_min); at least one contact of stiffness
  // k_floor_per_radius * r (the free-sphere rule of Simulation::critical_dt).
  double critical_dt(const std::vector<double>& kn_sum_of_particle, const ParticleStore<D>& P,
                     double k_floor_per_radius) const;

  // Bodies, structure of arrays. Velocities and angular velocities at half steps.
  std::vector<std::int32_t> clump_id;
  std::vector<double> mass_kg, inv_mass;
  std::vector<Inertia> inertia;  // 2D: I_zz; 3D: principal moments
  std::vector<Vec> centre_m, velocity, force;
  std::vector<Ang> torque;
  std::vector<Orientation> orientation;
  std::vector<Ang> angular_velocity;                 // world frame
  std::vector<Eigen::Vector3d> angular_momentum_3d;  // 3D: world frame, the integrated quantity
  std::vector<double> overlap_volume_m3;
  // Members: slots of body b are member_slot[member_start[b] .. member_start[b+1]).
  std::vector<std::int32_t> member_start, member_slot;
  std::vector<Vec> member_offset_body;  // member centre in the body frame

 private:
  Ang world_angular_velocity(std::size_t b, const Orientation& q, const Ang& L) const;
  void place_members(std::size_t b, ParticleStore<D>& P) const;
};

extern template class RigidClumps<2>;
extern template class RigidClumps<3>;

}  // namespace kolsky
