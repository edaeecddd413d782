// A bonded specimen moved across as its sphere list and bond list (particles.csv.bonds): exported by
// `kolsky specimen` and imported back it is the same specimen bond for bond, and the engine steps it
// the same to the last bit, and so is the specimen taken from an earlier run's file; a YADE sphere
// text and a LAMMPS data file carry the spheres and bonds as well (not the clumps, and U_0 only to
// round-off); a list that is not one is refused with its line and column.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/input_error.hpp"
#include "run/scene_run.hpp"
#include "run/specimen_export.hpp"
#include "specimen/lammps_data.hpp"
#include "specimen/yade_text.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

// A scene of the phases and interfaces `table` whose specimen is the lists in `dir`, and `rest`.
std::string imported_scene(const std::string& table, const std::string& dir, const std::string& rest, int dimension) {
  return "dimension = " + std::to_string(dimension) + "\n" + table + "[particles]\nsource = \"csv\"\n[particles.csv]\nfile = \"" + dir +
         "/spheres.csv\"\nbonds = \"" + dir + "/bonds.csv\"\n" + rest;
}

// What a format carries of a specimen: clumps (a YADE sphere text has none) and U_0 exactly (a
// LAMMPS bond is stress-free as placed: U_0 = R_A + R_B - d, which the coordination rule computes
// as R_A + R_B - (d / (R_A + R_B)) (R_A + R_B), the same to a few ulps of R_A + R_B).
struct Carries {
  bool clumps = true;
  bool exact_u0 = true;
};

template <int D>
void require_same_specimen(const Simulation<D>& a, const Simulation<D>& b, Carries c = {}) {
  REQUIRE(a.particles.size() == b.particles.size());
  for (std::size_t s = 0; s < a.particles.size(); ++s) {
    CHECK(a.particles.id[s] == b.particles.id[s]);
    CHECK(a.particles.position[s] == b.particles.position[s]);
    CHECK(a.particles.radius[s] == b.particles.radius[s]);
    CHECK(a.particles.phase[s] == b.particles.phase[s]);
    if (c.clumps) CHECK(a.particles.clump[s] == b.particles.clump[s]);
  }
  REQUIRE(a.bonds.size() == b.bonds.size());
  for (std::size_t k = 0; k < a.bonds.size(); ++k) {
    CHECK(a.bonds.i[k] == b.bonds.i[k]);
    CHECK(a.bonds.j[k] == b.bonds.j[k]);
    CHECK(a.bonds.interface_type[k] == b.bonds.interface_type[k]);
    if (c.exact_u0) {
      CHECK(a.bonds.initial_overlap_m[k] == b.bonds.initial_overlap_m[k]);
    } else {
      const double rs = a.particles.radius[a.bonds.i[k]] + a.particles.radius[a.bonds.j[k]];
      CHECK(std::abs(a.bonds.initial_overlap_m[k] - b.bonds.initial_overlap_m[k]) <= 4 * 2.2e-16 * rs);
    }
    CHECK(a.bonds.failure[k] == b.bonds.failure[k]);
  }
}

// Steps both `steps` times and requires the same positions, bit for bit, and the same broken bonds.
template <int D>
void require_same_steps(Simulation<D>& a, Simulation<D>& b, int steps) {
  for (int k = 0; k < steps; ++k) {
    a.advance();
    b.advance();
  }
  for (std::size_t s = 0; s < a.particles.size(); ++s) REQUIRE(a.particles.position[s] == b.particles.position[s]);
  CHECK(a.broken == b.broken);
}

}  // namespace

