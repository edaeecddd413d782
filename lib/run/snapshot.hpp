#pragma once
// The state of a run at one moment (the peak, the end), in specimen order (particle ids, bond
// numbers), for displacement fields, crack maps and fragment counts. Radii, phases, clumps and the
// bond pairs do not change and are written once, under /particles and /bonds.
#include <cstdint>
#include <optional>
#include <string_view>
#include <string>
#include <vector>

#include "io/run_file.hpp"
#include "io/state_archive.hpp"
#include "engine/simulation.hpp"

namespace kolsky {

struct Snapshot {
  double time_s = 0.0;
  std::int64_t step = 0;
  std::vector<std::pair<std::string, double>> attributes;  // e.g. strain and stress of a platen test
  std::vector<double> position_m, velocity_m_s, angular_velocity_rad_s;  // 3 per particle (z = 0 in 2D)
  std::vector<std::int64_t> bond_failure;                                // FailureMode per bond
};

template <int D>
Snapshot take_snapshot(const Simulation<D>& sim);

// Writes /snapshots/<name>/{position, velocity, angular_velocity, bond_failure} with time and step
// (and the snapshot's attributes) as attributes of the group.
void write_snapshot(RunFile& file, const std::string& name, const Snapshot& s);

// A snapshot a loading holds (its peak) in a checkpoint, under `key`.
void save_snapshot(StateWriter& out, std::string_view key, const Snapshot& s);
void restore_snapshot(StateReader& in, std::string_view key, Snapshot& s);
void save_snapshot(StateWriter& out, std::string_view key, const std::optional<Snapshot>& s);
void restore_snapshot(StateReader& in, std::string_view key, std::optional<Snapshot>& s);

}  // namespace kolsky
