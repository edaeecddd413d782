#include "simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "block_reduce.hpp"
#include "contact_batch.hpp"
#include "contact_law.hpp"
#include "damped_leapfrog.hpp"

namespace kolsky {

namespace {

// Contiguous share of [0, n) for thread t of nt: concatenating the shares in thread order gives the
// serial order, so per-thread buffers merge into a thread-count independent result.
inline void thread_range(std::size_t n, int t, int nt, std::size_t& b, std::size_t& e) {
  const std::size_t chunk = (n + nt - 1) / nt;
  b = std::min(n, chunk * t);
  e = std::min(n, b + chunk);
}

}  // namespace

template <int D>
void Simulation<D>::initialise() {
  const std::size_t n = particles.size();
  if (skin_m <= 0.0) {
    double mean_r = n ? std::accumulate(particles.radius.begin(), particles.radius.end(), 0.0) / n : 1.0;
    skin_m = 0.3 * mean_r;
  }
  broken.assign(InterfaceTable::kMaxInterfaces * 2, 0);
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
    if (w.frictional()) {
      wall_friction = true;
      w.shear_force_N.assign(n, Dim<D>::zero_shear());
    }
  }
  needs_rotation_ = needs_shear_ || wall_friction;

  seed_pairs_from_bonds();
  rebuild_pairs();
  choose_time_step();

  pipeline = Pipeline{};
  pipeline.add({"neighbours", "cell list with skin " + num(skin_m) +
                                  " m; rebuilt when a particle moved more than half the skin (measured by integrate)",
                Hook::neighbours, [this](std::int64_t) { update_neighbours(); }});
  const bool b = has_bonds();
  std::string law = std::string(b ? "bonded (tension T R^2, shear C R^2 + F_n tan mu) and " : "") +
                    (needs_shear_ ? "frictional contacts with shear springs" : "normal-only contacts (no shear stiffness)");
  if (D == 3 && needs_shear_)
    law += "; touching pairs " + std::to_string(TouchingPairQueue::kLanes) + " at a time on SIMD lanes";
  if (b && needs_shear_)
    pipeline.add({"contact_forces", law, Hook::forces, [this](std::int64_t) { contact_forces<true, true>(); }});
  else if (b)
    pipeline.add({"contact_forces", law, Hook::forces, [this](std::int64_t) { contact_forces<true, false>(); }});
  else if (needs_shear_)
    pipeline.add({"contact_forces", law, Hook::forces, [this](std::int64_t) { contact_forces<false, true>(); }});
  else
    pipeline.add({"contact_forces", law, Hook::forces, [this](std::int64_t) { contact_forces<false, false>(); }});
  if (!walls.empty()) {
    std::string names;
    for (const auto& w : walls) names += (names.empty() ? "" : ", ") + w.name;
    std::string reason = std::to_string(walls.size()) + " wall(s): " + names +
                         (wall_friction ? " (frictional)" : " (frictionless)");
    if (wall_friction)
      pipeline.add({"wall_forces", reason, Hook::forces, [this](std::int64_t) { wall_forces<true>(); }});
    else
      pipeline.add({"wall_forces", reason, Hook::forces, [this](std::int64_t) { wall_forces<false>(); }});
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
  if (damping_in_integrate_ && needs_rotation_)
    pipeline.add({"damp_and_integrate", damped, Hook::integrate, [this](std::int64_t) { integrate<true, true>(); }});
  else if (damping_in_integrate_)
    pipeline.add({"damp_and_integrate", damped, Hook::integrate, [this](std::int64_t) { integrate<true, false>(); }});
  else if (needs_rotation_)
    pipeline.add({"integrate", leapfrog, Hook::integrate, [this](std::int64_t) { integrate<false, true>(); }});
  else
    pipeline.add({"integrate", leapfrog, Hook::integrate, [this](std::int64_t) { integrate<false, false>(); }});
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

// ---------------------------------------------------------------------------------------------
// Neighbours

template <int D>
void Simulation<D>::seed_pairs_from_bonds() {
  // The first pair list holds the bonds only, in rows by i with j ascending (3D: intact ones first);
  // rebuild_pairs() merges the cell-list candidates in.
  const std::size_t n = particles.size(), nb = bonds.size();
  std::vector<std::int32_t> order(nb);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::int32_t x, std::int32_t y) {
    if (bonds.i[x] != bonds.i[y]) return bonds.i[x] < bonds.i[y];
    if constexpr (PairList<D>::kIntactBondsFirst) {
      const bool intact_x = bonds.failure[x] == FailureMode::intact, intact_y = bonds.failure[y] == FailureMode::intact;
      if (intact_x != intact_y) return intact_x;
    }
    return bonds.j[x] < bonds.j[y];
  });
  pairs.row_start.assign(n + 1, 0);
  for (std::size_t b = 0; b < nb; ++b) ++pairs.row_start[bonds.i[b] + 1];
  for (std::size_t i = 0; i < n; ++i) pairs.row_start[i + 1] += pairs.row_start[i];
  pairs.resize_pairs(nb);
  for (std::size_t s = 0; s < nb; ++s) {
    const auto b = order[s];
    pairs.j[s] = bonds.j[b];
    pairs.bond[s] = bonds.failure[b] == FailureMode::intact ? b : PairList<D>::broken_code(b);
    pairs.interface_type[s] = bonds.interface_type[b];
    pairs.shear_force_N[s] = Dim<D>::zero_shear();
  }
}

