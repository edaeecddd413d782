// What a checkpoint holds of the engine: everything a step reads that earlier steps wrote. The rest
// (radii, masses, phases, the bond pairs, the interface table, the pipeline) is rebuilt from the
// scene exactly as the interrupted run built it, and the force blocks from the restored pair list.
#include "simulation.hpp"

#include "io/state_archive.hpp"

namespace kolsky {

namespace {

// A restored array must have the length the rebuilt run gives it: a different length means another
// specimen, which the checkpoint's scene check should have refused.
template <class T>
void get_sized(StateReader& in, std::string_view key, std::vector<T>& v, std::size_t expected) {
  in.get(key, v);
  if (v.size() != expected)
    throw StateMismatch("state record '" + std::string(key) + "' holds " + std::to_string(v.size()) + " values where the run has " +
                        std::to_string(expected));
}

}  // namespace

template <int D>
void Simulation<D>::save_state(StateWriter& out) const {
  StateWriter::Scope scope(out, "engine");
  out.put("step", step);
  out.put("time_s", time_s);
  out.put("dt_s", dt_s);
  out.put("rebuilds", rebuilds);
  out.put("broken", broken);
  out.put("max_overlap_ratio", max_overlap_ratio);
  out.put("ledger", ledger);
  const auto& P = particles;
  out.put("position", P.position);
  out.put("velocity", P.velocity);
  out.put("angular_velocity", P.angular_velocity);
  out.put("force", P.force);
  out.put("torque", P.torque);
  out.put("bond_step_broken", bonds.step_broken);
  out.put("bond_failure", bonds.failure);
  out.put("pairs_row_start", pairs.row_start);
  out.put("pairs_j", pairs.j);
  out.put("pairs_bond", pairs.bond);
  out.put("pairs_interface_type", pairs.interface_type);
  out.put("pairs_shear_force", pairs.shear_force_N);
  out.put("walls", static_cast<std::uint64_t>(walls.size()));
  for (const auto& w : walls) {
    StateWriter::Scope ws(out, "wall_" + w.name);
    out.put("point", w.point);
    out.put("velocity", w.velocity_m_s);
    out.put("force", w.force_on_particles_N);
    out.put("previous_force", w.previous_force_N);
    out.put("work_J", w.work_J);
    out.put("displacement", w.displacement_m);
    out.put("last_move", w.last_move_m);
    out.put("candidates", w.candidates);
    out.put("shear_force", w.shear_force_N);
  }
  const auto& C = clumps;
  out.put("clump_centre", C.centre_m);
  out.put("clump_velocity", C.velocity);
  out.put("clump_force", C.force);
  out.put("clump_torque", C.torque);
  out.put("clump_orientation", C.orientation);
  out.put("clump_angular_velocity", C.angular_velocity);
  out.put("clump_angular_momentum", C.angular_momentum_3d);
  out.put("reference_position", reference_position_);
  out.put("wall_travel_since_rebuild", wall_travel_since_rebuild_);
  out.put("max_displacement2", max_displacement2_);
  out.put("damping_booked_step", damping_booked_step_);
}

template <int D>
void Simulation<D>::restore_state(StateReader& in) {
  StateReader::Scope scope(in, "engine");
  in.get("step", step);
  in.get("time_s", time_s);
  in.get("dt_s", dt_s);
  in.get("rebuilds", rebuilds);
  get_sized(in, "broken", broken, broken.size());
  in.get("max_overlap_ratio", max_overlap_ratio);
  in.get("ledger", ledger);
  auto& P = particles;
  const std::size_t n = P.size();
  get_sized(in, "position", P.position, n);
  get_sized(in, "velocity", P.velocity, n);
  get_sized(in, "angular_velocity", P.angular_velocity, n);
  get_sized(in, "force", P.force, n);
  get_sized(in, "torque", P.torque, n);
  get_sized(in, "bond_step_broken", bonds.step_broken, bonds.size());
  get_sized(in, "bond_failure", bonds.failure, bonds.size());
  get_sized(in, "pairs_row_start", pairs.row_start, n + 1);
  const std::size_t np = static_cast<std::size_t>(pairs.row_start.back());
  get_sized(in, "pairs_j", pairs.j, np);
  get_sized(in, "pairs_bond", pairs.bond, np);
  get_sized(in, "pairs_interface_type", pairs.interface_type, np);
  get_sized(in, "pairs_shear_force", pairs.shear_force_N, np);
  const auto nw = in.value<std::uint64_t>("walls");
  if (nw != walls.size())
    throw StateMismatch("the checkpoint has " + std::to_string(nw) + " walls where the run has " + std::to_string(walls.size()));
  for (auto& w : walls) {
    StateReader::Scope ws(in, "wall_" + w.name);
    in.get("point", w.point);
    in.get("velocity", w.velocity_m_s);
    in.get("force", w.force_on_particles_N);
    in.get("previous_force", w.previous_force_N);
    in.get("work_J", w.work_J);
    in.get("displacement", w.displacement_m);
    in.get("last_move", w.last_move_m);
    in.get("candidates", w.candidates);
    get_sized(in, "shear_force", w.shear_force_N, w.shear_force_N.size());
  }
  auto& C = clumps;
  const std::size_t nc = C.size();
  get_sized(in, "clump_centre", C.centre_m, nc);
  get_sized(in, "clump_velocity", C.velocity, nc);
  get_sized(in, "clump_force", C.force, nc);
  get_sized(in, "clump_torque", C.torque, nc);
  get_sized(in, "clump_orientation", C.orientation, C.orientation.size());
  get_sized(in, "clump_angular_velocity", C.angular_velocity, C.angular_velocity.size());
  get_sized(in, "clump_angular_momentum", C.angular_momentum_3d, C.angular_momentum_3d.size());
  get_sized(in, "reference_position", reference_position_, n);
  in.get("wall_travel_since_rebuild", wall_travel_since_rebuild_);
  in.get("max_displacement2", max_displacement2_);
  in.get("damping_booked_step", damping_booked_step_);
  // The force blocks follow from the pair list alone (force_blocks.hpp).
  build_force_blocks();
}

template void Simulation<2>::save_state(StateWriter&) const;
template void Simulation<3>::save_state(StateWriter&) const;
template void Simulation<2>::restore_state(StateReader&);
template void Simulation<3>::restore_state(StateReader&);

}  // namespace kolsky
