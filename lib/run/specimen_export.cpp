#include "specimen_export.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "engine/contact_formulas.hpp"
#include "specimen/bond_csv.hpp"
#include "io/text_output.hpp"

namespace kolsky {

template <int D>
SpecimenFiles write_specimen_csv(const Simulation<D>& sim, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) throw OutputError(dir + ": cannot create the directory (" + ec.message() + ")");
  const auto& P = sim.particles;
  const auto& table = sim.interfaces;
  const std::size_t n = P.size();
  std::vector<std::size_t> slot(n);
  for (std::size_t s = 0; s < n; ++s) slot[static_cast<std::size_t>(P.id[s])] = s;
  SpecimenFiles out{dir + "/spheres.csv", dir + "/bonds.csv", dir + "/phases.csv"};

  TextFile spheres(out.spheres);
  spheres.line("# %zu spheres in specimen order (row k = particle id k), SI units; kolsky's sphere list\n", n);
  // Velocities only when the specimen has some (a sphere list gave them): a specimen at rest keeps the six columns.
  const bool moving = std::any_of(P.velocity.begin(), P.velocity.end(), [](const auto& v) { return v.squaredNorm() > 0.0; });
  spheres.line(moving ? "x,y,z,r,phase,clump,vx,vy,vz\n" : "x,y,z,r,phase,clump\n");
  for (std::size_t k = 0; k < n; ++k) {
    const auto s = slot[k];
    const auto& x = P.position[s];
    spheres.line(moving ? "%.17g,%.17g,%.17g,%.17g,%s,%d," : "%.17g,%.17g,%.17g,%.17g,%s,%d\n", x[0], x[1], D == 3 ? x[D - 1] : 0.0,
                 P.radius[s], table.phases()[P.phase[s]].name.c_str(), static_cast<int>(P.clump[s]));
    if (moving) {
      const auto& v = P.velocity[s];
      spheres.line("%.17g,%.17g,%.17g\n", v[0], v[1], D == 3 ? v[D - 1] : 0.0);
    }
  }
  spheres.close();

  const auto& B = sim.bonds;
  TextFile bonds(out.bonds);
  bonds.line("# %zu bonds; i, j: rows of spheres.csv; U_0 the overlap the bond is stress-free at (as made); state: intact, or cut by a notch; the law's values per bond\n",
             B.size());
  bonds.line("i,j,interface,U_0_m,state,k_n_N_per_m,k_s_N_per_m,tensile_strength_N,cohesion_N,tan_friction\n");
  for (std::size_t b = 0; b < B.size(); ++b) {
    const auto i = static_cast<std::size_t>(B.i[b]), j = static_cast<std::size_t>(B.j[b]);
    const auto& iface = table[B.interface_type[b]];
    // The bond's own values, if it has them (bond_csv.hpp), else its interface's.
    const BondValues v = interface_bond_values(B.has_own_params() ? B.own_params[b] : iface, P.radius[i], P.radius[j]);
    const double u0 = B.as_built_overlap_m.empty() ? B.initial_overlap_m[b] : B.as_built_overlap_m[b];
    bonds.line("%d,%d,%s,%.17g,%s,%.17g,%.17g,%.17g,%.17g,%.17g\n", static_cast<int>(P.id[i]), static_cast<int>(P.id[j]),
               iface.name.c_str(), u0, B.failure[b] == FailureMode::cut ? "cut" : "intact", v.k_n_N_per_m, v.k_s_N_per_m,
               v.tensile_strength_N, v.cohesion_N, v.tan_friction);
  }
  bonds.close();

  TextFile phases(out.phases);
  phases.line("# each phase's density and the contact values of its own interface (two spheres of the phase, no clump)\n");
  phases.line("phase,density_kg_m3,interface,E_c_Pa,nu_c,tan_friction,C_Pa,T_Pa\n");
  for (std::size_t p = 0; p < table.phases().size(); ++p) {
    const auto ph = static_cast<std::uint8_t>(p);
    const auto k = table.resolve(ph, ph, -1, -1);
    if (k == InterfaceTable::kNone) {
      phases.line("%s,%.17g,,,,,,\n", table.phases()[p].name.c_str(), table.phases()[p].density_kg_m3);
      continue;
    }
    const auto& ip = table[k];
    phases.line("%s,%.17g,%s,%.17g,%.17g,%.17g,%.17g,%.17g\n", table.phases()[p].name.c_str(), table.phases()[p].density_kg_m3,
                ip.name.c_str(), ip.E_c_Pa, ip.nu_c, ip.tan_mu, ip.C_Pa, ip.T_Pa);
  }
  phases.close();
  return out;
}

template SpecimenFiles write_specimen_csv<2>(const Simulation<2>&, const std::string&);
template SpecimenFiles write_specimen_csv<3>(const Simulation<3>&, const std::string&);

}  // namespace kolsky