template <int D>
void Simulation<D>::update_neighbours() {
  const double max_d = std::sqrt(max_displacement2_);  // measured by the integrator
  if (2.0 * max_d > skin_m || max_d + wall_travel_since_rebuild_ > skin_m) {
    rebuild_pairs();
    const double limit = critical_dt();
    if (dt_s > limit) {
      if (!time_step.fixed_s) {
        dt_s = time_step.safety_factor * limit;  // contacts were added: keep the stated safety factor
      } else if (time_step.enforce_limit) {
        std::ostringstream m;
        m << "time step " << dt_s << " s is now above the stability limit " << limit
          << " s of the current contact network (new contacts formed at step " << step
          << "); use time_step.safety_factor instead of a fixed step, or a smaller fixed step";
        throw SimulationAborted(m.str());
      }
    }
  }
}

template <int D>
void Simulation<D>::rebuild_pairs() {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = particles.size();
  const auto& x = particles.position;
  const auto& r = particles.radius;
  const auto& clump = particles.clump;
  const bool rigid = has_rigid_clumps();
  const double r_max = n ? *std::max_element(r.begin(), r.end()) : 0.0;
  cells_.build(x, 2.0 * r_max + skin_m);

  PairList<D> old;
  std::swap(old, pairs);
  const int nt = omp_get_max_threads();
  if (static_cast<int>(row_buffers_.size()) < nt) row_buffers_.resize(nt);
  pairs.row_start.assign(n + 1, 0);
#pragma omp parallel num_threads(nt) if (n > kParallelMin)
  {
    const int t = omp_get_thread_num();
    const int threads = omp_get_num_threads();
    std::size_t b, e;
    thread_range(n, t, threads, b, e);
    RowBuffer& B = row_buffers_[t];
    B.j.clear();
    B.source.clear();
    auto& cand = B.candidates;
    // Pass 1: the new rows of this thread's particles, as (j, old pair or -1).
    for (std::size_t i = b; i < e; ++i) {
      cand.clear();
      cells_.for_each_near(i, [&](std::int32_t j) {
        if (static_cast<std::size_t>(j) <= i) return;
        if (rigid && clump[i] >= 0 && clump[i] == clump[j]) return;  // one rigid body
        const double reach = r[i] + r[j] + skin_m;
        if ((x[j] - x[i]).squaredNorm() < reach * reach) cand.push_back(j);
      });
      std::sort(cand.begin(), cand.end());
      // The old row in ascending j (a 3D row is two ascending runs, see pair_list.hpp).
      auto& old_row = B.old_row;
      old_row.clear();
      if (!old.row_start.empty())
        for (auto o = old.row_start[i]; o < old.row_start[i + 1]; ++o) old_row.push_back(o);
      if constexpr (PairList<D>::kIntactBondsFirst)
        std::sort(old_row.begin(), old_row.end(), [&](std::int32_t a, std::int32_t b) { return old.j[a] < old.j[b]; });
      // Merge with the old row: keep the state of pairs that stay; keep bonds, intact or broken, at
      // any distance (a broken bond's contact keeps its reference overlap). 3D rows take their
      // intact bonds first and the other pairs after them, each part in ascending j (pair_list.hpp).
      const std::size_t before = B.j.size();
      B.tail_j.clear();
      B.tail_source.clear();
      auto emit = [&](std::int32_t j, std::int32_t o) {
        const bool after_bonds = PairList<D>::kIntactBondsFirst && (o < 0 || old.bond[o] < 0);
        (after_bonds ? B.tail_j : B.j).push_back(j);
        (after_bonds ? B.tail_source : B.source).push_back(o);
      };
      std::size_t c = 0, k = 0;
      while (c < cand.size() || k < old_row.size()) {
        const std::int32_t jc = c < cand.size() ? cand[c] : INT32_MAX;
        const std::int32_t o = k < old_row.size() ? old_row[k] : -1;
        const std::int32_t jo = o >= 0 ? old.j[o] : INT32_MAX;
        if (jo <= jc) {
          if (jo == jc || old.bond[o] != PairList<D>::kNoBond) emit(jo, o);
          if (jo == jc) ++c;
          ++k;
        } else {
          emit(jc, -1);
          ++c;
        }
      }
      B.j.insert(B.j.end(), B.tail_j.begin(), B.tail_j.end());
      B.source.insert(B.source.end(), B.tail_source.begin(), B.tail_source.end());
      pairs.row_start[i + 1] = static_cast<std::int32_t>(B.j.size() - before);
    }
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t i = 0; i < n; ++i) pairs.row_start[i + 1] += pairs.row_start[i];
      pairs.resize_pairs(pairs.row_start[n]);
    }
    // Pass 2: write the rows in place, with the old state where the pair existed.
    std::size_t at = b < n ? pairs.row_start[b] : 0;
    for (std::size_t k = 0; k < B.j.size(); ++k, ++at) {
      const auto o = B.source[k];
      pairs.j[at] = B.j[k];
      if (o >= 0) {
        pairs.bond[at] = old.bond[o];
        pairs.interface_type[at] = old.interface_type[o];
        pairs.shear_force_N[at] = old.shear_force_N[o];
      } else {
        pairs.bond[at] = PairList<D>::kNoBond;
        pairs.shear_force_N[at] = Dim<D>::zero_shear();
      }
    }
    // Interfaces of new pairs need the row owner: resolve them per row.
    for (std::size_t i = b; i < e; ++i)
      for (auto p = pairs.row_start[i]; p < pairs.row_start[i + 1]; ++p)
        if (B.source[p - pairs.row_start[b]] < 0)
          pairs.interface_type[p] = interfaces.resolve(particles.phase[i], particles.phase[pairs.j[p]],
                                                       particles.clump[i], particles.clump[pairs.j[p]]);
    // These two hold a whole pair list's j and origin (8 bytes a pair, 32 per sphere in 3D): given
    // back, so that between rebuilds the engine holds one pair list.
    std::vector<std::int32_t>().swap(B.j);
    std::vector<std::int32_t>().swap(B.source);
  }
  build_force_blocks();

  for (auto& w : walls) {
    w.candidates.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const double gap = (x[i] - w.point).dot(w.normal) - r[i];
      if (gap < skin_m) w.candidates.push_back(static_cast<int>(i));
      else if (w.frictional()) w.shear_force_N[i] = Dim<D>::zero_shear();
    }
  }
  reference_position_ = x;
  max_displacement2_ = 0.0;
  wall_travel_since_rebuild_ = 0.0;
  ++rebuilds;
  rebuild_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <int D>
