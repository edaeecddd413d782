// The force stage: the pair law (contact_law.hpp) over the pair list, in force blocks whose order
// makes the sums independent of the thread count; 3D touching pairs on SIMD lanes (contact_batch.hpp).
#include "simulation.hpp"

#include <algorithm>
#include <cmath>

#include "contact_batch.hpp"
#include "contact_law.hpp"

namespace kolsky {

// ---------------------------------------------------------------------------------------------
// Forces

template <int D>
template <bool Bonds, bool Shear>
void Simulation<D>::contact_forces() {
  contact_block_sums_.assign(force_blocks_.count(), ContactBlock{});
  // Each pair adds to both particles, onto forces and torques that start from zero (the store starts
  // so, and integrate() leaves them so after using them); blocks in two colours keep the order of the
  // sums fixed (force_blocks.hpp). On a step the ledger samples, the blocks also add up what the
  // pairs store (pair_energy.hpp), instead of the sample reading the whole list again. A rank runs
  // its own blocks and passes the forces on the blocks at its cuts between the colours and after
  // them (rank_layout.hpp).
  const auto [first, last] = rank_blocks_;
  const auto between = [this] { pass_cut_forces(0); };
  auto run = [&]<bool Energy>() {
    if constexpr (D == 3 && Shear) {
      // The conventions the sorting of pairs reads (contact_conventions.hpp) and bonds' own values:
      // compiled out without them.
      const auto& c = interfaces.conventions();
      if (c.signed_broken_reference || c.material_new_contacts || bonds.has_own_params())
        force_blocks_.for_each_in_two_colours(first, last, [&](std::size_t b) { batched_force_block<Bonds, Energy, true>(b); }, between);
      else
        force_blocks_.for_each_in_two_colours(first, last, [&](std::size_t b) { batched_force_block<Bonds, Energy, false>(b); }, between);
    } else if (Bonds && (!bonds.plastic_stretch_m.empty() || bonds.has_own_params())) {
      force_blocks_.for_each_in_two_colours(first, last, [&](std::size_t b) { scalar_force_block<Bonds, Shear, true, Energy, true>(b); },
                                            between);
    } else if (interfaces.conventions().pairs_by_default()) {
      force_blocks_.for_each_in_two_colours(first, last, [&](std::size_t b) { scalar_force_block<Bonds, Shear, false, Energy, false>(b); },
                                            between);
    } else {
      force_blocks_.for_each_in_two_colours(first, last, [&](std::size_t b) { scalar_force_block<Bonds, Shear, false, Energy, true>(b); },
                                            between);
    }
  };
  const bool energy = pipeline.runs_at("energy_ledger", step);
  if (energy) run.template operator()<true>();
  else run.template operator()<false>();
  pass_cut_forces(1);
  share_block_sums(contact_block_sums_);
  PairEnergySum stored;
  for (const auto& acc : contact_block_sums_) {  // in block order: the same sum for any thread count
    ledger.friction_J += acc.friction_J;
    ledger.bond_release_J += acc.bond_release_J;
    ledger.plastic_J += acc.plastic_J;
    for (int k = 0; k < InterfaceTable::kMaxInterfaces * 2; ++k) broken[k] += acc.broken[k];
    stored.add(acc.stored);
  }
  if (energy) {
    pair_energy_ = stored;
    pair_energy_step_ = step;
  }
}

template <int D>
void Simulation<D>::record_break(std::int32_t pair, std::int32_t bond, FailureMode mode, ContactBlock& acc) {
  pairs.bond[pair] = PairList<D>::broken_code(bond);
  bonds.step_broken[bond] = step;
  bonds.failure[bond] = mode;
  ++acc.broken[pairs.interface_type[pair] * 2 + (static_cast<int>(mode) - 1)];
  if (mode == FailureMode::tensile && interfaces.conventions().delete_on_tensile_break) [[unlikely]] {
    // The law left no contact: the pair is a new one from now on, of a new contact's interface.
    const auto i = bonds.i[bond], j = bonds.j[bond];
    pairs.bond[pair] = PairList<D>::kNoBond;
    pairs.interface_type[pair] =
        interfaces.resolve_new_contact(particles.phase[i], particles.phase[j], particles.clump[i], particles.clump[j]);
  }
}

// The pair law of contact_law.hpp on every pair of one block's rows, one pair at a time; with
// PerBond, the bonds of yielding interfaces get their state's slots and bonds with values of their
// own are computed with them (a run without either carries none of that bookkeeping per pair).
// Without Conventions (a run of the default conventions) the law reads none of the others: 1.6-1.8 %
// of the 2D force stage (docs/performance.md).
template <int D>
template <bool Bonds, bool Shear, bool PerBond, bool Energy, bool Conventions>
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
  // U_0 is written only by a yielding bond's law, through slots derived from this pointer.
  double* __restrict u0s = bonds.initial_overlap_m.data();
  double* __restrict stretch = bonds.plastic_stretch_m.empty() ? nullptr : bonds.plastic_stretch_m.data();
  const InterfaceParams* __restrict ifaces = interfaces.params();
  const ContactParams* __restrict own = bonds.has_own_params() ? bonds.own_params.data() : nullptr;
  // Sums in locals: through the block's accumulator every store to a double array could alias them.
  double friction_J = 0.0, release_J = 0.0, plastic_J = 0.0;
  PairEnergySum stored;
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
      BondSlots slots;
      const ContactParams* params = &ifaces[piface[p]];
      if constexpr (PerBond) {
        if (stretch && b.intact) slots = {u0s + b.index, stretch + b.index};
        if (own && pbond[p] != PairList<D>::kNoBond) params = &own[b.index];
      }
      if (contact_law<D, Bonds, Shear, Conventions>(kin, *params, bonded, b.u0_m, shear[p], dt, f, ev, slots)) {
        F[j] += f.on_b;
        f_i -= f.on_b;
        if constexpr (Shear) {
          T[j] += f.torque_b;
          t_i += f.torque_a;
        }
      }
      friction_J += ev.friction_J;
      if constexpr (PerBond) plastic_J += ev.plastic_J;
      if constexpr (Bonds) {
        if (ev.broke != FailureMode::intact) [[unlikely]] {
          release_J += ev.bond_release_J;
          record_break(p, b.index, ev.broke, acc);
        }
      }
      if constexpr (Energy)
        add_pair_energy<D, Shear>((x[j] - xi).squaredNorm(), ri, r[j], Bonds ? pbond[p] : PairList<D>::kNoBond, u0s, *params,
                                  shear[p], stored);
    }
    F[i] += f_i;
    T[i] += t_i;
  }
  acc.friction_J = friction_J;
  acc.bond_release_J = release_J;
  acc.plastic_J = plastic_J;
  acc.stored = stored;
}

