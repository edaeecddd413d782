#include "lammps_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "io/checked_number.hpp"
#include "io/input_error.hpp"
#include "io/input_file.hpp"
#include "io/text_output.hpp"
#include "sphere_csv.hpp"

namespace kolsky {

namespace {

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream in(line.substr(0, line.find('#')));
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  return w;
}

// The section keywords of a data file (read_data), one or two words.
bool is_section(const std::vector<std::string>& w) {
  static const std::set<std::string> one = {"Atoms", "Velocities", "Masses", "Bonds", "Angles", "Dihedrals", "Impropers",
                                            "Ellipsoids", "Lines", "Triangles", "Bodies"};
  static const std::set<std::string> two = {"Pair", "PairIJ", "Bond", "Angle", "Dihedral", "Improper", "BondBond",
                                            "BondAngle", "MiddleBondTorsion", "EndBondTorsion", "AngleTorsion",
                                            "AngleAngleTorsion", "BondBond13", "AngleAngle"};
  return !w.empty() && (one.count(w[0]) || (two.count(w[0]) && w.size() > 1 && w[1] == "Coeffs"));
}

}  // namespace

template <int D>
std::vector<ImportedBond> read_lammps_data(const std::string& path, const std::vector<std::uint8_t>& phase_of_type,
                                           const std::vector<std::uint8_t>& interface_of_type, const InterfaceTable& table,
                                           ParticleStore<D>& out) {
  require_input_file(path, "a LAMMPS data file");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the LAMMPS data file");
  auto fail = [&](int line, const std::string& what) { throw InputError(path + ":" + std::to_string(line) + ": " + what); };
  auto integer = [&](int line, const std::string& text, const std::string& what, std::int64_t lo, std::int64_t hi) {
    const auto k = parse_integer(text);
    if (!k || *k < lo || *k > hi)
      fail(line, what + ": expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", found \"" + text + "\"");
    return *k;
  };
  auto number = [&](int line, const std::string& text, const std::string& what) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v)) fail(line, what + ": expected a finite number, found \"" + text + "\"");
    return v;
  };
  std::string line;
  int ln = 1;
  std::getline(in, line);  // the title
  std::int64_t atoms = -1, bonds_declared = 0, atom_types = 0, bond_types = 0;
  std::string section, atom_style;
  int section_line = 0;
  std::vector<std::int64_t> atom_ids;
  SphereRows rows;
  std::vector<std::array<std::int64_t, 4>> bond_rows;  // type, atom 1, atom 2, line
  const std::int64_t big = INT32_MAX;
  while (std::getline(in, line)) {
    ++ln;
    const auto w = words_of(line);
    if (w.empty()) continue;
    if (is_section(w)) {
      section = w[0];
      section_line = ln;
      if (section == "Atoms") {
        const auto hash = line.find('#');
        atom_style = hash == std::string::npos ? "" : words_of(line.substr(hash + 1) + " ").empty() ? "" : [&] {
          std::istringstream s(line.substr(hash + 1));
          std::string t;
          s >> t;
          return t;
        }();
        if (!atom_style.empty() && atom_style != "sphere" && atom_style != "bpm/sphere")
          fail(ln, "Atoms: expected atom_style sphere or bpm/sphere, found \"" + atom_style + "\"");
      }
      continue;
    }
    if (section.empty()) {  // the header
      if (w.size() == 2 && w[1] == "atoms") atoms = integer(ln, w[0], "atoms", 1, big);
      else if (w.size() == 2 && w[1] == "bonds") bonds_declared = integer(ln, w[0], "bonds", 0, big);
      else if (w.size() == 3 && w[1] == "atom" && w[2] == "types") atom_types = integer(ln, w[0], "atom types", 1, 255);
      else if (w.size() == 3 && w[1] == "bond" && w[2] == "types") bond_types = integer(ln, w[0], "bond types", 0, 255);
      continue;  // box bounds, tilt factors and counts of what spheres do not have
    }
    if (section == "Atoms") {
      if (atom_style.empty()) {
        if (w.size() == 7 || w.size() == 10) atom_style = "sphere";
        else if (w.size() == 8 || w.size() == 11) atom_style = "bpm/sphere";
        else fail(ln, "Atoms: expected the columns of atom_style bpm/sphere (8, or 11 with image flags) or sphere (7 or 10), found " +
                          std::to_string(w.size()));
      }
      const bool bpm = atom_style == "bpm/sphere";
      const std::size_t base = bpm ? 8 : 7;
      if (w.size() != base && w.size() != base + 3)
        fail(ln, "Atoms: expected " + std::to_string(base) + " columns of atom_style " + atom_style + " (or " +
                     std::to_string(base + 3) + " with image flags), found " + std::to_string(w.size()));
      atom_ids.push_back(integer(ln, w[0], "atom-ID", 1, INT64_MAX));
      std::int32_t clump = -1;
      std::size_t c = 1;
      if (bpm) clump = static_cast<std::int32_t>(integer(ln, w[c++], "molecule-ID", 0, big)) - 1;
      const auto type = integer(ln, w[c++], "atom-type", 1, atom_types > 0 ? atom_types : 255);
      const auto n_phases = phase_of_type.empty() ? table.phases().size() : phase_of_type.size();
      if (static_cast<std::size_t>(type) > n_phases)
        fail(ln, "atom-type " + std::to_string(type) + ": expected a type with a phase (particles.lammps.atom_types, 1 to " +
                     std::to_string(n_phases) + ")");
      const double diameter = number(ln, w[c++], "diameter");
      if (!(diameter > 0.0)) fail(ln, "diameter: expected a sphere (> 0), found \"" + w[c - 1] + "\"");
      ++c;  // the density: the phase's
      std::array<double, 4> v{};
      for (int k = 0; k < 3; ++k) v[k] = number(ln, w[c + static_cast<std::size_t>(k)], std::string(1, static_cast<char>('x' + k)));
      if (D == 2 && v[2] != 0.0) fail(ln, "z: a 2D scene needs z = 0, found \"" + w[c + 2] + "\"");
      v[3] = 0.5 * diameter;
      rows.add(v, phase_of_type.empty() ? static_cast<std::uint8_t>(type - 1) : phase_of_type[static_cast<std::size_t>(type - 1)],
               clump, ln);
    } else if (section == "Bonds") {
      if (w.size() != 4) fail(ln, "Bonds: expected bond-ID bond-type atom-1 atom-2, found " + std::to_string(w.size()) + " columns");
      const auto n_ifaces = interface_of_type.empty() ? table.interfaces().size() : interface_of_type.size();
      const auto type = integer(ln, w[1], "bond-type", 1, static_cast<std::int64_t>(n_ifaces));
      bond_rows.push_back({type, integer(ln, w[2], "atom-1", 1, INT64_MAX), integer(ln, w[3], "atom-2", 1, INT64_MAX), ln});
    }
  }
  if (atoms < 0) fail(ln, "expected a header line \"N atoms\", found none");
  if (static_cast<std::int64_t>(rows.xyzr.size()) != atoms)
    fail(section_line, "expected " + std::to_string(atoms) + " atoms (the header's count), found " + std::to_string(rows.xyzr.size()) +
                           " in the Atoms section");
  if (static_cast<std::int64_t>(bond_rows.size()) != bonds_declared)
    fail(ln, "expected " + std::to_string(bonds_declared) + " bonds (the header's count), found " + std::to_string(bond_rows.size()));
  (void)bond_types;
  std::map<std::int64_t, std::int32_t> row_of_atom;
  for (std::size_t k = 0; k < atom_ids.size(); ++k)
    if (!row_of_atom.emplace(atom_ids[k], static_cast<std::int32_t>(k)).second)
      fail(rows.line[k], "atom-ID " + std::to_string(atom_ids[k]) + " twice; expected each atom once");
  take_sphere_rows(path, rows, out);
  std::vector<ImportedBond> bonds;
  std::set<std::pair<std::int32_t, std::int32_t>> seen;
  for (const auto& [type, a, b, at] : bond_rows) {
    const auto ia = row_of_atom.find(a), ib = row_of_atom.find(b);
    const int l = static_cast<int>(at);
    if (ia == row_of_atom.end()) fail(l, "atom-1: expected an atom-ID of the Atoms section, found " + std::to_string(a));
    if (ib == row_of_atom.end()) fail(l, "atom-2: expected an atom-ID of the Atoms section, found " + std::to_string(b));
    ImportedBond bond{std::min(ia->second, ib->second), std::max(ia->second, ib->second),
                      interface_of_type.empty() ? static_cast<std::uint8_t>(type - 1) : interface_of_type[static_cast<std::size_t>(type - 1)],
                      NAN, false, {}, std::nullopt};
    if (bond.i == bond.j) fail(l, "expected two different atoms, found atom " + std::to_string(a) + " bonded to itself");
    if (!seen.emplace(bond.i, bond.j).second)
      fail(l, "atoms " + std::to_string(a) + " and " + std::to_string(b) + " bonded twice; expected one bond per pair");
    bonds.push_back(bond);
  }
  return bonds;
}