void Simulation<D>::build_force_blocks() {
  std::size_t gap = 0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    for (auto p = pairs.row_start[i]; p < pairs.row_start[i + 1]; ++p)  // 3D rows are two sorted runs
      gap = std::max(gap, static_cast<std::size_t>(pairs.j[p]) - i);
  force_blocks_.build(particles.size(), gap);
}

namespace {
template <class V>
std::size_t capacity_bytes(const V& v) {
  return v.capacity() * sizeof(typename V::value_type);
}
}  // namespace

template <int D>
std::size_t Simulation<D>::memory_bytes() const {
  const auto& P = particles;
  std::size_t b = capacity_bytes(P.position) + capacity_bytes(P.velocity) + capacity_bytes(P.angular_velocity) +
                  capacity_bytes(P.force) + capacity_bytes(P.torque) + capacity_bytes(P.radius) +
                  capacity_bytes(P.mass) + capacity_bytes(P.inv_mass) + capacity_bytes(P.inv_inertia) +
                  capacity_bytes(P.phase) + capacity_bytes(P.clump) + capacity_bytes(P.id);
  b += capacity_bytes(pairs.row_start) + capacity_bytes(pairs.j) + capacity_bytes(pairs.bond) +
       capacity_bytes(pairs.interface_type) + capacity_bytes(pairs.shear_force_N);
  b += capacity_bytes(bonds.i) + capacity_bytes(bonds.j) + capacity_bytes(bonds.interface_type) +
       capacity_bytes(bonds.initial_overlap_m) + capacity_bytes(bonds.step_broken) + capacity_bytes(bonds.failure);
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
  b += cells_.memory_bytes() + capacity_bytes(reference_position_) + capacity_bytes(contact_block_sums_) +
       capacity_bytes(broken);
  return b;
}

// ---------------------------------------------------------------------------------------------
// Time step (MODEL.md section 3)

