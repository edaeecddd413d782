#pragma once
// The state of one DEM run and its step pipeline. Stages are assembled in `initialise()` from what
// the scene contains (bonds, shear stiffness, friction, walls, damping, gravity), and the 2D/3D
// choice is the template parameter, so no stage branches on model type per contact.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bond_table.hpp"
#include "cell_list.hpp"
#include "dimension.hpp"
#include "energy_ledger.hpp"
#include "pair_energy.hpp"
#include "force_blocks.hpp"
#include "interface_table.hpp"
#include "pair_list.hpp"
#include "particles.hpp"
#include "pipeline.hpp"
#include "rank_exchange.hpp"
#include "rank_layout.hpp"
#include "rigid_clumps.hpp"
#include "skin_rule.hpp"
#include "wall.hpp"

namespace kolsky {

class StateWriter;
class StateReader;

struct TimeStepRule {
  double safety_factor = 0.5;       // dt = s * min_i sqrt(m_i / k_i), docs/model.md section 3
  std::optional<double> fixed_s;    // a fixed step instead (e.g. the paper's 1e-8 / rate)
  bool enforce_limit = true;        // refuse a fixed step above the stability limit
};

// Raised when the run must stop (instability, watchdog); what was recorded so far stays valid.
struct SimulationAborted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <int D>
class Simulation {
 public:
  using Vec = typename Dim<D>::Vec;
  using Ang = typename Dim<D>::Ang;

  // --- inputs, set before initialise() ---
  ParticleStore<D> particles;
  BondTable bonds;
  InterfaceTable interfaces;
  std::vector<Wall<D>> walls;
  Vec gravity_m_s2 = Vec::Zero();
  double damping_alpha = 0.0;     // Cundall local damping, eq. 7
  // Neighbour-list skin: a length fixes it; 0 is the engine's: 0.3 mean radii, and in 3D chosen
  // again at every rebuild from there (skin_rule.hpp).
  double skin_m = 0.0;
  TimeStepRule time_step;
  std::int64_t sample_every = 100;  // steps between samples of the energy ledger and the recorder
  double overlap_limit = 0.5;     // watchdog: largest overlap (beyond a bond's U_0) / smaller radius
  // Mass scaling for quasi-static runs: every mass and moment of inertia times this factor, so the
  // stable step grows by its square root (the platen checks the inertial number it implies).
  double mass_scale = 1.0;
  // The ranks this run is split over (rank_layout.hpp); null: one rank. Every rank builds the same
  // scene and steps it; each computes the pairs and spheres of its own blocks.
  RankExchange* exchange = nullptr;

  // --- state ---
  // On one rank, every pair. Split over ranks, each rank holds the rows of its own spheres only (the
  // others' rows are empty: pairs_are_rank_local()), moved between ranks when a rebuild moves a cut.
  PairList<D> pairs;
  EnergyLedger ledger;
  double dt_s = 0.0;
  double time_s = 0.0;
  std::int64_t step = 0;
  std::int64_t rebuilds = 0;
  double rebuild_seconds = 0.0;  // time spent rebuilding the pair list (part of the neighbours stage)
  // Broken bonds by interface type and failure mode: [interface * 2 + (mode - 1)].
  std::vector<std::int64_t> broken;
  double max_overlap_ratio = 0.0;  // at the last sample
  Pipeline pipeline;
  // Rigid clumps, built in initialise() when the interface table says clumps are rigid.
  RigidClumps<D> clumps;

  // What the scene calls for, decided once.
  bool has_bonds() const { return bonds.size() > 0; }
  bool needs_shear() const { return needs_shear_; }
  bool needs_rotation() const { return needs_rotation_; }
  bool has_rigid_clumps() const { return clumps.size() > 0; }
  // The law's values of pair p of the list: its bond's own (intact or broken) when bonds have values
  // of their own, else its interface's.
  const ContactParams& pair_params(std::size_t p) const {
    const auto code = pairs.bond[p];
    if (bonds.has_own_params() && code != PairList<D>::kNoBond) [[unlikely]]
      return bonds.own_params[static_cast<std::size_t>(code >= 0 ? code : PairList<D>::broken_index(code))];
    return interfaces[pairs.interface_type[p]];
  }

