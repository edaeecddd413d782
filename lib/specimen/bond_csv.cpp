#include "bond_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>

#include "engine/contact_formulas.hpp"
#include "io/checked_number.hpp"
#include "io/csv_line.hpp"
#include "io/input_file.hpp"

namespace kolsky {

namespace {

const std::vector<std::string> kRequired = {"i", "j", "interface"};
const std::vector<std::string> kOptional = {"U_0_m", "state", "k_n_N_per_m", "k_s_N_per_m", "tensile_strength_N", "cohesion_N",
                                            "tan_friction"};

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// 1e-9: a value written with 17 digits and computed again from the interface agrees to a few
// ulps; another code's rounding of its own inputs stays far inside it, a different value far outside.
bool same_value(double given, double expected) {
  return std::abs(given - expected) <= 1e-9 * std::max(std::abs(given), std::abs(expected));
}

}  // namespace

BondValues interface_bond_values(const ContactParams& ip, double r_a, double r_b) {
  const double r_min = std::min(r_a, r_b);
  const double kn = contact::normal_stiffness(ip.E_c_Pa, r_a, r_b, r_a + r_b);
  return {kn, contact::shear_stiffness(ip.nu_c, kn), contact::tensile_strength(ip.T_Pa, r_min),
          contact::bond_shear_strength(ip.C_Pa, r_min, 0.0, ip.tan_mu) /* its cohesion: at F_n = 0 */, ip.tan_mu};
}

void take_own_values(ImportedBond& bond, const BondValues& given, const ContactParams& iface, double r_a, double r_b) {
  const BondValues has = interface_bond_values(iface, r_a, r_b);
  auto take = [](double g, double h, double& own) {
    if (!std::isnan(g) && !same_value(g, h)) own = g;
  };
  take(given.k_n_N_per_m, has.k_n_N_per_m, bond.own.k_n_N_per_m);
  take(given.k_s_N_per_m, has.k_s_N_per_m, bond.own.k_s_N_per_m);
  take(given.tensile_strength_N, has.tensile_strength_N, bond.own.tensile_strength_N);
  take(given.cohesion_N, has.cohesion_N, bond.own.cohesion_N);
  take(given.tan_friction, has.tan_friction, bond.own.tan_friction);
}

template <int D>
std::vector<ImportedBond> read_bond_csv(const std::string& path, const InterfaceTable& table, const ParticleStore<D>& spheres) {
  require_input_file(path, "a bond list (CSV)");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the bond list");
  auto fail = [&](int line, const std::string& what) { throw InputError(path + ":" + std::to_string(line) + ": " + what); };
  std::string line;
  int ln = 0;
  read_header_line(in, line, ln);
  const auto header = split_csv_line(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t k = 0; k < header.size(); ++k) {
    const auto& h = header[k];
    if (std::find(kRequired.begin(), kRequired.end(), h) == kRequired.end() &&
        std::find(kOptional.begin(), kOptional.end(), h) == kOptional.end())
      fail(ln, "unknown column \"" + h + "\" in the header; expected " + joined(kRequired) + " and any of " + joined(kOptional));
    if (!column.emplace(h, k).second) fail(ln, "column \"" + h + "\" twice in the header");
  }
  for (const auto& h : kRequired)
    if (!column.count(h)) fail(ln, "expected a header with the columns " + joined(kRequired) + ", found none named \"" + h + "\"");
  const auto n = static_cast<std::int64_t>(spheres.size());
  std::vector<ImportedBond> out;
  std::set<std::pair<std::int32_t, std::int32_t>> seen;
  while (std::getline(in, line)) {
    ++ln;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto c = split_csv_line(line);
    if (c.size() != header.size())
      fail(ln, "expected " + std::to_string(header.size()) + " comma-separated values, found " + std::to_string(c.size()));
    auto row = [&](const char* name) {
      const auto& text = c[column.at(name)];
      const auto k = parse_integer(text);
      if (!k || *k < 0 || *k >= n)
        fail(ln, std::string("column ") + name + ": expected a row of the sphere list, 0 to " + std::to_string(n - 1) + ", found \"" +
                     text + "\"");
      return static_cast<std::int32_t>(*k);
    };
    auto number = [&](const std::string& name) {
      const auto& text = c[column.at(name)];
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(v))
        fail(ln, "column " + name + ": expected a finite number, found \"" + text + "\"");
      return v;
    };
    ImportedBond b{};
    b.i = row("i");
    b.j = row("j");
    if (b.i == b.j) fail(ln, "expected two different spheres, found i = j = " + std::to_string(b.i));
    if (b.i > b.j) std::swap(b.i, b.j);
    if (!seen.emplace(b.i, b.j).second)
      fail(ln, "the pair " + std::to_string(b.i) + ", " + std::to_string(b.j) + " bonded twice; expected one bond per pair");
    const auto& iface = c[column.at("interface")];
    int k = table.interface_index(iface);
    if (k < 0)
      if (const auto idx = parse_integer(iface); idx && *idx >= 0 && *idx < static_cast<std::int64_t>(table.interfaces().size()))
        k = static_cast<int>(*idx);
    if (k < 0) fail(ln, "column interface: expected an interface name or index of the scene's table, found \"" + iface + "\"");
    b.interface_type = static_cast<std::uint8_t>(k);
    b.u0_m = NAN;
    if (column.count("U_0_m") && !c[column.at("U_0_m")].empty()) b.u0_m = number("U_0_m");
    if (column.count("state")) {
      const auto& s = c[column.at("state")];
      if (s != "intact" && s != "cut" && !s.empty()) fail(ln, "column state: expected \"intact\" or \"cut\", found \"" + s + "\"");
      b.cut = s == "cut";
    }
    // The list's values, against those the interface gives this bond (eqs. 3, 6).
    BondValues given;
    const std::pair<const char*, double*> value_columns[] = {{"k_n_N_per_m", &given.k_n_N_per_m},
                                                             {"k_s_N_per_m", &given.k_s_N_per_m},
                                                             {"tensile_strength_N", &given.tensile_strength_N},
                                                             {"cohesion_N", &given.cohesion_N},
                                                             {"tan_friction", &given.tan_friction}};
    for (const auto& [name, value] : value_columns) {
      if (!column.count(name) || c[column.at(name)].empty()) continue;
      *value = number(name);
      const bool positive = value == &given.k_n_N_per_m;  // a bond without normal stiffness is no bond
      if (positive ? !(*value > 0.0) : !(*value >= 0.0))
        fail(ln, std::string("column ") + name + ": expected a number " + (positive ? "> 0" : ">= 0") + ", found " + c[column.at(name)]);
    }
    take_own_values(b, given, table[b.interface_type], spheres.radius[b.i], spheres.radius[b.j]);
    out.push_back(b);
  }
  return out;
}