template <int D>
void Simulation<D>::pair_stiffness_sums(std::vector<double>& kn_sum_of, std::vector<double>& ks_sum_of) const {
  // Summed in the order of a serial loop over the pairs (rows ascending), whatever the thread count.
  // A pair of force block b reaches blocks b and b + 1 only (force_blocks.hpp), and every pair of
  // block b comes before any of b + 1. So first each block adds its pairs' shares for the next
  // block's spheres, which start from zero; then each block adds the shares for its own spheres onto
  // what the block before left there.
  const std::size_t n = particles.size();
  const auto& x = particles.position;
  const auto& r = particles.radius;
  kn_sum_of.assign(n, 0.0);
  ks_sum_of.assign(n, 0.0);
  auto stiffness = [&](std::int32_t p, std::size_t i, std::size_t j, double& kn, double& nu) {
    const double rs = r[i] + r[j];
    if (pairs.bond[p] < 0 && (x[j] - x[i]).squaredNorm() >= rs * rs) return false;  // not touching
    const auto& ip = interfaces[pairs.interface_type[p]];
    kn = ip.E_c_Pa * 2.0 * r[i] * r[j] / rs;
    nu = ip.nu_c;
    return true;
  };
  const long blocks = static_cast<long>(force_blocks_.count());
#pragma omp parallel if (n > kParallelMin)
  {
#pragma omp for schedule(static)
    for (long b = 0; b < blocks; ++b)  // shares for the next block's spheres
      for (std::size_t i = force_blocks_.begin(b), end = force_blocks_.end(b); i < end; ++i)
        for (auto p = pairs.row_start[i]; p < pairs.row_start[i + 1]; ++p) {
          const std::size_t j = pairs.j[p];
          double kn, nu;
          if (j < end || !stiffness(p, i, j, kn, nu)) continue;
          kn_sum_of[j] += kn;
          ks_sum_of[j] += nu * kn;
        }
    // implicit barrier
#pragma omp for schedule(static)
    for (long b = 0; b < blocks; ++b)  // shares for the block's own spheres
      for (std::size_t i = force_blocks_.begin(b), end = force_blocks_.end(b); i < end; ++i)
        for (auto p = pairs.row_start[i]; p < pairs.row_start[i + 1]; ++p) {
          const std::size_t j = pairs.j[p];
          double kn, nu;
          if (!stiffness(p, i, j, kn, nu)) continue;
          kn_sum_of[i] += kn;
          ks_sum_of[i] += nu * kn;
          if (j < end) {
            kn_sum_of[j] += kn;
            ks_sum_of[j] += nu * kn;
          }
        }
  }
}

template <int D>
double Simulation<D>::critical_dt() const {
  // dt_i = sqrt(m_i / k_i), k_i the sum of the normal stiffnesses acting on i (bonds, touching
  // contacts, walls), and for rotation sqrt(I_i / sum K_s R^2) = sqrt(0.4 m_i / sum K_s). A particle
  // that touches nothing gets the stiffness of one contact with an equal sphere of the stiffest
  // interface, so that free particles still get a step that holds once they touch.
  const std::size_t n = particles.size();
  const auto& x = particles.position;
  const auto& r = particles.radius;
  double e_max = interfaces.max_modulus_Pa();
  for (const auto& w : walls) e_max = std::max(e_max, w.E_c_Pa);
  std::vector<double> kn_sum_of, ks_sum_of;
  pair_stiffness_sums(kn_sum_of, ks_sum_of);
  // Members of rigid clumps move with their body: the body's step replaces theirs.
  double dt_min = has_rigid_clumps() ? clumps.critical_dt(kn_sum_of, particles, e_max) : INFINITY;
  const double* im = particles.inv_mass.data();
#pragma omp parallel for reduction(min : dt_min) schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    if (im[i] == 0.0) continue;
    double kn_sum = kn_sum_of[i], ks_sum = ks_sum_of[i];
    for (const auto& w : walls)
      if ((x[i] - w.point).dot(w.normal) < r[i]) {
        kn_sum += w.E_c_Pa * 2.0 * r[i];
        ks_sum += w.nu_c * w.E_c_Pa * 2.0 * r[i];
      }
    kn_sum = std::max(kn_sum, e_max * r[i]);
    const double m = particles.mass[i];
    double dt_i = std::sqrt(m / kn_sum);
    if (needs_rotation_ && ks_sum > 0.0) dt_i = std::min(dt_i, std::sqrt(0.4 * m / ks_sum));
    dt_min = std::min(dt_min, dt_i);
  }
  return dt_min;
}