  void initialise();
  void advance();  // one step through the pipeline
  // Stable step of the current contact network with safety factor 1 (docs/model.md section 3). Split
  // over ranks every rank must call it (the stiffness sums cross the cuts).
  double critical_dt() const;
  // Sums of K_n and K_s over the touching or bonded pairs of each particle (walls not included).
  void pair_stiffness_sums(std::vector<double>& kn_N_per_m, std::vector<double>& ks_N_per_m) const;
  // Bytes the engine's arrays hold between steps (capacities: particles, pairs as many as the list
  // has held, bonds, walls, clumps, the rows' scratch kept between rebuilds; the cell list and the
  // per-pair scratch of a rebuild live only during it), for the memory column of the benchmark.
  std::size_t memory_bytes() const;
  // Kinetic and elastic energy now, into the ledger (called by the sample stage).
  void sample_energy();
  // What the pairs store now (pair_energy.hpp), by a pass over the list; and the force stage's sum of
  // the same at `at_step`, or null if it did not sum them at that step.
  PairEnergySum pair_energy_by_pass() const;
  const PairEnergySum* pair_energy_summed(std::int64_t at_step) const {
    return pair_energy_step_ == at_step ? &pair_energy_ : nullptr;
  }
  std::string describe_instability(const std::string& what) const;
  // A run split over ranks: every rank's spheres, pair states, bond states and wall springs to every
  // rank, so that each holds the whole state (before anything reads the state: a snapshot, a
  // checkpoint, the final output; and at a rebuild that moves spheres or rows between ranks). Every
  // rank must call it; nothing on one rank. Const: the run's state is what it was, only the copies of
  // other ranks' parts are brought up to date.
  void share_state() const;
  // The same for a few spheres only (a gauge a loading reads every step): their positions, velocities
  // and spins from the ranks that own them. Every rank must call it with the same slots.
  void share_spheres(const std::vector<std::int32_t>& slots) const;
  // Split over ranks: whether this rank holds only its own spheres' rows of the pair list.
  bool pairs_are_rank_local() const { return pairs_local_; }
  // Before a checkpoint of a run split over ranks: every rank's rows and reference positions to rank
  // 0, which writes the whole list and array (save_state) and gives the copies back. Every rank must
  // call it.
  void gather_to_first_rank() const;
  // For a loading's own reductions over a run split over ranks (on one rank: every sphere its own,
  // the value itself): whether sphere i (and so the bonds and pairs of its row) is this rank's, the
  // largest of a value over the ranks, and the sum of f(i) over every sphere in force blocks
  // (sums_in_blocks.hpp: the same for any thread and rank count). Every rank calls the last two at
  // the same points.
  bool owns_sphere(std::size_t i) const { return i >= rank_first_particle() && i < rank_end_particle(); }
  double max_over_ranks(double value) const { return exchange ? exchange->max(value) : value; }
  // A count summed over the ranks (integers: the same on every rank, in any order).
  std::int64_t sum_over_ranks(std::int64_t value) const {
    if (!exchange) return value;
    std::vector<char> mine;
    append_record(mine, value);
    const std::vector<char> all = exchange->gather_all(mine);
    std::int64_t total = 0;
    for (const char* in = all.data(); in < all.data() + all.size();) total += take_record<std::int64_t>(in);
    return total;
  }
  template <class F>
  double sum_over_spheres(F&& f) const;
  // The same for `width` sums at once, of which f(begin, end, acc) adds the terms of the spheres
  // [begin, end) of one force block to acc[0, width) (a record that reads a few spheres' rows),
  // serially.
  template <class F>
  std::vector<double> block_sums(std::size_t width, F&& f) const;
  // The force blocks, and so the spheres, this rank computes (all of them on one rank).
  BlockRange rank_blocks() const { return rank_blocks_; }
  // Split over ranks: the rebuilds that moved a cut between ranks (and so rows of the pair list).
  std::int64_t cut_moves() const { return cut_moves_; }
  // The skin: whether the engine chooses it (skin_rule.hpp), and the least and most it has been.
  bool skin_is_chosen() const { return skin_chosen_; }
  double least_skin_m() const { return least_skin_m_; }
  double most_skin_m() const { return most_skin_m_; }
  std::size_t rank_first_particle() const { return block_first_particle(rank_blocks_.first); }
  std::size_t rank_end_particle() const { return block_first_particle(rank_blocks_.last); }
  // What this rank's exchanges took, waiting for the others included: the halo (forces passed up,
  // spheres passed down), the block sums, the whole state shared.
  struct ExchangeSeconds {
    double halo = 0.0, block_sums = 0.0, shared_state = 0.0;
  };
  const ExchangeSeconds& exchange_seconds() const { return exchange_seconds_; }
  // The state a step reads that earlier steps wrote, for checkpoints (simulation_state.cpp); restore
  // into a run built from the same scene, after initialise().
  void save_state(StateWriter& out) const;
  void restore_state(StateReader& in);