template <int D>
std::string write_lammps_data(const Simulation<D>& sim, const std::string& dir) {
  const auto& P = sim.particles;
  const auto& table = sim.interfaces;
  const std::size_t n = P.size();
  std::vector<std::size_t> slot(n);
  for (std::size_t s = 0; s < n; ++s) slot[static_cast<std::size_t>(P.id[s])] = s;
  if (sim.bonds.has_own_params())
    throw InputError(dir + "/specimen.data: the specimen's bonds carry values of their own, which a LAMMPS data file cannot hold "
                           "(its bond coefficients are one set per bond type); write --format csv, whose bonds.csv lists each bond's");
  std::size_t bonds = 0;
  for (auto f : sim.bonds.failure) bonds += f != FailureMode::cut;
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY}, r_max = 0.0;
  for (std::size_t s = 0; s < n; ++s) {
    r_max = std::max(r_max, P.radius[s]);
    for (int k = 0; k < D; ++k) {
      lo[k] = std::min(lo[k], P.position[s][k] - P.radius[s]);
      hi[k] = std::max(hi[k], P.position[s][k] + P.radius[s]);
    }
  }
  if (D == 2) lo[2] = -r_max, hi[2] = r_max;  // a thin box across the plane z = 0
  const std::string path = dir + "/specimen.data";
  TextFile f(path);
  f.line("Kolsky specimen: %zu spheres, %zu bonds; atom type k = phase k of phases.csv, bond type k = interface k; SI units\n\n", n,
         bonds);
  f.line("%zu atoms\n%zu bonds\n%zu atom types\n%zu bond types\n\n", n, bonds, table.phases().size(), table.interfaces().size());
  const char* axes[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) f.line("%.17g %.17g %slo %shi\n", lo[k], hi[k], axes[k], axes[k]);
  f.line("%s", "\nAtoms # bpm/sphere\n\n");
  for (std::size_t k = 0; k < n; ++k) {
    const auto s = slot[k];
    const auto& x = P.position[s];
    f.line("%zu %d %d %.17g %.17g %.17g %.17g %.17g\n", k + 1, static_cast<int>(P.clump[s]) + 1, static_cast<int>(P.phase[s]) + 1,
           2.0 * P.radius[s], table.phases()[P.phase[s]].density_kg_m3, x[0], x[1], D == 3 ? x[D - 1] : 0.0);
  }
  if (bonds > 0) {
    f.line("%s", "\nBonds\n\n");
    std::size_t id = 0;
    for (std::size_t b = 0; b < sim.bonds.size(); ++b) {
      if (sim.bonds.failure[b] == FailureMode::cut) continue;
      f.line("%zu %d %d %d\n", ++id, static_cast<int>(sim.bonds.interface_type[b]) + 1, static_cast<int>(P.id[sim.bonds.i[b]]) + 1,
             static_cast<int>(P.id[sim.bonds.j[b]]) + 1);
    }
  }
  f.close();
  return path;
}

template std::vector<ImportedBond> read_lammps_data<2>(const std::string&, const std::vector<std::uint8_t>&,
                                                       const std::vector<std::uint8_t>&, const InterfaceTable&, ParticleStore<2>&);
template std::vector<ImportedBond> read_lammps_data<3>(const std::string&, const std::vector<std::uint8_t>&,
                                                       const std::vector<std::uint8_t>&, const InterfaceTable&, ParticleStore<3>&);
template std::string write_lammps_data<2>(const Simulation<2>&, const std::string&);
template std::string write_lammps_data<3>(const Simulation<3>&, const std::string&);

}  // namespace kolsky