template <int D>
void Simulation<D>::choose_time_step() {
  const double limit = critical_dt();
  if (time_step.fixed_s) {
    dt_s = *time_step.fixed_s;
    if (time_step.enforce_limit && dt_s > limit) {
      std::ostringstream m;
      m << "fixed time step " << dt_s << " s is above the stability limit " << limit
        << " s (min sqrt(m/k) of the initial contact network)";
      throw std::invalid_argument(m.str());
    }
  } else {
    dt_s = time_step.safety_factor * limit;
  }
}

// ---------------------------------------------------------------------------------------------
// Forces

template <int D>
template <bool Bonds, bool Shear>
void Simulation<D>::contact_forces() {
  contact_block_sums_.assign(force_blocks_.count(), ContactBlock{});
  // Each pair adds to both particles, onto forces and torques that start from zero (the store starts
  // so, and integrate() leaves them so after using them); blocks in two colours keep the order of the
  // sums fixed (force_blocks.hpp).
  if constexpr (D == 3 && Shear)
    force_blocks_.for_each_in_two_colours([&](std::size_t b) { batched_force_block<Bonds>(b); });
  else
    force_blocks_.for_each_in_two_colours([&](std::size_t b) { scalar_force_block<Bonds, Shear>(b); });
  for (const auto& acc : contact_block_sums_) {  // in block order: the same sum for any thread count
    ledger.friction_J += acc.friction_J;
    ledger.bond_release_J += acc.bond_release_J;
    for (int k = 0; k < InterfaceTable::kMaxInterfaces * 2; ++k) broken[k] += acc.broken[k];
  }
}

template <int D>
void Simulation<D>::record_break(std::int32_t pair, std::int32_t bond, FailureMode mode, ContactBlock& acc) {
  pairs.bond[pair] = PairList<D>::broken_code(bond);
  bonds.step_broken[bond] = step;
  bonds.failure[bond] = mode;
  ++acc.broken[pairs.interface_type[pair] * 2 + (static_cast<int>(mode) - 1)];
}

// The pair law of contact_law.hpp on every pair of one block's rows, one pair at a time.
template <int D>
template <bool Bonds, bool Shear>
void Simulation<D>::scalar_force_block(std::size_t blk) {
  const auto& P = particles;
  const double dt = dt_s;
  // Raw restrict pointers: the compiler may keep them in registers (no aliasing through vectors).
  const Vec* __restrict x = P.position.data();
  const Vec* __restrict v = P.velocity.data();
  const Ang* __restrict w = P.angular_velocity.data();
  const double* __restrict r = P.radius.data();
  Vec* __restrict F = particles.force.data();
  Ang* __restrict T = particles.torque.data();
  const std::int32_t* __restrict row = pairs.row_start.data();
  const std::int32_t* __restrict pj = pairs.j.data();
  const std::int32_t* __restrict pbond = pairs.bond.data();
  const std::uint8_t* __restrict piface = pairs.interface_type.data();
  typename Dim<D>::Shear* __restrict shear = pairs.shear_force_N.data();
  const double* __restrict u0s = bonds.initial_overlap_m.data();
  const InterfaceParams* __restrict ifaces = interfaces.interfaces().data();
  // Sums in locals: through the block's accumulator every store to a double array could alias them.
  double friction_J = 0.0, release_J = 0.0;
  ContactBlock& acc = contact_block_sums_[blk];
  for (std::size_t i = force_blocks_.begin(blk), e = force_blocks_.end(blk); i < e; ++i) {
    Vec f_i = Vec::Zero();
    Ang t_i = Dim<D>::zero_ang();
    const Vec xi = x[i], vi = v[i];
    const Ang wi = w[i];
    const double ri = r[i];
    for (auto p = row[i]; p < row[i + 1]; ++p) {
      const std::size_t j = pj[p];
      const PairKinematics<D> kin{xi, x[j], vi, v[j], wi, w[j], ri, r[j]};
      const auto b = PairList<D>::bond_state(Bonds ? pbond[p] : PairList<D>::kNoBond, u0s);
      bool bonded = b.intact;
      PairForce<D> f;
      PairEvents ev;
      if (contact_law<D, Bonds, Shear>(kin, ifaces[piface[p]], bonded, b.u0_m, shear[p], dt, f, ev)) {
        F[j] += f.on_b;
        f_i -= f.on_b;
        if constexpr (Shear) {
          T[j] += f.torque_b;
          t_i += f.torque_a;
        }
      }
      friction_J += ev.friction_J;
      if constexpr (Bonds) {
        if (ev.broke != FailureMode::intact) [[unlikely]] {
          release_J += ev.bond_release_J;
          record_break(p, b.index, ev.broke, acc);
        }
      }
    }
    F[i] += f_i;
    T[i] += t_i;
  }
  acc.friction_J = friction_J;
  acc.bond_release_J = release_J;
}

