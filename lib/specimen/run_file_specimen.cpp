#include "run_file_specimen.hpp"

#include <algorithm>
#include <cmath>

#include "io/input_error.hpp"
#include "io/input_file.hpp"
#include "io/run_file_reader.hpp"
#include "sphere_csv.hpp"

namespace kolsky {

template <int D>
std::vector<ImportedBond> read_run_file_specimen(const std::string& path, const InterfaceTable& table, ParticleStore<D>& out) {
  require_input_file(path, "a run file (run.h5)");
  const RunFileReader f(path);
  auto fail = [&](const std::string& what) { throw InputError(path + ": " + what); };
  for (const char* d : {"/snapshots/initial/position", "/particles/radius", "/particles/phase", "/particles/clump",
                        "/particles/phase_names", "/bonds/particles", "/bonds/interface", "/bonds/initial_overlap",
                        "/bonds/interface_names", "/snapshots/initial/bond_failure"})
    if (!f.has_dataset(d)) fail(std::string("expected the dataset ") + d + " of a run file (docs/output.md), found none");
  const auto dims = f.text_or("/meta", "dimension", "?");
  if (dims != std::to_string(D)) fail("a " + dims + "D run's specimen; expected a " + std::to_string(D) + "D one for this scene");
  std::size_t cols = 0;
  const auto x = f.doubles("/snapshots/initial/position", &cols);
  const auto r = f.doubles("/particles/radius");
  const auto phase = f.ints("/particles/phase"), clump = f.ints("/particles/clump");
  const std::size_t n = r.size();
  if (cols != 3 || x.size() != 3 * n || phase.size() != n || clump.size() != n)
    fail("expected /snapshots/initial/position (N x 3), /particles/radius, phase and clump of one length N, found " +
         std::to_string(x.size()) + " values of positions for " + std::to_string(n) + " radii");
  // The run's phases and interfaces by name in this scene's table.
  std::vector<std::uint8_t> phase_of;
  for (const auto& name : f.strings("/particles/phase_names")) {
    const int k = table.phase_index(name);
    if (k < 0) fail("the run's phase \"" + name + "\": expected a phase of this scene's table with that name, found none");
    phase_of.push_back(static_cast<std::uint8_t>(k));
  }
  std::vector<std::uint8_t> interface_of;
  for (const auto& name : f.strings("/bonds/interface_names")) {
    const int k = table.interface_index(name);
    if (k < 0) fail("the run's interface \"" + name + "\": expected an interface of this scene's table with that name, found none");
    interface_of.push_back(static_cast<std::uint8_t>(k));
  }
  SphereRows rows;
  for (std::size_t i = 0; i < n; ++i) {
    if (phase[i] < 0 || static_cast<std::size_t>(phase[i]) >= phase_of.size())
      fail("/particles/phase[" + std::to_string(i) + "]: expected a phase of /particles/phase_names, found " + std::to_string(phase[i]));
    // A sphere's "line" in the messages: its row.
    rows.add({x[3 * i], x[3 * i + 1], x[3 * i + 2], r[i]}, phase_of[static_cast<std::size_t>(phase[i])],
             static_cast<std::int32_t>(clump[i]), static_cast<int>(i));
  }
  // The spheres' velocities as the run started (a sphere list may give them); at rest: none kept.
  if (f.has_dataset("/snapshots/initial/velocity")) {
    const auto v = f.doubles("/snapshots/initial/velocity");
    if (v.size() != 3 * n) fail("expected /snapshots/initial/velocity of N x 3 values, N = " + std::to_string(n));
    if (std::any_of(v.begin(), v.end(), [](double c) { return c != 0.0; }))
      for (std::size_t i = 0; i < n; ++i) rows.velocity.push_back({v[3 * i], v[3 * i + 1], v[3 * i + 2]});
  }
  take_sphere_rows(path + " (rows of /snapshots/initial)", rows, out);
  const auto pairs = f.ints("/bonds/particles");
  const auto iface = f.ints("/bonds/interface");
  const auto u0 = f.doubles("/bonds/initial_overlap");
  const auto failure = f.ints("/snapshots/initial/bond_failure");
  const std::size_t m = iface.size();
  if (pairs.size() != 2 * m || u0.size() != m || failure.size() != m)
    fail("expected /bonds/particles (M x 2), interface, initial_overlap and /snapshots/initial/bond_failure of one length M");
  // Bonds with values of their own: every bond's, as kOwnValueFields lists them.
  std::vector<std::vector<double>> own;
  if (f.has_dataset(kOwnValueFields[0].dataset))
    for (const auto& v : kOwnValueFields) {
      const std::string d = v.dataset;
      if (!f.has_dataset(d)) fail("expected the dataset " + d + " beside " + kOwnValueFields[0].dataset + ", found none");
      own.push_back(f.doubles(d));
      if (own.back().size() != m) fail("expected " + d + " of one value per bond (" + std::to_string(m) + ")");
    }
  std::vector<ImportedBond> bonds;
  bonds.reserve(m);
  for (std::size_t b = 0; b < m; ++b) {
    const auto i = pairs[2 * b], j = pairs[2 * b + 1];
    if (i < 0 || j < 0 || static_cast<std::size_t>(i) >= n || static_cast<std::size_t>(j) >= n || i == j)
      fail("/bonds/particles[" + std::to_string(b) + "]: expected two different spheres of the run, found " + std::to_string(i) + ", " +
           std::to_string(j));
    if (iface[b] < 0 || static_cast<std::size_t>(iface[b]) >= interface_of.size())
      fail("/bonds/interface[" + std::to_string(b) + "]: expected an interface of /bonds/interface_names");
    bonds.push_back({static_cast<std::int32_t>(std::min(i, j)), static_cast<std::int32_t>(std::max(i, j)),
                     interface_of[static_cast<std::size_t>(iface[b])], u0[b], failure[b] == static_cast<std::int64_t>(FailureMode::cut), {},
                     std::nullopt});
    if (!own.empty()) {
      ContactParams p = table[bonds.back().interface_type];
      for (std::size_t k = 0; k < own.size(); ++k) p.*kOwnValueFields[k].field = own[k][b];
      bonds.back().own_params = p;
    }
  }
  return bonds;
}

template std::vector<ImportedBond> read_run_file_specimen<2>(const std::string&, const InterfaceTable&, ParticleStore<2>&);
template std::vector<ImportedBond> read_run_file_specimen<3>(const std::string&, const InterfaceTable&, ParticleStore<3>&);

}  // namespace kolsky
