#include "snapshot.hpp"

namespace kolsky {

namespace {

template <int D>
void copy_sphere(const ParticleStore<D>& P, std::size_t slot, Snapshot& s) {
  const std::size_t k = static_cast<std::size_t>(P.id[slot]);
  for (int c = 0; c < D; ++c) {
    s.position_m[3 * k + c] = P.position[slot][c];
    s.velocity_m_s[3 * k + c] = P.velocity[slot][c];
  }
  if constexpr (D == 2) s.angular_velocity_rad_s[3 * k + 2] = P.angular_velocity[slot];
  else
    for (int c = 0; c < 3; ++c) s.angular_velocity_rad_s[3 * k + c] = P.angular_velocity[slot][c];
}


}  // namespace

template <int D>
Snapshot take_snapshot(const Simulation<D>& sim) {
  const auto& P = sim.particles;
  const std::size_t n = P.size();
  Snapshot s;
  s.time_s = sim.time_s;
  s.step = sim.step;
  s.position_m.assign(3 * n, 0.0);
  s.velocity_m_s.assign(3 * n, 0.0);
  s.angular_velocity_rad_s.assign(3 * n, 0.0);
  s.bond_failure.resize(sim.bonds.size());
  // A bond's state is kept by the rank that owns its row: the row of its first sphere.
  const std::size_t first = sim.rank_first_particle(), end = sim.rank_end_particle();
  for (std::size_t slot = first; slot < end; ++slot) copy_sphere(P, slot, s);
  for (std::size_t b = 0; b < sim.bonds.size(); ++b)
    if (static_cast<std::size_t>(sim.bonds.i[b]) >= first && static_cast<std::size_t>(sim.bonds.i[b]) < end)
      s.bond_failure[b] = static_cast<std::uint8_t>(sim.bonds.failure[b]);
  s.partial = sim.exchange != nullptr;
  s.rank_first_slot = first;
  s.rank_end_slot = end;
  return s;
}

template <int D>
void complete_snapshot(const Simulation<D>& sim, Snapshot& s) {
  if (!s.partial || !sim.exchange) return;
  std::vector<char> mine;
  for (std::size_t slot = s.rank_first_slot; slot < s.rank_end_slot; ++slot) {
    const std::size_t k = static_cast<std::size_t>(sim.particles.id[slot]);
    append_record(mine, static_cast<std::uint64_t>(k));
    for (int c = 0; c < 3; ++c) append_record(mine, s.position_m[3 * k + c]);
    for (int c = 0; c < 3; ++c) append_record(mine, s.velocity_m_s[3 * k + c]);
    for (int c = 0; c < 3; ++c) append_record(mine, s.angular_velocity_rad_s[3 * k + c]);
  }
  const auto bond_mark = mine.size();
  for (std::size_t b = 0; b < s.bond_failure.size(); ++b) {
    const auto i = static_cast<std::size_t>(sim.bonds.i[b]);
    if (i >= s.rank_first_slot && i < s.rank_end_slot) {
      append_record(mine, static_cast<std::uint64_t>(b));
      append_record(mine, s.bond_failure[b]);
    }
  }
  // Spheres and bonds as two gathers: a record's kind is then known from where it is.
  std::vector<char> spheres(mine.begin(), mine.begin() + static_cast<std::ptrdiff_t>(bond_mark));
  std::vector<char> bonds(mine.begin() + static_cast<std::ptrdiff_t>(bond_mark), mine.end());
  const std::vector<char> all_spheres = sim.exchange->gather_all(spheres);
  for (const char *in = all_spheres.data(), *e = in + all_spheres.size(); in < e;) {
    const auto k = static_cast<std::size_t>(take_record<std::uint64_t>(in));
    for (int c = 0; c < 3; ++c) s.position_m[3 * k + c] = take_record<double>(in);
    for (int c = 0; c < 3; ++c) s.velocity_m_s[3 * k + c] = take_record<double>(in);
    for (int c = 0; c < 3; ++c) s.angular_velocity_rad_s[3 * k + c] = take_record<double>(in);
  }
  const std::vector<char> all_bonds = sim.exchange->gather_all(bonds);
  for (const char *in = all_bonds.data(), *e = in + all_bonds.size(); in < e;) {
    const auto b = static_cast<std::size_t>(take_record<std::uint64_t>(in));
    s.bond_failure[b] = take_record<std::uint8_t>(in);
  }
  s.partial = false;
  s.rank_first_slot = 0;
  s.rank_end_slot = sim.particles.size();
}

void write_snapshot(RunFile& f, const std::string& name, const Snapshot& s) {
  const std::string g = "/snapshots/" + name;
  f.write_doubles(g + "/position", s.position_m, 3, "m");
  f.write_doubles(g + "/velocity", s.velocity_m_s, 3, "m/s");
  f.write_doubles(g + "/angular_velocity", s.angular_velocity_rad_s, 3, "rad/s");
  f.write_ints(g + "/bond_failure", s.bond_failure);
  f.set_number_attribute(g, "time", s.time_s);
  f.set_number_attribute(g, "step", static_cast<double>(s.step));
  for (const auto& [k, v] : s.attributes) f.set_number_attribute(g, k, v);
}

void link_final_state_snapshot(RunFile& f, const std::string& name, double time_s, std::int64_t step,
                               const std::vector<std::pair<std::string, double>>& attributes) {
  const std::string g = "/snapshots/" + name;
  f.link("/particles/position", g + "/position");
  f.link("/particles/velocity", g + "/velocity");
  f.link("/particles/angular_velocity", g + "/angular_velocity");
  f.link("/bonds/failure_mode", g + "/bond_failure");
  f.set_number_attribute(g, "time", time_s);
  f.set_number_attribute(g, "step", static_cast<double>(step));
  for (const auto& [k, v] : attributes) f.set_number_attribute(g, k, v);
}

template Snapshot take_snapshot<2>(const Simulation<2>&);
template Snapshot take_snapshot<3>(const Simulation<3>&);
template void complete_snapshot<2>(const Simulation<2>&, Snapshot&);
template void complete_snapshot<3>(const Simulation<3>&, Snapshot&);

}  // namespace kolsky