// 3D with shear springs: the touching pairs of one block's rows go through the law a SIMD register at a time
// (contact_batch.hpp). A row's intact bonds come first (pair_list.hpp) and are queued without a
// test; the other pairs are queued if they touch. Pairs that do not touch carry no force; only the
// spring of a contact that just separated needs the scalar law, and so does a pair whose bond
// breaks this step.
template <int D>
template <bool Bonds>
void Simulation<D>::batched_force_block(std::size_t blk) {
  static_assert(D == 3, "the lanes hold 3-vectors");
  const auto& P = particles;
  const double dt = dt_s;
  const Vec* __restrict x = P.position.data();
  const Vec* __restrict v = P.velocity.data();
  const Ang* __restrict w = P.angular_velocity.data();
  const double* __restrict r = P.radius.data();
  Vec* __restrict F = particles.force.data();
  Ang* __restrict T = particles.torque.data();
  const std::int32_t* __restrict row = pairs.row_start.data();
  const std::int32_t* __restrict pj = pairs.j.data();
  const std::int32_t* __restrict pbond = pairs.bond.data();
  const std::uint8_t* __restrict piface = pairs.interface_type.data();
  Vec* __restrict shear = pairs.shear_force_N.data();
  const double* __restrict u0s = bonds.initial_overlap_m.data();
  const InterfaceParams* __restrict ifaces = interfaces.interfaces().data();
  // The j side of a row spans about one layer of cells: more streams than the hardware prefetcher
  // follows, so the x and r of the pair this many places ahead are fetched by hand (measured at
  // 200,000 spheres: 10 % faster; 8, 32 or 64 places ahead, or all six arrays, no better).
  constexpr std::int32_t kPrefetchPairs = 16;
  const std::int32_t last_pair = static_cast<std::int32_t>(pairs.size()) - 1;
  double friction_J = 0.0, release_J = 0.0;
  ContactBlock& acc = contact_block_sums_[blk];
  TouchingPairQueue queue;

  auto scalar_pair = [&](std::size_t i, std::int32_t p) {
    const std::size_t j = pj[p];
    const PairKinematics<D> kin{x[i], x[j], v[i], v[j], w[i], w[j], r[i], r[j]};
    const auto b = PairList<D>::bond_state(Bonds ? pbond[p] : PairList<D>::kNoBond, u0s);
    bool bonded = b.intact;
    PairForce<D> f;
    PairEvents ev;
    if (contact_law<D, Bonds, true>(kin, ifaces[piface[p]], bonded, b.u0_m, shear[p], dt, f, ev)) {
      F[j] += f.on_b;
      F[i] -= f.on_b;
      T[j] += f.torque_b;
      T[i] += f.torque_a;
    }
    friction_J += ev.friction_J;
    if (Bonds && ev.broke != FailureMode::intact) {
      release_J += ev.bond_release_J;
      record_break(p, b.index, ev.broke, acc);
    }
  };
  auto flush = [&] {
    if (queue.size() == 0) return;
    queue.compute<Bonds>(v->data(), w->data(), shear->data(), ifaces, dt);
    // The i side of consecutive pairs of one row is summed in registers, as in the scalar loop.
    std::int32_t row_i = queue.i(0);
    Vec f_i = Vec::Zero(), t_i = Vec::Zero();
    for (int k = 0; k < queue.size(); ++k) {
      const std::int32_t p = queue.pair(k), i = queue.i(k), j = queue.j(k);
      if (i != row_i) {
        F[row_i] += f_i;
        T[row_i] += t_i;
        f_i.setZero();
        t_i.setZero();
        row_i = i;
      }
      if (Bonds && queue.breaks(k)) [[unlikely]] {
        scalar_pair(i, p);  // from the spring as it was: the lanes wrote nothing
        continue;
      }
      const Vec f = queue.force_on_j(k);
      F[j] += f;
      f_i -= f;
      T[j] += queue.torque_j(k);
      t_i += queue.torque_i(k);
      shear[p] = queue.shear_spring(k);
      friction_J += queue.friction_J(k);
    }
    F[row_i] += f_i;
    T[row_i] += t_i;
    queue.clear();
  };

  auto prefetch_ahead = [&](std::int32_t p) {
    const std::int32_t ahead = pj[std::min(p + kPrefetchPairs, last_pair)];
    __builtin_prefetch(&x[ahead]);
    __builtin_prefetch(&r[ahead]);
  };
  auto enqueue = [&](std::int32_t p, std::size_t i, std::int32_t j, const Vec& dx, double d2, double ri, bool is_bond,
                     double reference_m) {
    queue.push(p, static_cast<std::int32_t>(i), j, piface[p], dx.data(), d2, ri, r[j], is_bond, reference_m);
    // The lanes read these, and the forces go there, up to a queue's worth of pairs later.
    __builtin_prefetch(&v[j]);
    __builtin_prefetch(&w[j]);
    __builtin_prefetch(&F[j], 1);
    __builtin_prefetch(&T[j], 1);
    if (queue.full()) flush();
  };

  for (std::size_t i = force_blocks_.begin(blk), e = force_blocks_.end(blk); i < e; ++i) {
    const Vec xi = x[i];
    const double ri = r[i];
    auto p = row[i];
    const auto row_end = row[i + 1];
    // The row's leading intact bonds (pair_list.hpp): always in contact, no test to sort them.
    if constexpr (Bonds)
      for (; p < row_end && pbond[p] >= 0; ++p) {
        prefetch_ahead(p);
        const std::int32_t j = pj[p];
        const Vec dx = x[j] - xi;
        enqueue(p, i, j, dx, dx.squaredNorm(), ri, true, u0s[pbond[p]]);
      }
    for (; p < row_end; ++p) {
      prefetch_ahead(p);
      // The scalar law's contact test (contact_law.hpp) sorts the pair.
      const std::int32_t j = pj[p];
      const auto b = PairList<D>::bond_state(Bonds ? pbond[p] : PairList<D>::kNoBond, u0s);
      const bool is_bond = b.intact;
      const double u0 = b.u0_m;
      const double u_ref = is_bond ? 0.0 : std::max(u0, 0.0);
      const Vec dx = x[j] - xi;
      const double d2 = dx.squaredNorm();
      const double r_sum = ri + r[j];
      if (is_bond || d2 < (r_sum - u_ref) * (r_sum - u_ref)) {
        enqueue(p, i, j, dx, d2, ri, is_bond, is_bond ? u0 : u_ref);
      } else if (shear[p].squaredNorm() > 0.0) {
        scalar_pair(i, p);  // a contact that separated: its spring is lost to friction
      }
    }
  }
  flush();
  acc.friction_J = friction_J;
  acc.bond_release_J = release_J;
}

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

