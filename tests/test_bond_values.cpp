// Bonds with values of their own (a bond list's k_n_N_per_m, k_s_N_per_m, tensile_strength_N,
// cohesion_N, tan_friction; bond_csv.hpp): on two spheres held in place the bond carries its own
// K_n and K_s, breaks at its own strength (not its interface's), and the contact it leaves keeps its
// stiffness; the stable step and the stored energy take them; and the values travel with the
// specimen through bonds.csv and run.h5, bond for bond.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/input_error.hpp"
#include "run/scene_run.hpp"
#include "run/specimen_export.hpp"
#include "specimen/bond_csv.hpp"
#include "specimen/lammps_data.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

// The mortar of the compression study (docs/model.md, Table 1 of the seed paper).
const InterfaceParams kMortar = test::interface(11.2e9, 0.2, 18.0, 48e6, 24e6);
constexpr double kDt = 1e-9;
constexpr double kR0 = 1e-3, kR1 = 0.6e-3;

// Two mortar spheres, sphere 1 along +x touching sphere 0, bonded at U_0 = 0 with `own` as the
// bond's values; held in place (no inverse mass) unless `free`.
template <int D>
Simulation<D> bonded_pair(const BondValues& own, bool free = false) {
  Simulation<D> sim;
  InterfaceParams mortar = kMortar;
  mortar.name = "mortar";
  test::single_material(sim, 2400.0, mortar);
  using Vec = typename Dim<D>::Vec;
  test::add_sphere(sim, Vec::Zero(), kR0);
  Vec x1 = Vec::Zero();
  x1[0] = kR0 + kR1;
  test::add_sphere(sim, x1, kR1);
  if (!free)
    for (std::size_t i = 0; i < 2; ++i) sim.particles.inv_mass[i] = sim.particles.inv_inertia[i] = 0.0;
  sim.bonds.add(0, 1, 0, 0.0);
  if (own.any()) sim.bonds.own_params.push_back(own_bond_params(sim.interfaces[0], own, kR0, kR1));
  sim.time_step.fixed_s = kDt;
  return sim;
}

// The forces the force stage left on the spheres (the leapfrog clears them after use).
template <int D>
struct Forces {
  std::vector<typename Dim<D>::Vec> on;
};

template <int D>
void start(Simulation<D>& sim, Forces<D>& f) {
  sim.initialise();
  sim.pipeline.add({"keep_forces", "the test reads the forces", Hook::after_forces,
                    [&sim, &f](std::int64_t) { f.on = sim.particles.force; }});
}