ContactParams own_bond_params(const ContactParams& iface, const BondValues& own, double r_a, double r_b) {
  ContactParams p = iface;
  const double r_min = std::min(r_a, r_b), r_min2 = r_min * r_min;
  // Eq. 3 read backwards: the E_c that gives K_n at these radii; nu_c the ratio K_s / K_n.
  const double kn = std::isnan(own.k_n_N_per_m) ? contact::normal_stiffness(iface.E_c_Pa, r_a, r_b, r_a + r_b) : own.k_n_N_per_m;
  if (!std::isnan(own.k_n_N_per_m)) p.E_c_Pa = kn * (r_a + r_b) / (2.0 * r_a * r_b);
  if (!std::isnan(own.k_s_N_per_m)) p.nu_c = own.k_s_N_per_m / kn;
  // Eq. 6 read backwards: the strengths per R^2.
  if (!std::isnan(own.tensile_strength_N)) p.T_Pa = own.tensile_strength_N / r_min2;
  if (!std::isnan(own.cohesion_N)) p.C_Pa = own.cohesion_N / r_min2;
  if (!std::isnan(own.tan_friction)) p.tan_mu = own.tan_friction;
  return p;
}

template <int D>
ListedBonds bonds_from_list(const ParticleStore<D>& p, const std::vector<ImportedBond>& list,
                            const std::vector<std::int32_t>& slot_of_row, const InterfaceTable& table, BondTable& bonds) {
  ListedBonds out;
  auto& rep = out.report;
  rep.per_interface.assign(InterfaceTable::kMaxInterfaces, 0);
  bool own = false;
  for (const auto& l : list) own = own || l.has_own();
  for (const auto& l : list) {
    const auto a = slot_of_row[static_cast<std::size_t>(l.i)], b = slot_of_row[static_cast<std::size_t>(l.j)];
    if (a < 0 || b < 0) {
      ++out.dropped;
      continue;
    }
    const double rs = p.radius[a] + p.radius[b];
    const double d = (p.position[b] - p.position[a]).norm();
    bonds.add(a, b, l.interface_type, std::isnan(l.u0_m) ? rs - d : l.u0_m);
    if (own) {
      const auto& iface = table[l.interface_type];
      const ContactParams own_p = l.own_params ? *l.own_params : own_bond_params(iface, l.own, p.radius[a], p.radius[b]);
      bonds.own_params.push_back(own_p);
      out.own_values += own_p.E_c_Pa != iface.E_c_Pa || own_p.nu_c != iface.nu_c || own_p.tan_mu != iface.tan_mu ||
                        own_p.C_Pa != iface.C_Pa || own_p.T_Pa != iface.T_Pa;
    }
    if (l.cut) {
      bonds.failure.back() = FailureMode::cut;
      continue;
    }
    ++rep.per_interface[l.interface_type];
    ++rep.bonds;
    rep.equivalent_range = std::max(rep.equivalent_range, d / rs);
  }
  rep.coordination = p.size() ? 2.0 * static_cast<double>(rep.bonds) / static_cast<double>(p.size()) : 0.0;
  return out;
}

template std::vector<ImportedBond> read_bond_csv<2>(const std::string&, const InterfaceTable&, const ParticleStore<2>&);
template std::vector<ImportedBond> read_bond_csv<3>(const std::string&, const InterfaceTable&, const ParticleStore<3>&);
template ListedBonds bonds_from_list<2>(const ParticleStore<2>&, const std::vector<ImportedBond>&, const std::vector<std::int32_t>&,
                                        const InterfaceTable&, BondTable&);
template ListedBonds bonds_from_list<3>(const ParticleStore<3>&, const std::vector<ImportedBond>&, const std::vector<std::int32_t>&,
                                        const InterfaceTable&, BondTable&);

}  // namespace kolsky
