// What a checkpoint holds of the engine: everything a step reads that earlier steps wrote. The rest
// (radii, masses, phases, the bond pairs, the interface table, the pipeline) is rebuilt from the
// scene exactly as the interrupted run built it, and the force blocks from the restored pair list.
#include "simulation.hpp"

#include "io/state_archive.hpp"

namespace kolsky {

template <int D>
template <class Archive>
void Simulation<D>::transfer_state(Archive& a) {
  typename Archive::Scope scope(a, "engine");
  a.field("step", step);
  a.field("time_s", time_s);
  a.field("dt_s", dt_s);
  a.field("rebuilds", rebuilds);
  // The skin the engine chose (skin_rule.hpp) and what it chooses the next one from.
  a.field("skin", skin_m);
  a.field("last_rebuild_step", last_rebuild_step_);
  a.field("gap_pairs", gap_pairs_);
  a.field("least_skin", least_skin_m_);
  a.field("most_skin", most_skin_m_);
  a.field("cut_moves", cut_moves_);
  a.field("broken", broken, broken.size());
  a.field("max_overlap_ratio", max_overlap_ratio);
  a.field("ledger", ledger);
  auto& P = particles;
  const std::size_t n = P.size();
  a.field("position", P.position, n);
  a.field("velocity", P.velocity, n);
  a.field("angular_velocity", P.angular_velocity, n);
  // No forces or torques: between steps they are zero (integrate() leaves them so).
  a.field("bond_step_broken", bonds.step_broken, bonds.size());
  a.field("bond_failure", bonds.failure, bonds.size());
  if (!bonds.plastic_stretch_m.empty()) {  // a yielding bond's U_0 moved with its plastic stretch
    a.field("bond_initial_overlap", bonds.initial_overlap_m, bonds.size());
    a.field("bond_plastic_stretch", bonds.plastic_stretch_m, bonds.size());
  }
  // The whole list: split over ranks, rank 0 writes every rank's rows (gather_pairs_to_first_rank),
  // and every rank reads the whole list back, then keeps its own rows.
  PairList<D>& list = Archive::reading || !pairs_local_ ? pairs : first_rank_pairs_;
  a.field("pairs_row_start", list.row_start, n + 1);
  const auto np = static_cast<std::size_t>(list.row_start.back());
  a.field("pairs_j", list.j, np);
  a.field("pairs_bond", list.bond, np);
  a.field("pairs_interface_type", list.interface_type, np);
  a.field("pairs_shear_force", list.shear_force_N, np);
  std::uint64_t nw = walls.size();
  a.field("walls", nw);
  if (nw != walls.size())
    throw StateMismatch("the checkpoint has " + std::to_string(nw) + " walls where the run has " + std::to_string(walls.size()));
  for (auto& w : walls) {
    typename Archive::Scope ws(a, "wall_" + w.name);
    a.field("point", w.point);
    a.field("velocity", w.velocity_m_s);
    a.field("force", w.force_on_particles_N);
    a.field("previous_force", w.previous_force_N);
    a.field("work_J", w.work_J);
    a.field("displacement", w.displacement_m);
    a.field("last_move", w.last_move_m);
    a.field("candidates", w.candidates);
    a.field("shear_force", w.shear_force_N, w.shear_force_N.size());
    a.field("glued", w.glued, w.glued.size());
    a.field("glue_broken", w.glue_broken);
  }
  auto& C = clumps;
  a.field("clump_centre", C.centre_m, C.size());
  a.field("clump_velocity", C.velocity, C.size());
  a.field("clump_force", C.force, C.size());
  a.field("clump_torque", C.torque, C.size());
  a.field("clump_orientation", C.orientation, C.orientation.size());
  a.field("clump_angular_velocity", C.angular_velocity, C.angular_velocity.size());
  a.field("clump_angular_momentum", C.angular_momentum_3d, C.angular_momentum_3d.size());
  // Split over ranks, rank 0 writes every rank's reference positions (gather_to_first_rank).
  auto& reference = Archive::reading || !holds_own_spheres() ? reference_position_ : first_rank_reference_;
  a.field("reference_position", reference, n);
  a.field("wall_travel_since_rebuild", wall_travel_since_rebuild_);
  a.field("max_displacement2", max_displacement2_);
  a.field("damping_booked_step", damping_booked_step_);
}

template <int D>
void Simulation<D>::save_state(StateWriter& out) const {
  const_cast<Simulation&>(*this).transfer_state(out);  // the writer only reads the fields
  first_rank_pairs_ = PairList<D>{};                    // the gathered copies, given back
  std::vector<Vec>().swap(first_rank_reference_);
}

template <int D>
void Simulation<D>::restore_state(StateReader& in) {
  pairs_local_ = false;  // the checkpoint holds the whole list
  transfer_state(in);
  build_force_blocks();  // they follow from the pair list alone (force_blocks.hpp)
  keep_own_rows();
  pair_energy_step_ = -1;  // the force stage's sums were of the state before
}

template void Simulation<2>::save_state(StateWriter&) const;
template void Simulation<3>::save_state(StateWriter&) const;
template void Simulation<2>::restore_state(StateReader&);
template void Simulation<3>::restore_state(StateReader&);

}  // namespace kolsky