// 3D with shear springs: the touching pairs of one block's rows go through the law a SIMD register at a time
// (contact_batch.hpp). A row's intact bonds come first (pair_list.hpp) and are queued without a
// test; the other pairs are queued if they touch. Pairs that do not touch carry no force; only the
// spring of a contact that just separated needs the scalar law, and so does a pair whose bond
// breaks or yields this step. Options: a convention that sorts pairs otherwise (a signed broken-bond
// reference, material new contacts) or bonds with values of their own, which the lanes then read
// through a pointer per pair.
template <int D>
template <bool Bonds, bool Energy, bool Options>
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
  // U_0 is written only by a yielding bond's law, through slots derived from this pointer.
  double* __restrict u0s = bonds.initial_overlap_m.data();
  double* __restrict stretch = bonds.plastic_stretch_m.empty() ? nullptr : bonds.plastic_stretch_m.data();
  const InterfaceParams* __restrict ifaces = interfaces.params();
  const bool signed_reference = Options && interfaces.conventions().signed_broken_reference;
  const bool material_pairs = Options && interfaces.conventions().material_new_contacts;
  const ContactParams* __restrict own = Options && bonds.has_own_params() ? bonds.own_params.data() : nullptr;
  // The law's values of pair p (its bond's own, or its interface's).
  auto params_of = [&](std::int32_t p) -> const ContactParams& {
    if (Options && own && pbond[p] != PairList<D>::kNoBond) return own[pbond[p] >= 0 ? pbond[p] : PairList<D>::broken_index(pbond[p])];
    return ifaces[piface[p]];
  };
  // The j side of a row spans about one layer of cells: more streams than the hardware prefetcher
  // follows, so the x and r of the pair this many places ahead are fetched by hand (measured at
  // 200,000 spheres: 10 % faster; 8, 32 or 64 places ahead, or all six arrays, no better).
  constexpr std::int32_t kPrefetchPairs = 16;
  const std::int32_t last_pair = static_cast<std::int32_t>(pairs.size()) - 1;
  double friction_J = 0.0, release_J = 0.0, plastic_J = 0.0;
  PairEnergySum stored;
  ContactBlock& acc = contact_block_sums_[blk];
  TouchingPairQueue queue;

  auto scalar_pair = [&](std::size_t i, std::int32_t p) {
    const std::size_t j = pj[p];
    const PairKinematics<D> kin{x[i], x[j], v[i], v[j], w[i], w[j], r[i], r[j]};
    const auto b = PairList<D>::bond_state(Bonds ? pbond[p] : PairList<D>::kNoBond, u0s);
    bool bonded = b.intact;
    PairForce<D> f;
    PairEvents ev;
    const BondSlots slots = stretch && b.intact ? BondSlots{u0s + b.index, stretch + b.index} : BondSlots{};
    const ContactParams& params = params_of(p);
    if (contact_law<D, Bonds, true>(kin, params, bonded, b.u0_m, shear[p], dt, f, ev, slots)) {
      F[j] += f.on_b;
      F[i] -= f.on_b;
      T[j] += f.torque_b;
      T[i] += f.torque_a;
    }
    friction_J += ev.friction_J;
    plastic_J += ev.plastic_J;
    if (Bonds && ev.broke != FailureMode::intact) {
      release_J += ev.bond_release_J;
      record_break(p, b.index, ev.broke, acc);
    }
    if constexpr (Energy)
      add_pair_energy<D, true>((x[j] - x[i]).squaredNorm(), r[i], r[j], Bonds ? pbond[p] : PairList<D>::kNoBond, u0s, params,
                               shear[p], stored);
  };
  auto flush = [&] {
    if (queue.size() == 0) return;
    queue.compute<Bonds, Energy, Options>(v->data(), w->data(), shear->data(), ifaces, dt);
    // Each pair adds to its i side in memory, as it does to its j side. A sum in registers per row
    // would branch where the row changes, every few pairs and unpredictably: 12-14 % of the 3D force
    // stage on the peers' block (docs/performance.md).
    for (int k = 0; k < queue.size(); ++k) {
      const std::int32_t p = queue.pair(k), i = queue.i(k), j = queue.j(k);
      if (Bonds && queue.to_scalar(k)) [[unlikely]] {
        scalar_pair(i, p);  // from the spring as it was: the lanes wrote nothing
        continue;
      }
      const Vec f = queue.force_on_j(k);
      F[j] += f;
      F[i] -= f;
      T[j] += queue.torque_j(k);
      T[i] += queue.torque_i(k);
      shear[p] = queue.shear_spring(k);
      friction_J += queue.friction_J(k);
      if constexpr (Energy) queue.add_stored_energy(k, stored);
    }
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
    if constexpr (Options) queue.set_last_params(&params_of(p));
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
      const double u_ref = is_bond ? 0.0 : signed_reference ? u0 : std::max(u0, 0.0);  // broken_bond_reference
      const Vec dx = x[j] - xi;
      const double d2 = dx.squaredNorm();
      const double r_sum = ri + r[j];
      if (is_bond || d2 < (r_sum - u_ref) * (r_sum - u_ref)) {
        if (material_pairs && ifaces[piface[p]].two_materials()) [[unlikely]]
          scalar_pair(i, p);  // the lanes hold eq. 3 only (pair_stiffness.hpp)
        else
          enqueue(p, i, j, dx, d2, ri, is_bond, is_bond ? u0 : u_ref);
      } else if (shear[p].squaredNorm() > 0.0) {
        scalar_pair(i, p);  // a contact that separated: its spring is lost to friction
      }
    }
  }
  flush();
  acc.friction_J = friction_J;
  acc.bond_release_J = release_J;
  acc.plastic_J = plastic_J;
  acc.stored = stored;
}

template void Simulation<2>::record_break(std::int32_t, std::int32_t, FailureMode, ContactBlock&);
template void Simulation<2>::contact_forces<true, true>();
template void Simulation<2>::contact_forces<true, false>();
template void Simulation<2>::contact_forces<false, true>();
template void Simulation<2>::contact_forces<false, false>();
template void Simulation<3>::record_break(std::int32_t, std::int32_t, FailureMode, ContactBlock&);
template void Simulation<3>::contact_forces<true, true>();
template void Simulation<3>::contact_forces<true, false>();
template void Simulation<3>::contact_forces<false, true>();
template void Simulation<3>::contact_forces<false, false>();

}  // namespace kolsky
