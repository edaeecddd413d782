// The step pipeline assembled from the scene (initialise), the step, and what the engine holds.
#include "simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "contact_batch.hpp"     // the lanes --explain names
#include "damped_leapfrog.hpp"
#include "effect_flags.hpp"

namespace kolsky {

template <int D>
void Simulation<D>::initialise() {
  const std::size_t n = particles.size();
  skin_chosen_ = skin_m <= 0.0 && SkinRule::kChooses<D>;
  if (skin_m <= 0.0) {
    const double mean_r = n ? std::accumulate(particles.radius.begin(), particles.radius.end(), 0.0) / n : 1.0;
    skin_m = 0.3 * mean_r;
    skin_rule_.mean_radius_m = mean_r;
  }
  least_skin_m_ = most_skin_m_ = skin_m;
  broken.assign(InterfaceTable::kMaxInterfaces * 2, 0);
  bonds.plastic_stretch_m.clear();
  bonds.as_built_overlap_m.clear();
  for (const auto& ip : interfaces.interfaces())
    if (ip.yields()) {
      bonds.plastic_stretch_m.assign(bonds.size(), 0.0);
      bonds.as_built_overlap_m = bonds.initial_overlap_m;
    }
  bonds.shrink_to_fit();
  if (mass_scale != 1.0) {
    for (std::size_t i = 0; i < n; ++i) {
      particles.mass[i] *= mass_scale;
      particles.inv_mass[i] /= mass_scale;
      particles.inv_inertia[i] /= mass_scale;
    }
  }
  if (interfaces.clumps_rigid()) {
    std::vector<double> density;
    for (const auto& ph : interfaces.phases()) density.push_back(ph.density_kg_m3 * mass_scale);
    clumps.build(particles, density);
    for (std::size_t b = 0; b < bonds.size(); ++b)
      if (particles.clump[bonds.i[b]] >= 0 && particles.clump[bonds.i[b]] == particles.clump[bonds.j[b]])
        throw std::invalid_argument("bond " + std::to_string(b) + " joins two spheres of rigid clump " +
                                    std::to_string(particles.clump[bonds.i[b]]) +
                                    "; a rigid clump has no bonds inside it");
  }

  // Shear springs exist if any interface (or wall) has K_s > 0 and either bonds (which carry shear
  // up to C R^2) or friction; rotations are driven only by shear forces.
  needs_shear_ = false;
  for (const auto& ip : interfaces.interfaces())
    if (ip.nu_c > 0.0 && (has_bonds() || ip.tan_mu > 0.0)) needs_shear_ = true;
  bool wall_friction = false;
  for (auto& w : walls) {
    w.sphere_modulus_by_phase_Pa.clear();
    if (interfaces.conventions().material_walls)
      for (std::size_t ph = 0; ph < interfaces.phases().size(); ++ph)
        w.sphere_modulus_by_phase_Pa.push_back(interfaces.material(static_cast<std::uint8_t>(ph)).E_c_Pa);
    if (w.frictional()) {
      wall_friction = true;
      w.shear_force_N.assign(n, Dim<D>::zero_shear());
    }
  }
  needs_rotation_ = needs_shear_ || wall_friction;

  pairs_local_ = false;
  seed_pairs_from_bonds();
  rebuild_pairs();
  choose_time_step();
  keep_own_rows();  // split over ranks: from here on each rank holds its own rows

  pipeline = Pipeline{};
  pipeline.add({"neighbours", "cell list with skin " + num(skin_m) +
                                  (skin_chosen_ ? " m at first, chosen again at every rebuild from the motion and the pairs that do not touch"
                                                : " m") +
                                  "; rebuilt when a particle moved more than half the skin (measured by integrate)",
                Hook::neighbours, [this](std::int64_t) { update_neighbours(); }});
  const bool b = has_bonds();
  std::string law = std::string(b ? "bonded (tension T R^2, shear C R^2 + F_n tan mu) and " : "") +
                    (needs_shear_ ? "frictional contacts with shear springs" : "normal-only contacts (no shear stiffness)");
  if (D == 3 && needs_shear_)
    law += "; touching pairs " + std::to_string(TouchingPairQueue::kLanes) + " at a time on SIMD lanes";
  law += "; [contacts] " + interfaces.conventions().text();
  if (bonds.has_own_params()) law += "; each bond's own values (its bond list's), read per bond";
  if (exchange)
    law += "; split over " + std::to_string(exchange->size()) + " ranks, " + std::to_string(rank_blocks_.last - rank_blocks_.first) +
           " of the " + std::to_string(force_blocks_.count()) + " force blocks here (the forces on a cut's block pass between the colours)";
  pipeline.add({"contact_forces", law, Hook::forces, with_flags([this]<bool Bonds, bool Shear>() -> StageRun {
                  return [this](std::int64_t) { contact_forces<Bonds, Shear>(); };
                }, b, needs_shear_)});
  if (!walls.empty()) {
    std::string names;
    for (const auto& w : walls) names += (names.empty() ? "" : ", ") + w.name;
    std::string reason = std::to_string(walls.size()) + " wall(s): " + names +
                         (wall_friction ? " (frictional)" : " (frictionless)");
    pipeline.add({"wall_forces", reason, Hook::forces, with_flags([this]<bool Friction>() -> StageRun {
                    return [this](std::int64_t) { wall_forces<Friction>(); };
                  }, wall_friction)});
  }
  const bool gravity = gravity_m_s2.squaredNorm() > 0.0;
  if (gravity)
    pipeline.add({"gravity", "gravity is set", Hook::after_forces, [this](std::int64_t) { gravity_force(); }});
  else
    pipeline.skip("gravity", "no gravity set");
  const bool rigid = has_rigid_clumps();
  // Damping is per particle, like the leapfrog after it: without rigid clumps (whose bodies collect
  // the damped member forces in between) both run in one pass, which reads and writes the forces,
  // velocities and masses once instead of twice. The ledger's kinetic sample then damps its own copy.
  damping_in_integrate_ = damping_alpha > 0.0 && !rigid;
  if (damping_alpha > 0.0 && rigid)
    pipeline.add({"cundall_damping", "alpha_d = " + num(damping_alpha) + " (eq. 7), on free spheres", Hook::damping,
                  [this](std::int64_t) { damp_free_spheres(); }});
  else if (damping_alpha == 0.0)
    pipeline.skip("cundall_damping", "alpha_d = 0");
  if (rigid) {
    pipeline.add({"rigid_clump_forces",
                  std::to_string(clumps.size()) + " rigid clumps (" + std::to_string(clumps.member_count()) +
                      " member spheres): member forces and moments onto the bodies" +
                      (damping_alpha > 0.0 ? ", damped per body DOF" : ""),
                  Hook::damping, [this](std::int64_t) { rigid_clump_forces(); }});
  } else {
    pipeline.skip("rigid_clumps", "no rigid clumps in the specimen");
  }
  if (mass_scale == 1.0) pipeline.skip("mass scaling", "factor 1 (costs nothing either way: masses are scaled once)");
  if (!b) pipeline.skip("bond breakage", "no bonds in the specimen");
  if (!needs_shear_) pipeline.skip("shear springs", "no interface with nu_c > 0 and (bonds or friction)");
  if (!needs_rotation_) pipeline.skip("rotation", "no shear forces, so no torques");
  if (walls.empty()) pipeline.skip("wall_forces", "no walls");
  pipeline.add({"energy_ledger", "kinetic and elastic energy for the ledger and the watchdog", Hook::sample,
                [this](std::int64_t) { sample_energy(); }, sample_every});
  const std::string leapfrog = (needs_rotation_ ? std::string("leapfrog, translation and rotation")
                                                : std::string("leapfrog, translation only (no shear forces, so no torques)")) +
                               ", " + std::to_string(kLeapfrogLanes) + " degrees of freedom at a time on SIMD lanes";
  const std::string damped = "Cundall damping alpha_d = " + num(damping_alpha) + " (eq. 7) and " + leapfrog +
                             ", in one pass over the particles";
  pipeline.add({damping_in_integrate_ ? "damp_and_integrate" : "integrate", damping_in_integrate_ ? damped : leapfrog,
                Hook::integrate, with_flags([this]<bool Damped, bool Rotation>() -> StageRun {
                  return [this](std::int64_t) { integrate<Damped, Rotation>(); };
                }, damping_in_integrate_, needs_rotation_)});
  if (rigid)
    pipeline.add({"rigid_clump_integrate", "leapfrog of the bodies (3D: quaternions), members placed with them",
                  Hook::integrate, [this](std::int64_t) { rigid_clump_integrate(); }});
  if (gravity)
    pipeline.add({"gravity_work", "work of gravity for the ledger", Hook::after_integrate,
                  [this](std::int64_t) { gravity_work(); }});
  if (!walls.empty())
    pipeline.add({"move_walls", "walls move with their prescribed velocity", Hook::after_integrate,
                  [this](std::int64_t) { move_walls(); }});
}

template <int D>
void Simulation<D>::advance() {
  pipeline.run_step(step);
  ++step;
  time_s += dt_s;
}

namespace {
template <class V>
std::size_t capacity_bytes(const V& v) {
  return v.capacity() * sizeof(typename V::value_type);
}
// A vector whose first `touched` elements were ever written: the pages of the rest are not resident.
template <class V>
std::size_t touched_bytes(const V& v, std::size_t touched) {
  return std::min(v.capacity(), touched) * sizeof(typename V::value_type);
}
}  // namespace

template <int D>
std::size_t Simulation<D>::memory_bytes() const {
  const auto& P = particles;
  // Split over ranks, only the rank's window of the forces and torques is resident (resident_pages.hpp).
  const std::size_t forces_resident = holds_own_spheres() ? rank_forces_end() - rank_first_particle() : P.force.capacity();
  std::size_t b = capacity_bytes(P.position) + capacity_bytes(P.velocity) + capacity_bytes(P.angular_velocity) +
                  forces_resident * (sizeof(Vec) + sizeof(Ang)) + capacity_bytes(P.radius) +
                  capacity_bytes(P.mass) + capacity_bytes(P.inv_mass) + capacity_bytes(P.inv_inertia) +
                  capacity_bytes(P.phase) + capacity_bytes(P.clump) + capacity_bytes(P.id);
  const std::size_t pair_slots = std::max(pairs_touched_, pairs.size());
  b += capacity_bytes(pairs.row_start) + touched_bytes(pairs.j, pair_slots) + touched_bytes(pairs.bond, pair_slots) +
       touched_bytes(pairs.interface_type, pair_slots) + touched_bytes(pairs.shear_force_N, pair_slots);
  b += capacity_bytes(bonds.i) + capacity_bytes(bonds.j) + capacity_bytes(bonds.interface_type) +
       capacity_bytes(bonds.initial_overlap_m) + capacity_bytes(bonds.step_broken) + capacity_bytes(bonds.failure) +
       capacity_bytes(bonds.own_params) + capacity_bytes(bonds.plastic_stretch_m) + capacity_bytes(bonds.as_built_overlap_m);
  for (const auto& w : walls) b += capacity_bytes(w.candidates) + capacity_bytes(w.shear_force_N);
  for (const auto& B : row_buffers_)
    b += capacity_bytes(B.j) + capacity_bytes(B.source) + capacity_bytes(B.candidates) + capacity_bytes(B.old_row) +
         capacity_bytes(B.tail_j) + capacity_bytes(B.tail_source);
  const auto& C = clumps;
  b += capacity_bytes(C.clump_id) + capacity_bytes(C.mass_kg) + capacity_bytes(C.inv_mass) +
       capacity_bytes(C.inertia) + capacity_bytes(C.centre_m) + capacity_bytes(C.velocity) + capacity_bytes(C.force) +
       capacity_bytes(C.torque) + capacity_bytes(C.orientation) + capacity_bytes(C.angular_velocity) +
       capacity_bytes(C.angular_momentum_3d) + capacity_bytes(C.overlap_volume_m3) + capacity_bytes(C.member_start) +
       capacity_bytes(C.member_slot) + capacity_bytes(C.member_offset_body);
  b += capacity_bytes(reference_position_) + capacity_bytes(contact_block_sums_) +
       capacity_bytes(broken);
  return b;
}

template <int D>
std::string Simulation<D>::describe_instability(const std::string& what) const {
  std::ostringstream m;
  const double limit = critical_dt();
  m << what << " at step " << step << " (t = " << time_s << " s). ";
  if (dt_s > limit)
    m << "Likely cause: the time step " << dt_s << " s is above the stability limit " << limit
      << " s of the current contacts; lower time_step.safety_factor or the fixed step.";
  else if (max_overlap_ratio > overlap_limit)
    m << "Likely cause: overlaps of " << max_overlap_ratio
      << " radii (loading too fast for the contact stiffness, or a specimen built with large overlaps).";
  else
    m << "Likely cause: time step " << dt_s << " s at " << dt_s / limit
      << " of the stability limit; try a smaller time_step.safety_factor.";
  return m.str();
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace kolsky