// One step with sphere 1 at centre distance d (m); the normal force on it, positive in compression.
template <int D>
double normal_force_at(Simulation<D>& sim, Forces<D>& f, double d_m) {
  sim.particles.position[1].setZero();
  sim.particles.position[1][0] = d_m;
  sim.advance();
  return f.on[1][0];  // sphere 1 lies along +x: compression pushes it that way
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("a bond with values of its own carries its K_n and K_s, breaks at its own strength and leaves a contact of its "
                       "own stiffness",
                       "[contact][import]", ((int D), D), 2, 3) {
  const double rs = kR0 + kR1;
  const double kn_interface = 11.2e9 * 2.0 * kR0 * kR1 / rs;  // eq. 3: 8.4e6 N/m
  const double tensile_interface = 24e6 * kR1 * kR1;           // eq. 6: 8.64 N
  BondValues own;
  own.k_n_N_per_m = 3.7e6;
  own.k_s_N_per_m = 1.1e6;
  own.tensile_strength_N = 5.0;
  // The values the checks below tell apart: the own K_n is not the interface's, and the tension that
  // breaks the bond (5.55 N) is below the interface's strength.
  REQUIRE(std::abs(own.k_n_N_per_m - kn_interface) > 0.1 * kn_interface);
  REQUIRE(own.k_n_N_per_m * 1.5e-6 < tensile_interface);
  Simulation<D> sim = bonded_pair<D>(own);
  Forces<D> f;
  start(sim, f);
  // Eq. 1 in tension, 1 um beyond U_0: the bond's own K_n (round-off of a few operations: 1e-12).
  const double u = 1e-6;
  CHECK(normal_force_at(sim, f, rs + u) == Approx(-own.k_n_N_per_m * u).epsilon(1e-12));
  // What it stores, by the ledger's pass: K_n u^2 / 2 with the own K_n.
  sim.sample_energy();
  CHECK(sim.ledger.elastic_normal_J == Approx(0.5 * own.k_n_N_per_m * u * u).epsilon(1e-12));
  // The shear spring of eq. 2 after one step of slip v dt: K_s v dt, with the own K_s.
  const double v = 0.5;
  sim.particles.velocity[1][1] = v;
  normal_force_at(sim, f, rs);
  CHECK(std::abs(f.on[1][1]) == Approx(own.k_s_N_per_m * v * kDt).epsilon(1e-9));
  sim.particles.velocity[1][1] = 0.0;
  sim.pairs.shear_force_N[0] = Dim<D>::zero_shear();
  // 4.44 N of tension holds (own strength 5 N); 5.55 N breaks it, below the interface's 8.64 N.
  normal_force_at(sim, f, rs + 1.2e-6);
  CHECK(sim.bonds.failure[0] == FailureMode::intact);
  normal_force_at(sim, f, rs + 1.5e-6);
  CHECK(sim.bonds.failure[0] == FailureMode::tensile);
  CHECK(f.on[1].norm() == 0.0);  // the contact left is not in tension
  // Pressed 1 um, the contact the bond left pushes with the bond's K_n, not the interface's.
  CHECK(normal_force_at(sim, f, rs - u) == Approx(own.k_n_N_per_m * u).epsilon(1e-12));
}

TEMPLATE_TEST_CASE_SIG("the stable step of a bond ten times stiffer than its interface is sqrt(10) shorter", "[contact][import]",
                       ((int D), D), 2, 3) {
  // dt = min sqrt(m / sum K_n) and sqrt(0.4 m / sum K_s) (docs/model.md section 3): every stiffness
  // ten times, the floor for free spheres (the stiffest modulus) included, shortens it by sqrt(10).
  const double rs = kR0 + kR1;
  const double kn = 11.2e9 * 2.0 * kR0 * kR1 / rs;
  BondValues stiff;
  stiff.k_n_N_per_m = 10.0 * kn;
  stiff.k_s_N_per_m = 10.0 * 0.2 * kn;
  Simulation<D> plain = bonded_pair<D>({}, true), own = bonded_pair<D>(stiff, true);
  plain.initialise();
  own.initialise();
  CHECK(own.critical_dt() == Approx(plain.critical_dt() / std::sqrt(10.0)).epsilon(1e-12));
}

TEST_CASE("bonds with values of their own travel with the specimen through bonds.csv and run.h5", "[csv][import][output]") {
  const auto dir = test::temp_dir("bond-values");
  std::filesystem::create_directories(dir + "/list");
  // Three mortar spheres in a row, two bonds: the first with values of its own, the second with the
  // values its interface gives it (which are no values of its own).
  std::ofstream(dir + "/list/spheres.csv") << "x,y,z,r,phase,clump\n0,0,0,1e-3,mortar,-1\n2e-3,0,0,1e-3,mortar,-1\n"
                                              "4e-3,0,0,1e-3,mortar,-1\n";
  // For R_A = R_B = 1 mm: K_n = E_c R = 1e6 N/m, K_s = 2e5, T R^2 = 1 N, C R^2 = 1 N, tan 18 deg.
  std::ofstream(dir + "/list/bonds.csv") << "i,j,interface,k_n_N_per_m,k_s_N_per_m,tensile_strength_N,cohesion_N,tan_friction\n"
                                            "0,1,mortar,2.5e6,3e5,0.4,0.7,0.5\n1,2,mortar,1e6,2e5,1,1,0.32491969623290634\n";
  const std::string table =
      "[materials.mortar]\ndensity = 2400\n[interfaces.mortar]\nphases = [\"mortar\", \"mortar\"]\nE_c = 1e9\nnu_c = 0.2\n"
      "mu_c = 18\nC = 1e6\nT = 1e6\n";
  const std::string rest = "[platen]\nstrain_rate = 1\naxis = \"x\"\nE_c = 1e9\n[stop]\nsteps = 10\n";
  auto scene_of = [&](const std::string& from) {
    return test::write_scene("dimension = 2\n" + table + "[particles]\nsource = \"csv\"\n[particles.csv]\nfile = \"" + from +
                                 "/spheres.csv\"\nbonds = \"" + from + "/bonds.csv\"\n" + rest,
                             "bond-values");
  };
  SceneRun<2> listed(parse_scene(scene_of(dir + "/list")));
  const auto& B = listed.sim.bonds;
  REQUIRE(B.size() == 2);
  REQUIRE(B.has_own_params());
  CHECK(listed.specimen.bonds_with_own_values == 1);
  CHECK_THAT(listed.header(), Catch::Contains("1 bonds of the list carry values of their own"));
  CHECK_THAT(listed.sim.pipeline.explain(), Catch::Contains("each bond's own values"));
  const auto slot0 = static_cast<std::size_t>(B.i[0]), slot1 = static_cast<std::size_t>(B.j[0]);
  const auto& P = listed.sim.particles;
  // Read back through eqs. 3 and 6, the listed values to round-off (a few operations: 4 ulp).
  const auto v = interface_bond_values(B.own_params[0], P.radius[slot0], P.radius[slot1]);
  CHECK(v.k_n_N_per_m == Approx(2.5e6).epsilon(1e-15));
  CHECK(v.k_s_N_per_m == Approx(3e5).epsilon(1e-15));
  CHECK(v.tensile_strength_N == Approx(0.4).epsilon(1e-15));
  CHECK(v.cohesion_N == Approx(0.7).epsilon(1e-15));
  CHECK(v.tan_friction == 0.5);
  // The second bond takes its interface's values exactly.
  CHECK(B.own_params[1].E_c_Pa == listed.sim.interfaces[0].E_c_Pa);
  CHECK(B.own_params[1].T_Pa == listed.sim.interfaces[0].T_Pa);

  // Exported and imported back: the same values to round-off, and the same bonds.
  write_specimen_csv(listed.sim, dir + "/exported");
  SceneRun<2> again(parse_scene(scene_of(dir + "/exported")));
  REQUIRE(again.sim.bonds.own_params.size() == 2);
  for (std::size_t b = 0; b < 2; ++b) {
    CHECK(again.sim.bonds.i[b] == B.i[b]);
    CHECK(again.sim.bonds.j[b] == B.j[b]);
    CHECK(again.sim.bonds.own_params[b].E_c_Pa == Approx(B.own_params[b].E_c_Pa).epsilon(1e-15));
    CHECK(again.sim.bonds.own_params[b].nu_c == Approx(B.own_params[b].nu_c).epsilon(1e-15));
    CHECK(again.sim.bonds.own_params[b].T_Pa == Approx(B.own_params[b].T_Pa).epsilon(1e-15));
    CHECK(again.sim.bonds.own_params[b].C_Pa == Approx(B.own_params[b].C_Pa).epsilon(1e-15));
    CHECK(again.sim.bonds.own_params[b].tan_mu == B.own_params[b].tan_mu);
  }
  // A LAMMPS data file holds one set of coefficients per bond type: refused, saying where they can go.
  CHECK_THROWS_AS(write_lammps_data(listed.sim, dir + "/exported"), InputError);
  CHECK_THROWS_WITH(write_lammps_data(listed.sim, dir + "/exported"), Catch::Contains("write --format csv"));

  // Through a run's file: the values to the bit (run.h5 keeps them as interface values per bond).
  REQUIRE(test::run_kolsky(scene_of(dir + "/list"), dir + "/run").status == 0);
  SceneRun<2> from_run(parse_scene(test::write_scene("dimension = 2\n" + table + "[particles]\nsource = \"run\"\n[particles.run]\nfile = \"" +
                                                         dir + "/run/run.h5\"\n" + rest,
                                                     "bond-values-run")));
  REQUIRE(from_run.sim.bonds.own_params.size() == 2);
  CHECK(from_run.specimen.bonds_with_own_values == 1);
  for (std::size_t b = 0; b < 2; ++b) {
    const auto& a = B.own_params[b];
    const auto& c = from_run.sim.bonds.own_params[b];
    CHECK((a.E_c_Pa == c.E_c_Pa && a.nu_c == c.nu_c && a.tan_mu == c.tan_mu && a.C_Pa == c.C_Pa && a.T_Pa == c.T_Pa));
  }
}
