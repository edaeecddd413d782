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
  std::vector<std::uint8_t> bond_failure;  // FailureMode per bond (one byte: a large specimen has millions)
  // On a run split over ranks, the spheres [first, end) this rank owned when it was taken, and the
  // bonds of their rows, are its part; the rest comes in when it is completed.
  bool partial = false;
  std::size_t rank_first_slot = 0, rank_end_slot = 0;
};

// The run's state now. Split over ranks, this rank's part only: no exchange, so that a peak
// snapshot, taken at every new peak, costs a copy and no more.
template <int D>
Snapshot take_snapshot(const Simulation<D>& sim);

// Every rank's part into `s`, on every rank: a collective step, taken by all ranks before the
// snapshot is written or checkpointed; nothing for a whole one.
template <int D>
void complete_snapshot(const Simulation<D>& sim, Snapshot& s);

// Writes /snapshots/<name>/{position, velocity, angular_velocity, bond_failure} with time and step
// (and the snapshot's attributes) as attributes of the group.
void write_snapshot(RunFile& file, const std::string& name, const Snapshot& s);

// The state at the end as a snapshot: /snapshots/<name> gets second names (hard links) for the final
// state write_final_state() wrote (/particles position, velocity, angular_velocity, /bonds/failure_mode
// as bond_failure), with time, step and `attributes`: the same arrays as a written snapshot's, stored
// once and never copied in memory.
void link_final_state_snapshot(RunFile& file, const std::string& name, double time_s, std::int64_t step,
                               const std::vector<std::pair<std::string, double>>& attributes);

// A snapshot a loading holds (its peak) in a checkpoint, under `key`; Archive is StateWriter or
// StateReader (state_archive.hpp).
template <class Archive>
void transfer_snapshot(Archive& a, std::string_view key, Snapshot& s) {
  typename Archive::Scope scope(a, key);
  a.field("time_s", s.time_s);
  a.field("step", s.step);
  std::vector<std::string> names;
  std::vector<double> values;
  for (const auto& [name, value] : s.attributes) {
    names.push_back(name);
    values.push_back(value);
  }
  a.field("attribute_names", names);
  a.field("attribute_values", values, names.size());
  if constexpr (Archive::reading) {
    s.attributes.clear();
    for (std::size_t k = 0; k < names.size(); ++k) s.attributes.emplace_back(names[k], values[k]);
  }
  a.field("position", s.position_m);
  a.field("velocity", s.velocity_m_s);
  a.field("angular_velocity", s.angular_velocity_rad_s);
  a.field("bond_failure", s.bond_failure);
}

template <class Archive>
void transfer_snapshot(Archive& a, std::string_view key, std::optional<Snapshot>& s) {
  std::uint8_t present = s.has_value();
  a.field(std::string(key) + ".present", present);
  if (present && !s) s.emplace();
  if (!present) s.reset();
  if (s) transfer_snapshot(a, key, *s);
}

// A loading's named snapshots (at given strains, deflections, ...) in a checkpoint, under `key`.
template <class Archive>
void transfer_snapshots(Archive& a, std::string_view key, std::vector<std::pair<std::string, Snapshot>>& snapshots) {
  std::vector<std::string> names;
  for (const auto& [name, snap] : snapshots) names.push_back(name);
  a.field(std::string(key) + ".names", names);
  if constexpr (Archive::reading) snapshots.assign(names.size(), {});
  for (std::size_t k = 0; k < names.size(); ++k) {
    snapshots[k].first = names[k];
    transfer_snapshot(a, names[k], snapshots[k].second);
  }
}

}  // namespace kolsky