 private:
  template <class Archive>
  void transfer_state(Archive& a);  // both directions of save_state / restore_state
  template <bool Bonds, bool Shear>
  void contact_forces();
  // A sum over the spheres in force blocks (sums_in_blocks.hpp): f(begin, end, Acc&) per block of
  // this rank, then every block's sum merged in block order. `work_items`: how many items the blocks
  // visit in all when that is not the rank's spheres (a wall's candidates), which decides whether
  // threads are worth starting; the sum is the same either way.
  template <class Acc, class BlockFn, class MergeFn>
  Acc sum_in_blocks(BlockFn&& f, MergeFn&& merge, std::optional<std::size_t> work_items = {}) const;
  // Each rank's block sums (`width` of them a block) to every rank (nothing on one rank).
  template <class Acc>
  void share_block_sums(std::vector<Acc>& per_block, std::size_t width = 1) const {
    if (!exchange) return;
    const ScopedSeconds timed(exchange_seconds_.block_sums);
    std::vector<std::size_t> offset(rank_cut_.size());
    for (std::size_t r = 0; r < offset.size(); ++r) offset[r] = rank_cut_[r] * width * sizeof(Acc);
    exchange->share_ranges(per_block.data(), offset);
  }
  std::size_t block_first_particle(std::size_t b) const { return std::min(particles.size(), force_blocks_.begin(b)); }
  // Each rank's first sphere, and the sphere count at the end.
  std::vector<std::size_t> rank_cut_spheres() const {
    std::vector<std::size_t> at(rank_cut_.size());
    for (std::size_t r = 0; r < at.size(); ++r) at[r] = block_first_particle(rank_cut_[r]);
    return at;
  }
  std::size_t rank_particles() const { return rank_end_particle() - rank_first_particle(); }
  // The end of the spheres this rank's blocks write forces on: its own and the next rank's first block.
  std::size_t rank_forces_end() const {
    return rank_blocks_.last < force_blocks_.count() ? std::min(particles.size(), force_blocks_.end(rank_blocks_.last))
                                                     : rank_end_particle();
  }
  // The forces on the blocks at this rank's cuts, between the two colours of the force stage
  // (`colour` 0) and after them (1), in the order of rank_layout.hpp.
  void pass_cut_forces(int colour);
  // share_state with the ranks owning the spheres from sphere[r] to sphere[r + 1] (a cut about to be
  // left); and the positions alone, all that a rebuild's search reads of other ranks' spheres.
  void share_state_of(const std::vector<std::size_t>& sphere) const;
  void share_positions() const;
  // After the leapfrog: this rank's first block moved, and the rank below reads it.
  void pass_halo_spheres();
  // Before the rigid clumps collect their members' forces: each member's force and torque from the
  // rank that owns its sphere to every rank, which then moves every body as one rank would (the
  // bodies are few against the spheres: each rank steps them all, in the same order).
  void share_member_forces();
  // After they did: the members of other ranks' spheres back to no force here.
  void drop_shared_member_forces();
  // What one force block adds to the ledger and the broken-bond counts; summed in block order.
  struct ContactBlock {
    double friction_J = 0.0;
    double bond_release_J = 0.0;
    double plastic_J = 0.0;
    std::int32_t broken[InterfaceTable::kMaxInterfaces * 2] = {};
    PairEnergySum stored;  // on the steps the ledger samples
  };
  // Energy: the step is one the ledger samples, and the blocks add up what the pairs store.
  // PerBond: bonds that yield or have values of their own.
  template <bool Bonds, bool Shear, bool PerBond, bool Energy, bool Conventions>
  void scalar_force_block(std::size_t block);
  // 3D with shear springs; Options: a signed broken-bond reference, material new contacts or bonds
  // with values of their own.
  template <bool Bonds, bool Energy, bool Options>
  void batched_force_block(std::size_t block);
  void record_break(std::int32_t pair, std::int32_t bond, FailureMode mode, ContactBlock& acc);
  template <bool Friction>
  void wall_forces();
  void damp_free_spheres();
  void rigid_clump_forces();
  void rigid_clump_integrate();
  template <bool Damped, bool Rotation>
  void integrate();
  void move_walls();
  void gravity_force();
  void gravity_work();
  void update_neighbours();
  void rebuild_pairs();
  // A rebuild split over ranks: each rank's row counts (this rank's rows [row0, row1) in
  // new_start[row + 1]) to every rank, as the whole list's row starts.
  std::vector<std::int32_t> gather_row_starts(std::size_t row0, std::size_t row1,
                                              const std::vector<std::int32_t>& new_start) const;
  // After a rebuild split over ranks moved the cuts: the rows this rank held, [row0, row1), that are
  // now another rank's go to it, and this rank takes its new rows from the ranks that held them.
  void move_rows_to_owners(std::size_t row0, std::size_t row1);
  // Split over ranks, once the blocks are cut: the rows of other ranks' spheres dropped, and the
  // spheres' arrays that only this rank's steps read and write held for its spheres (hold_own_spheres).
  void keep_own_rows();
  void hold_own_spheres();
  // The reference positions of a rebuild: the positions now, of the spheres this rank holds them for.
  void reset_reference_positions();
  void hold_forces_of_own_blocks();
  void seed_pairs_from_bonds();
  // The force blocks and the ranks' cut from the whole pair list (cut_blocks: from the largest
  // j - i of any pair and the whole list's row starts).
  void build_force_blocks();
  void cut_blocks(std::size_t gap, const std::vector<std::int32_t>& row_start_all);
  // Split over ranks with rank-local rows: the stiffness sums' shares for the next rank's first
  // block up to it, between the two passes of pair_stiffness_sums; then each rank's sums to every rank.
  void pass_cut_sums(std::vector<double>& kn, std::vector<double>& ks) const;
  void share_sphere_sums(std::vector<double>& kn, std::vector<double>& ks) const;
  void choose_time_step();

