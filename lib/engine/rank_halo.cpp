// The engine's side of a run split over ranks (rank_layout.hpp): the forces on the blocks at the cuts
// during the force stage, the rigid clumps' member forces to every rank, the spheres passed down
// after the leapfrog, and the whole state shared when it is read.

#include "simulation.hpp"
#include "pair_rows_record.hpp"

#include <cstring>

namespace kolsky {

namespace {

// Each rank's [begin, end) of `v` (offsets in elements) to every rank.
template <class T>
void share_by_range(RankExchange& ex, std::vector<T>& v, const std::vector<std::size_t>& element_offset) {
  std::vector<std::size_t> bytes(element_offset.size());
  for (std::size_t r = 0; r < bytes.size(); ++r) bytes[r] = element_offset[r] * sizeof(T);
  ex.share_ranges(v.data(), bytes);
}

// The spheres of block b at a cut: [begin, end), empty where there is no rank on that side.
struct CutBlock {
  std::size_t begin = 0, end = 0;
};
CutBlock cut_block(const ForceBlocks& blocks, std::size_t spheres, std::size_t b, bool rank_there) {
  const std::size_t begin = std::min(spheres, blocks.begin(b));
  return {begin, rank_there ? blocks.end(b) : begin};
}

// What `put(records, i)` writes of each sphere i of `slots` that this rank owns ([own0, own1)), to
// every rank, where `take(in, i)` reads it back: every rank calls it with the same slots.
template <class Put, class Take>
void share_own_slots(RankExchange& ex, const std::vector<std::int32_t>& slots, std::int32_t own0, std::int32_t own1, Put put,
                     Take take) {
  std::vector<char> mine;
  for (const auto i : slots)
    if (i >= own0 && i < own1) {
      append_record(mine, i);
      put(mine, i);
    }
  const std::vector<char> all = ex.gather_all(mine);
  for (const char *in = all.data(), *end = all.data() + all.size(); in < end;) {
    const auto i = take_record<std::int32_t>(in);
    take(in, i);
  }
}

}  // namespace

template <int D>
void Simulation<D>::pass_cut_forces(int colour) {
  if (!exchange) return;
  const ScopedSeconds timed(exchange_seconds_.halo);
  const auto [first, last] = rank_blocks_;
  // The cut below this rank (at its first block) and the one above (the next rank's first block),
  // as sphere ranges; empty where there is no rank.
  const auto [below0, below1] = cut_block(force_blocks_, particles.size(), first, first > 0);
  const auto [above0, above1] = cut_block(force_blocks_, particles.size(), last, last < force_blocks_.count());
  const bool below_odd = first % 2 == 1, above_odd = last % 2 == 1;
  auto& F = particles.force;
  auto& T = particles.torque;
  // send / receive: whether this rank sends the block above (up) or below (down), and receives the
  // block below (from the rank below) or above.
  auto pass = [&](bool up, bool send, bool receive) {
    const std::size_t s0 = up ? above0 : below0, s1 = send ? (up ? above1 : below1) : s0;
    const std::size_t r0 = up ? below0 : above0, r1 = receive ? (up ? below1 : above1) : r0;
    auto move = [&](auto& field) {
      using V = typename std::remove_reference_t<decltype(field)>::value_type;
      if (up) exchange->pass_up(field.data() + s0, (s1 - s0) * sizeof(V), field.data() + r0, (r1 - r0) * sizeof(V));
      else exchange->pass_down(field.data() + s0, (s1 - s0) * sizeof(V), field.data() + r0, (r1 - r0) * sizeof(V));
    };
    move(F);
    if (needs_rotation_) move(T);
  };
  // The block above, once its forces went up, is the next rank's: its forces start from zero there,
  // and here at the next step.
  auto clear_above = [&] {
    for (std::size_t i = above0; i < above1; ++i) {
      F[i] = Vec::Zero();
      T[i] = Dim<D>::zero_ang();
    }
  };
  if (colour == 0) {
    pass(true, above_odd, below_odd);     // odd cuts: summed from zero by the rank below
    pass(false, !below_odd, !above_odd);  // even cuts: their own rank's sums, for the rank below to add to
    if (above_odd) clear_above();
  } else {
    pass(true, !above_odd, !below_odd);   // even cuts: back up with the rank below's terms added
    if (!above_odd) clear_above();
  }
}

template <int D>
void Simulation<D>::pass_halo_spheres() {
  if (!exchange) return;
  const ScopedSeconds timed(exchange_seconds_.halo);
  const auto [first, last] = rank_blocks_;
  const auto [own0, own1] = cut_block(force_blocks_, particles.size(), first, first > 0);
  const auto [up0, up1] = cut_block(force_blocks_, particles.size(), last, last < force_blocks_.count());
  auto pass = [&](auto& field) {
    using T = typename std::remove_reference_t<decltype(field)>::value_type;
    exchange->pass_down(field.data() + own0, (own1 - own0) * sizeof(T), field.data() + up0, (up1 - up0) * sizeof(T));
  };
  pass(particles.position);
  pass(particles.velocity);
  if (needs_rotation_) pass(particles.angular_velocity);
}

template <int D>
void Simulation<D>::share_state() const {
  if (exchange) share_state_of(rank_cut_spheres());
}

template <int D>
void Simulation<D>::share_positions() const {
  if (!exchange) return;
  const ScopedSeconds timed(exchange_seconds_.shared_state);
  share_by_range(*exchange, const_cast<Simulation&>(*this).particles.position, rank_cut_spheres());
}

template <int D>
void Simulation<D>::share_state_of(const std::vector<std::size_t>& sphere) const {
  const ScopedSeconds timed(exchange_seconds_.shared_state);
  auto& self = const_cast<Simulation&>(*this);  // other ranks' parts only (see the declaration)
  auto& particles = self.particles;
  auto& pairs = self.pairs;
  auto& bonds = self.bonds;
  auto& walls = self.walls;
  const std::size_t R = rank_cut_.size() - 1;
  share_by_range(*exchange, particles.position, sphere);
  share_by_range(*exchange, particles.velocity, sphere);
  if (needs_rotation_) share_by_range(*exchange, particles.angular_velocity, sphere);
  if (!pairs_local_) {  // a list every rank holds whole (before its rows are made rank-local)
    std::vector<std::size_t> pair(R + 1);
    for (std::size_t r = 0; r <= R; ++r) pair[r] = static_cast<std::size_t>(pairs.row_start[sphere[r]]);
    share_by_range(*exchange, pairs.bond, pair);
    // A pair's interface changes when a tensile break deletes its contact (contact_conventions.hpp).
    if (interfaces.conventions().delete_on_tensile_break) share_by_range(*exchange, pairs.interface_type, pair);
    if (needs_shear_) share_by_range(*exchange, pairs.shear_force_N, pair);
  }
  for (auto& w : walls) {
    if (!w.shear_force_N.empty()) share_by_range(*exchange, w.shear_force_N, sphere);
    if (!w.glued.empty()) share_by_range(*exchange, w.glued, sphere);
  }
  // The bonds of this rank's rows (a bond is in the row of its sphere i): what their law changed
  // (breaks; U_0 and stretch when they yield), including bonds whose contact a break deleted.
  const bool plastic = !bonds.plastic_stretch_m.empty();
  std::vector<char> mine;
  const auto own0 = static_cast<std::int32_t>(sphere[exchange->rank()]), own1 = static_cast<std::int32_t>(sphere[exchange->rank() + 1]);
  for (std::int32_t b = 0; b < static_cast<std::int32_t>(bonds.size()); ++b) {
    if (bonds.i[b] < own0 || bonds.i[b] >= own1) continue;
    append_record(mine, b);
    append_record(mine, bonds.step_broken[b]);
    append_record(mine, bonds.failure[b]);
    if (plastic) {
      append_record(mine, bonds.initial_overlap_m[b]);
      append_record(mine, bonds.plastic_stretch_m[b]);
    }
  }
  const std::vector<char> all = exchange->gather_all(mine);
  for (const char *in = all.data(), *end = all.data() + all.size(); in < end;) {
    const auto b = take_record<std::int32_t>(in);
    bonds.step_broken[b] = take_record<std::int64_t>(in);
    bonds.failure[b] = take_record<FailureMode>(in);
    if (plastic) {
      bonds.initial_overlap_m[b] = take_record<double>(in);
      bonds.plastic_stretch_m[b] = take_record<double>(in);
    }
  }
}

template <int D>
void Simulation<D>::gather_to_first_rank() const {
  if (!pairs_local_) return;
  const ScopedSeconds timed(exchange_seconds_.shared_state);
  if (holds_own_spheres()) {
    // The ranks' own spheres are consecutive ranges in rank order.
    std::vector<char> mine(reference_position_.size() * sizeof(Vec));
    std::memcpy(mine.data(), reference_position_.data(), mine.size());
    const std::vector<char> all = exchange->gather_to_first(mine);
    if (exchange->rank() == 0) {
      first_rank_reference_.resize(particles.size());
      std::memcpy(static_cast<void*>(first_rank_reference_.data()), all.data(), all.size());
    }
  }
  const std::size_t own0 = rank_first_particle(), own1 = rank_end_particle();
  std::vector<char> mine;
  append_pair_rows(mine, pairs, own0, own1);
  const std::vector<char> all = exchange->gather_to_first(mine);
  std::vector<char>().swap(mine);
  if (exchange->rank() != 0) return;
  // One record a rank, in rank order: the ranks' rows in order are the list's.
  PairList<D>& whole = first_rank_pairs_;
  whole.row_start.assign(particles.size() + 1, 0);
  std::vector<PairRowsRecord<D>> parts;
  for (const char *in = all.data(), *end = all.data() + all.size(); in < end;) parts.emplace_back(in);
  for (const auto& part : parts)
    for (std::size_t i = part.first_row(); i < part.end_row(); ++i) whole.row_start[i + 1] = part.count(i);
  for (std::size_t i = 0; i < particles.size(); ++i) whole.row_start[i + 1] += whole.row_start[i];
  whole.resize_pairs(static_cast<std::size_t>(whole.row_start.back()));
  for (const auto& part : parts)
    part.copy_rows(part.first_row(), part.end_row(), whole, static_cast<std::size_t>(whole.row_start[part.first_row()]));
}

template <int D>
void Simulation<D>::pass_cut_sums(std::vector<double>& kn, std::vector<double>& ks) const {
  const ScopedSeconds timed(exchange_seconds_.shared_state);
  const auto [first, last] = rank_blocks_;
  const auto [below0, below1] = cut_block(force_blocks_, particles.size(), first, first > 0);
  const auto [above0, above1] = cut_block(force_blocks_, particles.size(), last, last < force_blocks_.count());
  for (auto* sums : {&kn, &ks})
    exchange->pass_up(sums->data() + above0, (above1 - above0) * sizeof(double), sums->data() + below0,
                      (below1 - below0) * sizeof(double));
}

template <int D>
void Simulation<D>::share_sphere_sums(std::vector<double>& kn, std::vector<double>& ks) const {
  const ScopedSeconds timed(exchange_seconds_.shared_state);
  const std::vector<std::size_t> sphere = rank_cut_spheres();
  share_by_range(*exchange, kn, sphere);
  share_by_range(*exchange, ks, sphere);
}

template <int D>
void Simulation<D>::share_spheres(const std::vector<std::int32_t>& slots) const {
  if (!exchange) return;
  const ScopedSeconds timed(exchange_seconds_.shared_state);
  auto& P = const_cast<Simulation&>(*this).particles;  // other ranks' spheres only (as share_state)
  share_own_slots(
      *exchange, slots, static_cast<std::int32_t>(rank_first_particle()), static_cast<std::int32_t>(rank_end_particle()),
      [&](std::vector<char>& out, std::int32_t i) {
        append_record(out, P.position[i]);
        append_record(out, P.velocity[i]);
        append_record(out, P.angular_velocity[i]);
      },
      [&](const char*& in, std::int32_t i) {
        P.position[i] = take_record<Vec>(in);
        P.velocity[i] = take_record<Vec>(in);
        P.angular_velocity[i] = take_record<Ang>(in);
      });
}

template <int D>
void Simulation<D>::share_member_forces() {
  if (!exchange) return;
  const ScopedSeconds timed(exchange_seconds_.halo);
  auto& P = particles;
  share_own_slots(
      *exchange, clumps.member_slot, static_cast<std::int32_t>(rank_first_particle()), static_cast<std::int32_t>(rank_end_particle()),
      [&](std::vector<char>& out, std::int32_t i) {
        append_record(out, P.force[i]);
        append_record(out, P.torque[i]);
      },
      [&](const char*& in, std::int32_t i) {
        P.force[i] = take_record<Vec>(in);
        P.torque[i] = take_record<Ang>(in);
      });
}

template <int D>
void Simulation<D>::drop_shared_member_forces() {
  if (!exchange) return;
  // The force stage sums onto zero on every sphere this rank does not own (rank_layout.hpp).
  for (const auto i : clumps.member_slot)
    if (!owns_sphere(static_cast<std::size_t>(i))) {
      particles.force[i] = Vec::Zero();
      particles.torque[i] = Dim<D>::zero_ang();
    }
}

template void Simulation<2>::share_member_forces();
template void Simulation<3>::share_member_forces();
template void Simulation<2>::drop_shared_member_forces();
template void Simulation<3>::drop_shared_member_forces();
template void Simulation<2>::pass_cut_forces(int);
template void Simulation<3>::pass_cut_forces(int);
template void Simulation<2>::pass_halo_spheres();
template void Simulation<3>::pass_halo_spheres();
template void Simulation<2>::share_spheres(const std::vector<std::int32_t>&) const;
template void Simulation<3>::share_spheres(const std::vector<std::int32_t>&) const;
template void Simulation<2>::gather_to_first_rank() const;
template void Simulation<3>::gather_to_first_rank() const;
template void Simulation<2>::pass_cut_sums(std::vector<double>&, std::vector<double>&) const;
template void Simulation<3>::pass_cut_sums(std::vector<double>&, std::vector<double>&) const;
template void Simulation<2>::share_sphere_sums(std::vector<double>&, std::vector<double>&) const;
template void Simulation<3>::share_sphere_sums(std::vector<double>&, std::vector<double>&) const;
template void Simulation<2>::share_state() const;
template void Simulation<3>::share_state() const;
template void Simulation<2>::share_positions() const;
template void Simulation<2>::share_state_of(const std::vector<std::size_t>&) const;
template void Simulation<3>::share_state_of(const std::vector<std::size_t>&) const;
template void Simulation<3>::share_positions() const;

}  // namespace kolsky
