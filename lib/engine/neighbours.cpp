// Neighbours: the pair list seeded with the bonds, rebuilt from the cell list when a particle moved
// half the skin (keeping the state of pairs that stay), the force blocks and the walls' candidates.
#include "simulation.hpp"
#include "pair_remap.hpp"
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
  if (2.0 * max_d > skin_m || max_d + wall_travel_since_rebuild_ > skin_m) {
    share_state();  // split over ranks: every rank searches its own rows in the whole state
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
  // last rebuild's cut) and takes the other rows from the other ranks, so that every rank holds the
  // same list, searched once in all.
  const bool divided = exchange && rank_cut_.size() == static_cast<std::size_t>(exchange->size()) + 1;
  const std::size_t row0 = divided ? rank_first_particle() : 0, row1 = divided ? rank_end_particle() : n;
  int threads_used = 1;
#pragma omp parallel num_threads(nt) if (row1 - row0 > kParallelMin)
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
    }
    if (t == 0) threads_used = threads;
  }
  std::vector<std::int32_t> all_j, all_source;  // divided: every rank's rows, in row order
  if (divided) gather_rows(row0, row1, threads_used, new_start, all_j, all_source);
  for (std::size_t i = 0; i < n; ++i) new_start[i + 1] += new_start[i];
  std::vector<RowSegment> segments(threads_used);
  for (int t = 0; t < threads_used; ++t) {
    thread_range(n, t, threads_used, segments[t].row_begin, segments[t].row_end);
    segments[t].source = divided ? all_source.data() + new_start[segments[t].row_begin] : row_buffers_[t].source.data();
  }
  // j: the old values were read by the merge only.
  const std::size_t total = new_start[n];
  if (total > pairs.j.capacity()) std::vector<std::int32_t>().swap(pairs.j);  // not copied when it grows
  reserve_with_growth_room(pairs.j, total);
  pairs.j.resize(total);
  if (divided) {
    std::copy(all_j.begin(), all_j.end(), pairs.j.begin());
    std::vector<std::int32_t>().swap(all_j);
  } else {
#pragma omp parallel for num_threads(threads_used) schedule(static, 1) if (threads_used > 1)
    for (int t = 0; t < threads_used; ++t) {
      auto& Bj = row_buffers_[t].j;
      std::copy(Bj.begin(), Bj.end(), pairs.j.begin() + new_start[segments[t].row_begin]);
      std::vector<std::int32_t>().swap(Bj);
    }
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
  std::vector<std::int32_t>().swap(all_source);
  build_force_blocks();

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
  reference_position_ = x;
  max_displacement2_ = 0.0;
  wall_travel_since_rebuild_ = 0.0;
  ++rebuilds;
  rebuild_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <int D>
void Simulation<D>::gather_rows(std::size_t row0, std::size_t row1, int threads_used, std::vector<std::int32_t>& new_start,
                                std::vector<std::int32_t>& all_j, std::vector<std::int32_t>& all_source) {
  const ScopedSeconds timed(exchange_seconds_.shared_state);
  // The ranks' rows are consecutive ranges in rank order: gathered, they are the rows in order.
  auto gather = [&](const std::vector<std::int32_t>& mine) {
    std::vector<char> bytes(mine.size() * sizeof(std::int32_t));
    std::memcpy(bytes.data(), mine.data(), bytes.size());
    const std::vector<char> all = exchange->gather_all(bytes);
    std::vector<std::int32_t> out(all.size() / sizeof(std::int32_t));
    std::memcpy(out.data(), all.data(), all.size());
    return out;
  };
  std::vector<std::int32_t> mine(new_start.begin() + static_cast<std::ptrdiff_t>(row0) + 1,
                                 new_start.begin() + static_cast<std::ptrdiff_t>(row1) + 1);
  const auto counts = gather(mine);
  std::copy(counts.begin(), counts.end(), new_start.begin() + 1);
  // One field of this rank's row buffers, in row order (each buffer given back once read), then every rank's.
  auto gather_field = [&](std::vector<std::int32_t> RowBuffer::*field) {
    mine.clear();
    for (int t = 0; t < threads_used; ++t) {
      auto& f = row_buffers_[t].*field;
      mine.insert(mine.end(), f.begin(), f.end());
      std::vector<std::int32_t>().swap(f);
    }
    return gather(mine);
  };
  all_j = gather_field(&RowBuffer::j);
  all_source = gather_field(&RowBuffer::source);
}

template <int D>
void Simulation<D>::build_force_blocks() {
  std::size_t gap = 0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    for (auto p = pairs.row_start[i]; p < pairs.row_start[i + 1]; ++p)  // 3D rows are two sorted runs
      gap = std::max(gap, static_cast<std::size_t>(pairs.j[p]) - i);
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
    work[b] = static_cast<double>(pairs.row_start[p1] - pairs.row_start[p0]) + static_cast<double>(p1 - p0);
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
template void Simulation<2>::gather_rows(std::size_t, std::size_t, int, std::vector<std::int32_t>&, std::vector<std::int32_t>&,
                                         std::vector<std::int32_t>&);
template void Simulation<3>::gather_rows(std::size_t, std::size_t, int, std::vector<std::int32_t>&, std::vector<std::int32_t>&,
                                         std::vector<std::int32_t>&);
template void Simulation<3>::seed_pairs_from_bonds();
template void Simulation<3>::update_neighbours();
template void Simulation<3>::rebuild_pairs();
template void Simulation<3>::build_force_blocks();

}  // namespace kolsky
