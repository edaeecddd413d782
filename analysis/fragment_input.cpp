#include "fragment_input.hpp"

#include "io/run_file_reader.hpp"
#include "io/scene_reader.hpp"

namespace kolsky {

std::vector<std::string> snapshot_names(const std::string& path) {
  const RunFileReader f(path);
  std::vector<std::string> names;
  for (const auto& s : f.children("/snapshots"))
    if (f.has_dataset("/snapshots/" + s + "/position")) names.push_back(s);
  return names;
}

FragmentInput read_fragment_input(const std::string& path, const std::string& snapshot) {
  const RunFileReader f(path);
  const std::string g = "/snapshots/" + snapshot;
  if (!f.has_dataset(g + "/position")) {
    std::string have;
    for (const auto& s : snapshot_names(path)) have += (have.empty() ? "" : ", ") + s;
    throw InputError(path + ": no snapshot \"" + snapshot + "\" (it has: " + (have.empty() ? "none" : have) + ")");
  }
  if (!f.has_dataset("/particles/mass"))
    throw InputError(path + ": no /particles/mass (written by kolsky run of this version or later)");
  FragmentInput in;
  in.dimension = static_cast<int>(std::stod(f.text("/meta", "dimension")));
  in.position_m = f.doubles(g + "/position");
  in.radius_m = f.doubles("/particles/radius");
  in.mass_kg = f.doubles("/particles/mass");
  in.phase = f.ints("/particles/phase");
  in.clump = f.ints("/particles/clump");
  const auto ij = f.ints("/bonds/particles");
  const auto failure = f.ints(g + "/bond_failure");
  if (failure.size() * 2 != ij.size())
    throw InputError(path + ": " + g + "/bond_failure has " + std::to_string(failure.size()) + " bonds, /bonds/particles " +
                     std::to_string(ij.size() / 2));
  for (std::size_t b = 0; b < failure.size(); ++b) {
    in.bond_i.push_back(ij[2 * b]);
    in.bond_j.push_back(ij[2 * b + 1]);
    in.bond_intact.push_back(failure[b] == 0);
  }
  in.rigid_clumps = f.number_if("/meta", "rigid_clumps").value_or(0.0) > 0.0;
  if (in.position_m.size() != 3 * in.radius_m.size())
    throw InputError(path + ": " + g + "/position does not hold 3 values per particle");
  return in;
}

}  // namespace kolsky
