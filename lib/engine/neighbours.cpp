// Neighbours: the pair list seeded with the bonds, rebuilt from the cell list when a particle moved
// half the skin (keeping the state of pairs that stay), the force blocks and the walls' candidates.
#include "simulation.hpp"
#include "pair_remap.hpp"
#include "pair_rows_record.hpp"
#include "resident_pages.hpp"
#include "wall_shape.hpp"

#include <omp.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>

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
  // A pair comes into reach when its spheres close the gap together, or a sphere and a wall.
  const double closing = std::max(2.0 * max_d, max_d + wall_travel_since_rebuild_);
  bool rebuild = closing > skin_m;
  if (skin_chosen_) {
    // The skin for the next list (skin_rule.hpp); before the criterion is reached, a list is
    // replaced early by one of a much smaller skin (the motion is slower than the skin was made for).
    const std::int64_t steps = step - last_rebuild_step_;
    const bool judge = rebuild || (steps >= SkinRule::kJudgeEvery && steps % SkinRule::kJudgeEvery == 0);
    if (judge) {
      const double s = skin_rule_.balanced(skin_m, closing, steps, particles.size(), gap_pairs_);
      if (rebuild || s * SkinRule::kEarlyShrink < skin_m) {
        rebuild = true;
        skin_m = s;
        least_skin_m_ = std::min(least_skin_m_, s);
        most_skin_m_ = std::max(most_skin_m_, s);
      }
    }
  }
  if (rebuild) {
    share_positions();  // split over ranks: every rank searches its own rows among every sphere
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
  // Needed only here: built for each rebuild and given back after it, like the rows' scratch.
  CellList<D> cells;
  cells.build(x, 2.0 * r_max + skin_m);

  // The merge reads the old rows; the fields are then rewritten into the new rows in place
  // (pair_remap.hpp), so a rebuild holds one pair list and, per new pair, its j and origin.
  PairList<D>& old = pairs;
  const int nt = omp_get_max_threads();
  if (static_cast<int>(row_buffers_.size()) < nt) row_buffers_.resize(nt);
  std::vector<std::int32_t> new_start(n + 1, 0);
  // Split over ranks, once the blocks are cut: each rank merges the rows of its own spheres (by the
  // last rebuild's cut), the only rows it holds; the new cut may then move rows between ranks.
  const bool divided = pairs_local_;
  const std::size_t row0 = divided ? rank_first_particle() : 0, row1 = divided ? rank_end_particle() : n;
  int threads_used = 1;
  std::size_t gap = 0;  // the largest j - i of the rows merged here
  std::int64_t apart = 0;  // the listed pairs that do not touch (what the skin costs: skin_rule.hpp)
#pragma omp parallel num_threads(nt) if (row1 - row0 > kParallelMin) reduction(max : gap) reduction(+ : apart)
  {
    const int t = omp_get_thread_num();
    const int threads = omp_get_num_threads();
    std::size_t b, e;
    thread_range(row1 - row0, t, threads, b, e);
    b += row0;
    e += row0;
    RowBuffer& B = row_buffers_[t];
    B.j.clear();
    B.source.clear();
    auto& cand = B.candidates;
    // The new rows of this thread's particles, as (j, old pair or -1).
    for (std::size_t i = b; i < e; ++i) {
      cand.clear();
      cells.for_each_near(i, [&](std::int32_t j) {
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
        const bool bond = o >= 0 && old.bond[o] != PairList<D>::kNoBond;
        if (!bond) {  // in the list for the skin alone, unless it touches
          const double r_sum = r[i] + r[j];
          apart += (x[j] - x[i]).squaredNorm() >= r_sum * r_sum;
        }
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
      new_start[i + 1] = static_cast<std::int32_t>(B.j.size() - before);
      for (std::size_t k = before; k < B.j.size(); ++k) gap = std::max(gap, static_cast<std::size_t>(B.j[k]) - i);
    }
    if (t == 0) threads_used = threads;
  }
  // Divided: the whole list's row starts, for the new cut (this rank's new_start keeps its own rows).
  const std::vector<std::int32_t> all_starts = divided ? gather_row_starts(row0, row1, new_start) : std::vector<std::int32_t>{};
  for (std::size_t i = 0; i < n; ++i) new_start[i + 1] += new_start[i];
  std::vector<RowSegment> segments(threads_used);
  for (int t = 0; t < threads_used; ++t) {
    thread_range(row1 - row0, t, threads_used, segments[t].row_begin, segments[t].row_end);
    segments[t].row_begin += row0;
    segments[t].row_end += row0;
    segments[t].source = row_buffers_[t].source.data();
  }
  // j: the old values were read by the merge only.
  const std::size_t total = new_start[n];
  if (total > pairs.j.capacity()) std::vector<std::int32_t>().swap(pairs.j);  // not copied when it grows
  reserve_with_growth_room(pairs.j, total);
  pairs.j.resize(total);
#pragma omp parallel for num_threads(threads_used) schedule(static, 1) if (threads_used > 1)
  for (int t = 0; t < threads_used; ++t) {
    auto& Bj = row_buffers_[t].j;
    std::copy(Bj.begin(), Bj.end(), pairs.j.begin() + new_start[segments[t].row_begin]);
    std::vector<std::int32_t>().swap(Bj);
  }
  const std::span<const std::int32_t> from(pairs.row_start), to(new_start);
  pairs_touched_ = std::max({pairs_touched_, total, from.empty() ? std::size_t{0} : static_cast<std::size_t>(from.back())});
  remap_rows_in_place(pairs.bond, from, to, segments, [](std::size_t, std::size_t) { return PairList<D>::kNoBond; });
  remap_rows_in_place(pairs.interface_type, from, to, segments, [&](std::size_t i, std::size_t p) {
    const auto j = pairs.j[p];
    return interfaces.resolve_new_contact(particles.phase[i], particles.phase[j], particles.clump[i], particles.clump[j]);
  });
  remap_rows_in_place(pairs.shear_force_N, from, to, segments,
                      [](std::size_t, std::size_t) { return Dim<D>::zero_shear(); });
  pairs.row_start.swap(new_start);
  // The origins are as large as the pair list (4 bytes a pair): given back, so that between
  // rebuilds the engine holds one pair list.
  for (int t = 0; t < threads_used; ++t) std::vector<std::int32_t>().swap(row_buffers_[t].source);
  if (divided) {
    const std::vector<std::size_t> cut_before = rank_cut_spheres();
    const std::size_t block_before = force_blocks_.end(0);
    cut_blocks(static_cast<std::size_t>(exchange->max(static_cast<double>(gap))), all_starts);
    // The blocks' size follows the largest gap, the cut the work: either may move a cut.
    const bool moved = rank_cut_spheres() != cut_before;
    if (moved) ++cut_moves_;
    // Spheres and rows that change hands, or a longer block above a cut (whose velocities and spins
    // the halo passed only for the old one): every rank's state first, from the ranks that held it.
    if (moved || force_blocks_.end(0) != block_before) share_state_of(cut_before);
    move_rows_to_owners(row0, row1);
  } else {
    build_force_blocks();
  }

  for (auto& w : walls) {
    w.candidates.clear();
    with_wall_shape(w, [&]<class Surface>() {
      Vec normal;
      for (std::size_t i = 0; i < n; ++i) {
        const double gap = Surface::distance(w, x[i], normal) - r[i] - w.bedding(i);
        if ((gap < skin_m || w.is_glued(i)) && (w.passes.empty() || !w.passes[i])) w.candidates.push_back(static_cast<int>(i));
        else if (w.frictional()) w.shear_force_N[i] = Dim<D>::zero_shear();
      }
    });
  }
  reset_reference_positions();
  max_displacement2_ = 0.0;
  wall_travel_since_rebuild_ = 0.0;
  gap_pairs_ = divided ? sum_over_ranks(apart) : apart;
  last_rebuild_step_ = step;
  ++rebuilds;
  rebuild_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <int D>
std::vector<std::int32_t> Simulation<D>::gather_row_starts(std::size_t row0, std::size_t row1,
                                                           const std::vector<std::int32_t>& new_start) const {
  const ScopedSeconds timed(exchange_seconds_.shared_state);
  // The ranks' rows are consecutive ranges in rank order: their counts, gathered, are the rows in order.
  std::vector<char> mine((row1 - row0) * sizeof(std::int32_t));
  std::memcpy(mine.data(), new_start.data() + row0 + 1, mine.size());
  const std::vector<char> all = exchange->gather_all(mine);
  std::vector<std::int32_t> starts(particles.size() + 1, 0);
  std::memcpy(starts.data() + 1, all.data(), all.size());
  for (std::size_t i = 0; i < particles.size(); ++i) starts[i + 1] += starts[i];
  return starts;
}

template <int D>
void Simulation<D>::move_rows_to_owners(std::size_t row0, std::size_t row1) {
  const ScopedSeconds timed(exchange_seconds_.shared_state);
  const std::size_t own0 = rank_first_particle(), own1 = rank_end_particle();
  // The rows that leave: below the new range and above it. Every rank's, in rank order, are rows in
  // ascending order (the old ranges are).
  std::vector<char> leaving;
  append_pair_rows(leaving, pairs, row0, std::min(row1, own0));
  append_pair_rows(leaving, pairs, std::max(row0, own1), row1);
  const std::vector<char> all = exchange->gather_all(leaving);
  std::vector<char>().swap(leaving);
  if (own0 == row0 && own1 == row1) return;  // nothing leaves and nothing comes
  // The new rows [own0, own1): from this rank's list where it held them, else from what came.
  std::vector<PairRowsRecord<D>> arrived;
  for (const char *in = all.data(), *end = all.data() + all.size(); in < end;) {
    PairRowsRecord<D> record(in);
    if (record.first_row() < own1 && record.end_row() > own0) arrived.push_back(record);
  }
  const std::size_t held0 = std::max(row0, own0), held1 = std::max(held0, std::min(row1, own1));
  std::vector<std::int32_t> start(particles.size() + 1, 0);
  for (std::size_t i = held0; i < held1; ++i) start[i + 1] = pairs.row_start[i + 1] - pairs.row_start[i];
  for (const auto& record : arrived)
    for (std::size_t i = std::max(own0, record.first_row()); i < std::min(own1, record.end_row()); ++i)
      start[i + 1] = record.count(i);
  for (std::size_t i = 0; i < particles.size(); ++i) start[i + 1] += start[i];
  PairList<D> moved;
  const std::size_t total = static_cast<std::size_t>(start.back());
  for_each_pair_field([&](auto& field) { reserve_with_growth_room(field, total); }, moved);
  moved.resize_pairs(total);
  const auto p_held = static_cast<std::size_t>(pairs.row_start[held0]);
  for_each_pair_field([&](auto& to, const auto& from) {
    std::copy(from.begin() + p_held, from.begin() + pairs.row_start[held1], to.begin() + start[held0]);
  }, moved, pairs);
  for (const auto& record : arrived) {
    const std::size_t a = std::max(own0, record.first_row()), b = std::min(own1, record.end_row());
    record.copy_rows(a, b, moved, static_cast<std::size_t>(start[a]));
  }
  moved.row_start.swap(start);
  pairs = std::move(moved);
  pairs_touched_ = pairs.size();
}

template <int D>
void Simulation<D>::keep_own_rows() {
  if (!exchange || pairs_local_) return;
  const std::size_t own0 = rank_first_particle(), own1 = rank_end_particle();
  const std::int32_t base = pairs.row_start[own0], end = pairs.row_start[own1];
  const auto count = static_cast<std::size_t>(end - base);
  auto keep = [&](auto& field) {
    std::remove_reference_t<decltype(field)> kept;
    reserve_with_growth_room(kept, count);
    kept.assign(field.begin() + base, field.begin() + end);
    field.swap(kept);
  };
  for_each_pair_field(keep, pairs);
  for (auto& s : pairs.row_start) s = std::clamp(s, base, end) - base;
  pairs_touched_ = count;
  pairs_local_ = true;
  hold_own_spheres();
}

template <int D>
void Simulation<D>::hold_own_spheres() {
  if (!holds_own_spheres()) return;
  // The reference positions of this rank's spheres, from the whole array (a first rebuild's, a
  // checkpoint's).
  const std::size_t own0 = rank_first_particle(), own1 = rank_end_particle();
  std::vector<Vec> own(reference_position_.begin() + static_cast<std::ptrdiff_t>(own0),
                       reference_position_.begin() + static_cast<std::ptrdiff_t>(own1));
  reference_position_.swap(own);
  hold_forces_of_own_blocks();
}

template <int D>
void Simulation<D>::reset_reference_positions() {
  const auto& x = particles.position;
  if (!holds_own_spheres()) {
    reference_position_ = x;
    return;
  }
  // A rebuild of rank-local rows, whose cut may have moved: the windows follow it.
  reference_position_.assign(x.begin() + static_cast<std::ptrdiff_t>(rank_first_particle()),
                             x.begin() + static_cast<std::ptrdiff_t>(rank_end_particle()));
  hold_forces_of_own_blocks();
}

template <int D>
void Simulation<D>::hold_forces_of_own_blocks() {
  // Between steps every force and torque is zero (integrate() leaves them so), those outside the
  // window too: their pages go back to the system (resident_pages.hpp).
  const std::size_t n = particles.size(), own0 = rank_first_particle(), end = rank_forces_end();
  release_pages(particles.force, 0, own0);
  release_pages(particles.force, end, n);
  release_pages(particles.torque, 0, own0);
  release_pages(particles.torque, end, n);
}

template <int D>
void Simulation<D>::build_force_blocks() {
  std::size_t gap = 0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    for (auto p = pairs.row_start[i]; p < pairs.row_start[i + 1]; ++p)  // 3D rows are two sorted runs
      gap = std::max(gap, static_cast<std::size_t>(pairs.j[p]) - i);
  cut_blocks(gap, pairs.row_start);
}

template <int D>
void Simulation<D>::cut_blocks(std::size_t gap, const std::vector<std::int32_t>& row_start_all) {
  force_blocks_.build(particles.size(), gap);
  const std::size_t count = force_blocks_.count();
  if (!exchange) {
    rank_cut_ = {0, count};
    rank_blocks_ = {0, count};
    return;
  }
  std::vector<double> work(count);
  for (std::size_t b = 0; b < count; ++b) {
    const std::size_t p0 = force_blocks_.begin(b), p1 = force_blocks_.end(b);
    work[b] = static_cast<double>(row_start_all[p1] - row_start_all[p0]) + static_cast<double>(p1 - p0);
  }
  try {
    rank_cut_ = split_blocks(work, exchange->size());
  } catch (const std::invalid_argument& e) {
    if (rebuilds == 0) throw;  // the scene's specimen as built: an input error
    throw SimulationAborted(std::string(e.what()) + " (the pairs reach further than at the start: at step " +
                            std::to_string(step) + ")");
  }
  rank_blocks_ = {rank_cut_[exchange->rank()], rank_cut_[exchange->rank() + 1]};
}

template void Simulation<2>::seed_pairs_from_bonds();
template void Simulation<2>::update_neighbours();
template void Simulation<2>::rebuild_pairs();
template void Simulation<2>::build_force_blocks();
template void Simulation<2>::keep_own_rows();
template void Simulation<2>::hold_own_spheres();
template void Simulation<2>::reset_reference_positions();
template void Simulation<2>::hold_forces_of_own_blocks();
template void Simulation<2>::cut_blocks(std::size_t, const std::vector<std::int32_t>&);
template void Simulation<2>::move_rows_to_owners(std::size_t, std::size_t);
template std::vector<std::int32_t> Simulation<2>::gather_row_starts(std::size_t, std::size_t,
                                                                     const std::vector<std::int32_t>&) const;
template void Simulation<3>::keep_own_rows();
template void Simulation<3>::hold_own_spheres();
template void Simulation<3>::reset_reference_positions();
template void Simulation<3>::hold_forces_of_own_blocks();
template void Simulation<3>::cut_blocks(std::size_t, const std::vector<std::int32_t>&);
template void Simulation<3>::move_rows_to_owners(std::size_t, std::size_t);
template std::vector<std::int32_t> Simulation<3>::gather_row_starts(std::size_t, std::size_t,
                                                                     const std::vector<std::int32_t>&) const;
template void Simulation<3>::seed_pairs_from_bonds();
template void Simulation<3>::update_neighbours();
template void Simulation<3>::rebuild_pairs();
template void Simulation<3>::build_force_blocks();

}  // namespace kolsky
