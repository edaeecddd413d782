#include "snapshot.hpp"

namespace kolsky {

template <int D>
Snapshot take_snapshot(const Simulation<D>& sim) {
  sim.share_state();  // a run split over ranks: every rank's spheres and bonds (a collective step)
  const auto& P = sim.particles;
  const std::size_t n = P.size();
  Snapshot s;
  s.time_s = sim.time_s;
  s.step = sim.step;
  s.position_m.assign(3 * n, 0.0);
  s.velocity_m_s.assign(3 * n, 0.0);
  s.angular_velocity_rad_s.assign(3 * n, 0.0);
  for (std::size_t slot = 0; slot < n; ++slot) {
    const std::size_t k = static_cast<std::size_t>(P.id[slot]);
    for (int c = 0; c < D; ++c) {
      s.position_m[3 * k + c] = P.position[slot][c];
      s.velocity_m_s[3 * k + c] = P.velocity[slot][c];
    }
    if constexpr (D == 2) s.angular_velocity_rad_s[3 * k + 2] = P.angular_velocity[slot];
    else
      for (int c = 0; c < 3; ++c) s.angular_velocity_rad_s[3 * k + c] = P.angular_velocity[slot][c];
  }
  s.bond_failure.resize(sim.bonds.size());
  for (std::size_t b = 0; b < sim.bonds.size(); ++b) s.bond_failure[b] = static_cast<std::uint8_t>(sim.bonds.failure[b]);
  return s;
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

}  // namespace kolsky
