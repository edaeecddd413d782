#include "run_output.hpp"

#include <algorithm>
#include <cstdint>
#include <sstream>

#include "specimen/run_file_specimen.hpp"

namespace kolsky {

template <int D>
std::string broken_fractions_line(const Simulation<D>& sim) {
  const auto& table = sim.interfaces.interfaces();
  std::vector<std::size_t> initial(table.size(), 0);
  for (auto t : sim.bonds.interface_type) ++initial[t];
  std::ostringstream o;
  o << "  broken bonds by interface (% of its initial bonds, tensile + shear):";
  for (std::size_t k = 0; k < table.size(); ++k) {
    if (initial[k] == 0) continue;
    const double t = 100.0 * sim.broken[k * 2] / initial[k], s = 100.0 * sim.broken[k * 2 + 1] / initial[k];
    o << " " << table[k].name << " " << t + s << " (" << t << " + " << s << ")";
  }
  return o.str();
}

namespace {

// Specimen order (the id given when built or imported), not memory order.
template <int D>
std::vector<std::size_t> slots_by_id(const ParticleStore<D>& P) {
  std::vector<std::size_t> slot(P.size());
  for (std::size_t s = 0; s < P.size(); ++s) slot[P.id[s]] = s;
  return slot;
}

}  // namespace

template <int D>
void write_specimen(RunFile& f, const Simulation<D>& sim) {
  const auto& P = sim.particles;
  const std::size_t n = P.size();
  const auto slot = slots_by_id(P);
  // One array at a time, each in its own type: a specimen of millions of spheres and bonds holds
  // one array's copy beside the engine.
  {
    std::vector<double> values(n);
    for (std::size_t k = 0; k < n; ++k) values[k] = P.radius[slot[k]];
    f.write_doubles("/particles/radius", values, 1, "m");
    for (std::size_t k = 0; k < n; ++k) values[k] = P.mass[slot[k]] / sim.mass_scale;  // unscaled: the real mass
    f.write_doubles("/particles/mass", values, 1, "kg");  // the sphere's own (a rigid clump's member too), unscaled
  }
  {
    std::vector<std::uint8_t> phase(n);
    for (std::size_t k = 0; k < n; ++k) phase[k] = P.phase[slot[k]];
    f.write_ints("/particles/phase", phase);
  }
  {
    std::vector<std::int32_t> clump(n);
    for (std::size_t k = 0; k < n; ++k) clump[k] = P.clump[slot[k]];
    f.write_ints("/particles/clump", clump);
  }
  const auto& B = sim.bonds;
  {
    std::vector<std::int32_t> ij(2 * B.size());
    for (std::size_t b = 0; b < B.size(); ++b) {
      ij[2 * b] = P.id[B.i[b]];
      ij[2 * b + 1] = P.id[B.j[b]];
    }
    f.write_ints("/bonds/particles", ij, 2);
  }
  f.write_ints("/bonds/interface", B.interface_type);
  // As the bonds were made (a yielding bond's U_0 moves later: /bonds/plastic_stretch).
  f.write_doubles("/bonds/initial_overlap", B.as_built_overlap_m.empty() ? B.initial_overlap_m : B.as_built_overlap_m, 1,
                  "m");
  if (B.has_own_params()) {
    // Bonds with values of their own: as kOwnValueFields lists them, so that a specimen read back
    // from here (particles.source = "run") is the same to the bit.
    std::vector<double> values(B.size());
    for (const auto& v : kOwnValueFields) {
      for (std::size_t b = 0; b < B.size(); ++b) values[b] = B.own_params[b].*v.field;
      f.write_doubles(v.dataset, values, 1, v.unit);
    }
  }
  std::vector<std::string> names, phases;
  for (const auto& ip : sim.interfaces.interfaces()) names.push_back(ip.name);
  for (const auto& ph : sim.interfaces.phases()) phases.push_back(ph.name);
  f.write_strings("/bonds/interface_names", names);
  f.write_strings("/particles/phase_names", phases);
}

template <int D>
void write_final_state(RunFile& f, const Simulation<D>& sim) {
  const auto& P = sim.particles;
  const std::size_t n = P.size();
  const auto slot = slots_by_id(P);
  // One array at a time through one buffer: a specimen of millions of spheres holds one copy of a
  // vector field beside the engine, not three.
  std::vector<double> field(3 * n, 0.0);
  auto write_field = [&](const char* name, const char* unit, auto&& value_of) {
    std::fill(field.begin(), field.end(), 0.0);
    for (std::size_t k = 0; k < n; ++k) value_of(slot[k], &field[3 * k]);
    f.write_doubles(name, field, 3, unit);
  };
  write_field("/particles/position", "m", [&](std::size_t s, double* out) {
    for (int c = 0; c < D; ++c) out[c] = P.position[s][c];
  });
  write_field("/particles/velocity", "m/s", [&](std::size_t s, double* out) {
    for (int c = 0; c < D; ++c) out[c] = P.velocity[s][c];
  });
  write_field("/particles/angular_velocity", "rad/s", [&](std::size_t s, double* out) {
    if constexpr (D == 2) out[2] = P.angular_velocity[s];
    else
      for (int c = 0; c < 3; ++c) out[c] = P.angular_velocity[s][c];
  });
  field = {};
  f.set_number_attribute("/meta", "rigid_clumps", static_cast<double>(sim.clumps.size()));
  const auto& B = sim.bonds;
  f.write_ints("/bonds/step_broken", B.step_broken);
  std::vector<std::uint8_t> mode(B.size());
  for (std::size_t b = 0; b < B.size(); ++b) mode[b] = static_cast<std::uint8_t>(B.failure[b]);
  f.write_ints("/bonds/failure_mode", mode);
  // A yielding bond's U_0 is now /bonds/initial_overlap less this.
  if (!B.plastic_stretch_m.empty()) f.write_doubles("/bonds/plastic_stretch", B.plastic_stretch_m, 1, "m");
  std::vector<std::string> stage;
  std::vector<double> seconds;
  for (const auto& s : sim.pipeline.stages()) {
    stage.push_back(s.name);
    seconds.push_back(s.seconds);
  }
  f.write_strings("/pipeline/stage", stage);
  f.write_doubles("/pipeline/seconds", seconds, 1, "s");
}

template <int D>
std::uint64_t final_output_bytes(const Simulation<D>& sim) {
  const double n = static_cast<double>(sim.particles.size()), m = static_cast<double>(sim.bonds.size());
  // The final state (3 vectors a sphere, 2 integers a bond), four more snapshots (3 vectors a sphere,
  // 1 integer a bond), half as much again for the file's own structure, and 4 MiB for the rest
  // (a loading's signals and curves, attributes).
  const double bytes = 1.5 * ((n * 72.0 + m * 16.0) + 4.0 * (n * 72.0 + m * 8.0)) + 4.0 * (1 << 20);
  return static_cast<std::uint64_t>(bytes);
}

template void write_specimen<2>(RunFile&, const Simulation<2>&);
template void write_specimen<3>(RunFile&, const Simulation<3>&);
template void write_final_state<2>(RunFile&, const Simulation<2>&);
template void write_final_state<3>(RunFile&, const Simulation<3>&);
template std::uint64_t final_output_bytes<2>(const Simulation<2>&);
template std::uint64_t final_output_bytes<3>(const Simulation<3>&);
template std::string broken_fractions_line<2>(const Simulation<2>&);
template std::string broken_fractions_line<3>(const Simulation<3>&);

}  // namespace kolsky