  // Rebuild scratch per thread. The row-sized parts are kept between rebuilds (no allocation per
  // row); j and source, as large as the pair list, are given back after each rebuild.
  struct RowBuffer {
    std::vector<std::int32_t> j, source, candidates;
    std::vector<std::int32_t> old_row, tail_j, tail_source;  // one row's scratch (3D rows' layout)
  };
  std::vector<RowBuffer> row_buffers_;
  // The most pairs the list's fields have held: their capacity beyond it was never touched and is not
  // resident (pair_remap.hpp keeps room to grow), so memory_bytes() counts this many.
  std::size_t pairs_touched_ = 0;
  bool pairs_local_ = false;           // split over ranks: only this rank's rows are held
  std::int64_t cut_moves_ = 0;
  bool skin_chosen_ = false;
  SkinRule skin_rule_;
  std::int64_t last_rebuild_step_ = 0;
  std::int64_t gap_pairs_ = 0;  // listed at the last rebuild, not touching (every rank's rows)
  double least_skin_m_ = 0.0, most_skin_m_ = 0.0;
  mutable PairList<D> first_rank_pairs_;  // rank 0, during a checkpoint: every rank's rows
  mutable std::vector<Vec> first_rank_reference_;  // and every rank's reference positions
  // Split over ranks without rigid clumps (whose bodies read every member's force): the forces and
  // torques are resident for the spheres this rank's blocks write only (its own and the next rank's
  // first block: rank_layout.hpp; resident_pages.hpp), the reference positions are held for its own
  // spheres, from rank_first_particle() on.
  bool holds_own_spheres() const { return exchange && pairs_local_ && !has_rigid_clumps(); }
  ForceBlocks force_blocks_;
  BlockRange rank_blocks_;               // this rank's blocks
  std::vector<std::size_t> rank_cut_;    // each rank's first block, and the block count
  mutable ExchangeSeconds exchange_seconds_;
  std::vector<ContactBlock> contact_block_sums_;
  std::vector<Vec> reference_position_;
  double wall_travel_since_rebuild_ = 0.0;
  double max_displacement2_ = 0.0;  // largest squared displacement since the last rebuild
  bool needs_shear_ = false;
  bool needs_rotation_ = false;
  bool damping_in_integrate_ = false;  // Cundall damping runs inside integrate() (no rigid clumps)
  std::int64_t damping_booked_step_ = -1;  // the step whose damping the ledger sample booked
  PairEnergySum pair_energy_;              // what the pairs store, summed by the force stage
  std::int64_t pair_energy_step_ = -1;     // at this step
};

extern template class Simulation<2>;
extern template class Simulation<3>;

}  // namespace kolsky