template <int D>
void Simulation<D>::gravity_force() {
  const std::size_t n = particles.size();
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) particles.force[i] += particles.mass[i] * gravity_m_s2;
}

template <int D>
void Simulation<D>::damp_free_spheres() {
  // The damping pass of a specimen with rigid clumps: their members are damped with their body
  // (rigid_clump_forces), which needs the damped forces of the free spheres before integration.
  const std::size_t n = particles.size();
  auto& P = particles;
  const double a = damping_alpha, dt = dt_s;
  double* __restrict F = P.force.data()->data();  // D doubles per particle
  const double* __restrict v = P.velocity.data()->data();
  const double* __restrict im = P.inv_mass.data();
  const double* __restrict iI = P.inv_inertia.data();
  const bool rot = needs_rotation_;
  ledger.damping_J += block_sum(n, [&](std::size_t b, std::size_t e) {
    double sum = 0.0;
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
    return sum;
  });
}

// ---------------------------------------------------------------------------------------------
// Integration (leapfrog: v at half steps, x at whole steps)

template <int D>
template <bool Damped, bool Rotation>
void Simulation<D>::integrate() {
  // Leapfrog update, after Cundall damping of the same particle when Damped (the damping sum is
  // kept in the blocks of block_sum, so it is the same for any thread count). It also measures the
  // largest displacement since the last pair-list rebuild, so the neighbours stage does not read
  // every position again, and it leaves the forces and torques it has used at zero, where the next
  // force stage starts its sums (no pass of its own for that). Lanes: damped_leapfrog.hpp.
  auto& P = particles;
  if (P.size() == 0) return;
  const LeapfrogArrays arrays{P.position.data()->data(),
                              P.velocity.data()->data(),
                              P.force.data()->data(),
                              &ang_component(P.angular_velocity[0], 0),
                              &ang_component(P.torque[0], 0),
                              P.inv_mass.data(),
                              P.inv_inertia.data(),
                              reference_position_.data()->data()};
  const double dt = dt_s, alpha = damping_alpha;
  const LeapfrogSums sums = block_reduce<LeapfrogSums>(
      P.size(),
      [&](std::size_t b, std::size_t e, LeapfrogSums& out) {
        out = damped_leapfrog<D, Dim<D>::rot_dofs, Damped, Rotation>(b, e, arrays, dt, alpha);
      },
      [](LeapfrogSums& total, const LeapfrogSums& part) {
        total.damping_J += part.damping_J;
        total.max_d2 = std::max(total.max_d2, part.max_d2);
      });
  if constexpr (Damped)
    if (damping_booked_step_ != step) ledger.damping_J += sums.damping_J;  // else booked by the sample
  max_displacement2_ = sums.max_d2;
}