TEST_CASE("a concrete specimen exported with its bonds and imported back is the same specimen and steps the same, bit for bit",
          "[csv][import]") {
  const auto dir = test::temp_dir("bond-import-2d");
  // Mortar, aggregates (clumps), ITZ and pores, bonded to a coordination of 4.6.
  const auto original = parse_scene(std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml");
  SceneRun<2> built(original);
  write_specimen_csv(built.sim, dir);
  const auto scene = test::write_scene(
      imported_scene("seed = 11\n[concrete]\naggregate_factor = 2\n", dir,
                     "[platen]\nstrain_rate = \"10 1/s\"\n[damping]\nalpha = 0.05\n[stop]\nstrain = 0.01\n", 2),
      "bond-import-2d");
  SceneRun<2> imported(parse_scene(scene));
  require_same_specimen(built.sim, imported.sim);
  CHECK_THAT(imported.header(), Catch::Contains("bonds from " + dir + "/bonds.csv"));
  // 3,000 steps at 10 1/s: the platen is in and the first bonds break (checked below).
  require_same_steps(built.sim, imported.sim, 3000);
  std::int64_t broken = 0;
  for (auto n : imported.sim.broken) broken += n;
  CHECK(broken > 0);
}

TEST_CASE("a 3D specimen with a notch keeps its cut bonds across the exchange", "[csv][import]") {
  const auto dir = test::temp_dir("bond-import-3d");
  // A notched 3D beam of mortar: the notch's cut bonds go across as state = cut.
  const std::string table = "seed = 3\n[concrete]\naggregate_factor = 2\n";
  const std::string generated = "dimension = 3\n" + table +
                                "[particles]\nsource = \"generate\"\ncoordination = 4.6\n[particles.generate]\nsize = [\"24 mm\", "
                                "\"6 mm\", \"8 mm\"]\nr_min = \"0.5 mm\"\nr_max = \"0.8 mm\"\nphase = \"mortar\"\n"
                                "[particles.notch]\ndepth = \"3 mm\"\n[platen]\nstrain_rate = \"10 1/s\"\n[stop]\nsteps = 10\n";
  SceneRun<3> built(parse_scene(test::write_scene(generated, "bond-import-3d-gen")));
  std::size_t cut = 0;
  for (auto f : built.sim.bonds.failure) cut += f == FailureMode::cut;
  REQUIRE(cut > 0);
  write_specimen_csv(built.sim, dir);
  SceneRun<3> imported(parse_scene(test::write_scene(
      imported_scene(table, dir, "[platen]\nstrain_rate = \"10 1/s\"\n[stop]\nsteps = 10\n", 3), "bond-import-3d")));
  require_same_specimen(built.sim, imported.sim);
  CHECK(imported.specimen.bonds == built.specimen.bonds);
  require_same_steps(built.sim, imported.sim, 500);
}

TEST_CASE("a specimen written as YADE's sphere text and as a LAMMPS data file reads back as the same spheres and bonds",
          "[import]") {
  const auto dir = test::temp_dir("yade-lammps");
  const auto original = parse_scene(std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml");
  SceneRun<2> built(original);
  write_specimen_csv(built.sim, dir);
  const auto yade = write_yade_text(built.sim, dir);
  const auto lammps = write_lammps_data(built.sim, dir);
  const std::string table = "seed = 11\n[concrete]\naggregate_factor = 2\n";
  const std::string rest = "[platen]\nstrain_rate = \"10 1/s\"\n[stop]\nstrain = 0.01\n";
  // YADE: matId k is the table's phase k; the bonds from the bond list beside it.
  SceneRun<2> from_yade(parse_scene(test::write_scene(
      "dimension = 2\n" + table + "[particles]\nsource = \"yade\"\n[particles.yade]\nfile = \"" + yade +
          "\"\nmaterials = [\"mortar\", \"aggregate\"]\nbonds = \"" + dir + "/bonds.csv\"\n" + rest,
      "from-yade")));
  require_same_specimen(built.sim, from_yade.sim, {.clumps = false});
  // LAMMPS: atom type k + 1 phase k, molecule = clump + 1, bond type k + 1 interface k.
  SceneRun<2> from_lammps(parse_scene(test::write_scene(
      "dimension = 2\n" + table + "[particles]\nsource = \"lammps\"\n[particles.lammps]\nfile = \"" + lammps + "\"\n" + rest,
      "from-lammps")));
  require_same_specimen(built.sim, from_lammps.sim, {.exact_u0 = false});
  CHECK_THAT(from_lammps.header(), Catch::Contains("bonds from " + lammps));
}

TEST_CASE("a YADE sphere text and a LAMMPS data file name the line of what they cannot take", "[import][input]") {
  const auto dir = test::temp_dir("yade-lammps-errors");
  std::filesystem::create_directories(dir);
  const std::string table =
      "[materials.mortar]\ndensity = 2400\n[interfaces.mortar]\nphases = [\"mortar\", \"mortar\"]\nE_c = 1e9\nnu_c = 0.2\n"
      "mu_c = 18\nC = 1e6\nT = 1e6\n";
  const std::string rest = "[platen]\nstrain_rate = 1\naxis = \"x\"\n[stop]\nsteps = 10\n";
  const auto yade_scene = test::write_scene("dimension = 3\n" + table + "[particles]\nsource = \"yade\"\nbond_range = 1.01\n"
                                            "[particles.yade]\nfile = \"" + dir + "/s.txt\"\nmaterials = [\"mortar\"]\n" + rest,
                                            "yade-errors");
  auto yade_refused = [&](const std::string& text, const std::string& says) {
    std::ofstream(dir + "/s.txt") << text;
    INFO(text);
    CHECK_THROWS_WITH(SceneRun<3>(parse_scene(yade_scene)), Catch::Contains(dir + "/s.txt:") && Catch::Contains(says));
  };
  yade_refused("0 0 0 1e-3\n0 0 2e-3\n", "s.txt:2: expected 4 numbers (x_y_z_r), found 3");
  yade_refused("#format x_y_z_r_matId\n0 0 0 1e-3 1\n", "matId: expected a material with a phase in particles.yade.materials (0 to 0)");
  yade_refused("#format x_y_z_rr\n", "expected \"#format x_y_z_r\"");
  yade_refused("0 0 0 -1e-3\n", "r: expected a radius > 0");
  yade_refused("0 0 0 1e-3\n0 0 0 1e-3\n", "are coincident");
  std::ofstream(dir + "/s.txt") << "# ymport.text: x y z r\n0 0 0 1e-3\n\n2e-3 0 0 1e-3\n";
  SceneRun<3> ok(parse_scene(yade_scene));
  CHECK(ok.sim.particles.size() == 2);
  CHECK(ok.sim.bonds.size() == 1);
  const auto lammps_scene = test::write_scene("dimension = 3\n" + table + "[particles]\nsource = \"lammps\"\n[particles.lammps]\n"
                                              "file = \"" + dir + "/s.data\"\n" + rest,
                                              "lammps-errors");
  auto lammps_refused = [&](const std::string& text, const std::string& says) {
    std::ofstream(dir + "/s.data") << text;
    INFO(text);
    CHECK_THROWS_WITH(SceneRun<3>(parse_scene(lammps_scene)), Catch::Contains(dir + "/s.data:") && Catch::Contains(says));
  };
  const std::string head = "title\n\n2 atoms\n1 bonds\n1 atom types\n1 bond types\n\n";
  const std::string atoms = "Atoms # sphere\n\n1 1 2e-3 2400 0 0 0\n2 1 2e-3 2400 2e-3 0 0\n";
  lammps_refused(head + atoms + "\nBonds\n\n1 1 1 3\n", "atom-2: expected an atom-ID of the Atoms section, found 3");
  lammps_refused(head + atoms + "\nBonds\n\n1 2 1 2\n", "bond-type: expected an integer from 1 to 1");
  lammps_refused(head + "Atoms # ellipsoid\n\n", "expected atom_style sphere or bpm/sphere, found \"ellipsoid\"");
  lammps_refused(head + "Atoms\n\n1 1 2e-3 2400 0 0\n", "expected the columns of atom_style bpm/sphere");
  lammps_refused(head + atoms, "expected 1 bonds (the header's count), found 0");
  lammps_refused("title\n\n3 atoms\n" + atoms, "expected 3 atoms (the header's count), found 2");
  std::ofstream(dir + "/s.data") << head << "Masses\n\n1 1.0\n\n" << atoms << "\nBonds\n\n7 1 2 1\n";
  SceneRun<3> read(parse_scene(lammps_scene));
  REQUIRE(read.sim.bonds.size() == 1);
  CHECK(read.sim.bonds.initial_overlap_m[0] == 0.0);  // stress-free as placed: touching
  // A file without bonds (fix bond/create makes them in LAMMPS) takes the scene's bonding rule; a
  // rule beside a file's bonds is a contradiction.
  const auto ruled = test::write_scene("dimension = 3\n" + table + "[particles]\nsource = \"lammps\"\nbond_range = 1.01\n"
                                       "[particles.lammps]\nfile = \"" + dir + "/s.data\"\n" + rest,
                                       "lammps-ruled");
  CHECK_THROWS_WITH(SceneRun<3>(parse_scene(ruled)), Catch::Contains("its Bonds section gives 1 bonds"));
  std::ofstream(dir + "/s.data") << "title\n\n2 atoms\n1 atom types\n\n" << atoms;
  SceneRun<3> bonded(parse_scene(ruled));
  CHECK(bonded.sim.bonds.size() == 1);  // the two touching spheres, within 1.01 (R_A + R_B)
}

TEST_CASE("a specimen taken from an earlier run's file is the specimen that run was built with, and steps the same",
          "[import][output]") {
  const auto dir = test::temp_dir("from-run");
  const std::string small = std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml";
  // The earlier run: a short one (its specimen is what matters, not how far it went).
  REQUIRE(test::run_kolsky(small, dir + "/earlier", 0, {"stop.steps=200"}).status == 0);
  SceneRun<2> built(parse_scene(small));
  const std::string table = "seed = 11\n[concrete]\naggregate_factor = 2\n";
  const std::string rest = "[platen]\nstrain_rate = \"10 1/s\"\n[damping]\nalpha = 0.05\n[stop]\nstrain = 0.01\n";
  SceneRun<2> again(parse_scene(test::write_scene(
      "dimension = 2\n" + table + "[particles]\nsource = \"run\"\n[particles.run]\nfile = \"" + dir + "/earlier/run.h5\"\n" + rest,
      "from-run")));
  require_same_specimen(built.sim, again.sim);
  require_same_steps(built.sim, again.sim, 1000);
  // Another dimension, or a table without the run's phases, is refused with the reason.
  const auto wrong = test::write_scene("dimension = 3\n" + table + "[particles]\nsource = \"run\"\n[particles.run]\nfile = \"" + dir +
                                           "/earlier/run.h5\"\n" + rest,
                                       "from-run-3d");
  CHECK_THROWS_WITH(SceneRun<3>(parse_scene(wrong)), Catch::Contains("a 2D run's specimen; expected a 3D one"));
  const auto other = test::write_scene(
      "dimension = 2\n[materials.paste]\ndensity = 2400\n[interfaces.paste]\nphases = [\"paste\", \"paste\"]\nE_c = 1e9\nnu_c = 0.2\n"
      "mu_c = 18\nC = 1e6\nT = 1e6\n[particles]\nsource = \"run\"\n[particles.run]\nfile = \"" + dir + "/earlier/run.h5\"\n" + rest,
      "from-run-other");
  CHECK_THROWS_WITH(SceneRun<2>(parse_scene(other)), Catch::Contains("the run's phase \"mortar\": expected a phase of this scene's table"));
}

TEST_CASE("a bond list names the line and column of what it cannot take", "[csv][import][input]") {
  const auto dir = test::temp_dir("bond-import-errors");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/spheres.csv") << "x,y,z,r,phase,clump\n0,0,0,1e-3,mortar,-1\n2e-3,0,0,1e-3,mortar,-1\n4e-3,0,0,1e-3,mortar,-1\n";
  const std::string table =
      "[materials.mortar]\ndensity = 2400\n[interfaces.mortar]\nphases = [\"mortar\", \"mortar\"]\nE_c = 1e9\nnu_c = 0.2\n"
      "mu_c = 18\nC = 1e6\nT = 1e6\n";
  const std::string rest = "[platen]\nstrain_rate = 1\naxis = \"x\"\n[stop]\nsteps = 10\n";
  const auto scene = test::write_scene(imported_scene(table, dir, rest, 2), "bond-import-errors");
  auto refused = [&](const std::string& bonds, const std::string& says) {
    std::ofstream(dir + "/bonds.csv") << bonds;
    INFO(bonds);
    CHECK_THROWS_WITH(SceneRun<2>(parse_scene(scene)), Catch::Contains(dir + "/bonds.csv:") && Catch::Contains(says));
  };
  refused("i,j,iface\n0,1,mortar\n", "unknown column \"iface\"");
  refused("i,interface\n0,mortar\n", "none named \"j\"");
  refused("i,j,interface\n0,3,mortar\n", "bonds.csv:2: column j: expected a row of the sphere list, 0 to 2");
  refused("i,j,interface\n0,1,mortar\n1,0,mortar\n", "bonds.csv:3: the pair 0, 1 bonded twice");
  refused("i,j,interface\n0,0,mortar\n", "two different spheres");
  refused("i,j,interface\n0,1,steel\n", "column interface: expected an interface name or index");
  refused("i,j,interface,U_0_m\n0,1,mortar,x\n", "column U_0_m: expected a finite number");
  refused("i,j,interface,state\n0,1,mortar,broken\n", "column state: expected \"intact\" or \"cut\"");
  refused("i,j,interface,k_n_N_per_m\n0,1,mortar,-2e6\n", "column k_n_N_per_m: expected a number > 0, found -2e6");
  refused("i,j,interface,tensile_strength_N\n0,1,mortar,-1\n", "column tensile_strength_N: expected a number >= 0, found -1");
  std::ofstream(dir + "/bonds.csv") << "i,j,interface,k_n_N_per_m,U_0_m\n1,0,0,1e6,\n1,2,mortar,1e6,-1e-5\n";
  SceneRun<2> ok(parse_scene(scene));
  REQUIRE(ok.sim.bonds.size() == 2);
  CHECK(ok.sim.bonds.initial_overlap_m[0] == 0.0);  // no U_0: the overlap as placed (touching)
  CHECK(ok.sim.bonds.initial_overlap_m[1] == -1e-5);
  // A bonding rule beside the list is a contradiction, named as such.
  const auto both = test::write_scene("dimension = 2\n" + table + "[particles]\nsource = \"csv\"\nbond_range = 1.1\n[particles.csv]\nfile = \"" +
                                          dir + "/spheres.csv\"\nbonds = \"" + dir + "/bonds.csv\"\n" + rest,
                                      "bond-import-both");
  CHECK_THROWS_WITH(SceneRun<2>(parse_scene(both)), Catch::Contains("particles.bond_range") && Catch::Contains("no bonding rule"));
}