template <int D>
void Simulation<D>::rigid_clump_forces() {
  clumps.collect_forces(particles);
  if (damping_alpha > 0.0) ledger.damping_J += clumps.damp(damping_alpha, dt_s);
}

template <int D>
void Simulation<D>::rigid_clump_integrate() {
  max_displacement2_ = std::max(max_displacement2_, clumps.integrate(dt_s, particles, reference_position_));
}

template <int D>
void Simulation<D>::gravity_work() {
  const std::size_t n = particles.size();
  const auto& P = particles;
  const double dt = dt_s;
  ledger.work_body_J += block_sum(n, [&](std::size_t b, std::size_t e) {
    double s = 0.0;
    for (std::size_t i = b; i < e; ++i) s += P.mass[i] * gravity_m_s2.dot(P.velocity[i]) * dt;
    return s;
  });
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

// ---------------------------------------------------------------------------------------------
// Ledger sampling

template <int D>
void Simulation<D>::sample_energy() {
  const std::size_t n = particles.size();
  const auto& P = particles;
  const double dt = dt_s;
  const bool rot = needs_rotation_;
  const bool damped_here = damping_in_integrate_;
  const double alpha = damping_alpha;
  // Kinetic: 1/2 m v(n-1/2).v(n+1/2) with v(n+1/2) as the integrator will compute it. When damping
  // runs inside integrate(), this step's forces are damped here on a copy as integrate() will damp
  // them, and what that dissipates is booked now (integrate() then books nothing this step), so the
  // sample sees the ledger of the whole step. Both sums keep the blocks of block_sum.
  struct KineticAcc {
    double kinetic = 0.0, damping = 0.0;
  };
  const KineticAcc k_acc = block_reduce<KineticAcc>(
      n,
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
  struct Acc {
    double normal = 0.0, shear = 0.0, max_overlap = 0.0;
  };
  const bool shear = needs_shear_;
  Acc a = block_reduce<Acc>(
      n,
      [&](std::size_t b, std::size_t e, Acc& acc) {
        for (std::size_t i = b; i < e; ++i)
          for (auto p = pairs.row_start[i]; p < pairs.row_start[i + 1]; ++p) {
            const std::size_t j = pairs.j[p];
            const double rs = P.radius[i] + P.radius[j];
            const double overlap = rs - (P.position[j] - P.position[i]).norm();
            const auto code = pairs.bond[p];
            double u = overlap;  // overlap beyond the pair's stress-free reference
            if (code >= 0) u = overlap - bonds.initial_overlap_m[code];
            else if (code != PairList<D>::kNoBond)
              u = overlap - std::max(0.0, bonds.initial_overlap_m[PairList<D>::broken_index(code)]);
            if (code < 0 && u <= 0.0) continue;
            const auto& ip = interfaces[pairs.interface_type[p]];
            const double kn = ip.E_c_Pa * 2.0 * P.radius[i] * P.radius[j] / rs;
            acc.normal += 0.5 * kn * u * u;
            if (shear && ip.nu_c > 0.0) acc.shear += 0.5 * Dim<D>::norm2(pairs.shear_force_N[p]) / (ip.nu_c * kn);
            acc.max_overlap = std::max(acc.max_overlap, u / std::min(P.radius[i], P.radius[j]));
          }
      },
      [](Acc& t, const Acc& p) {
        t.normal += p.normal;
        t.shear += p.shear;
        t.max_overlap = std::max(t.max_overlap, p.max_overlap);
      });
  for (const auto& w : walls) {
    for (int i : w.candidates) {
      const double r = P.radius[i];
      const double overlap = r - (P.position[i] - w.point).dot(w.normal);
      if (overlap <= 0.0) continue;
      const double kn = 2.0 * w.E_c_Pa * r;
      a.normal += 0.5 * kn * overlap * overlap;
      if (w.frictional()) a.shear += 0.5 * Dim<D>::norm2(w.shear_force_N[i]) / (w.nu_c * kn);
      a.max_overlap = std::max(a.max_overlap, overlap / r);
    }
  }
  ledger.elastic_normal_J = a.normal;
  ledger.elastic_shear_J = a.shear;
  max_overlap_ratio = a.max_overlap;
  if (!ledger.has_initial) {
    ledger.initial_J = ledger.kinetic_J + a.normal + a.shear;
    ledger.has_initial = true;
  }
  ledger.sampled_error = ledger.relative_error();
  ledger.sampled_step = step;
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
