// A built specimen written as text (kolsky specimen): the sphere list imports back to the same
// spheres bit for bit, and every bond carries the law's values (docs/model.md section 2, eqs. 3 and
// 6) computed here from the scene's literal moduli and strengths and the written radii.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "run/scene_run.hpp"
#include "run/specimen_command.hpp"
#include "run/specimen_export.hpp"
#include "specimen/sphere_csv.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

std::vector<std::vector<std::string>> csv_rows(const std::string& path, std::vector<std::string>* header) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::vector<std::string>> rows;
  bool first = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::istringstream s(line);
    std::string c;
    while (std::getline(s, c, ',')) cells.push_back(c);
    if (first) *header = cells;
    else rows.push_back(cells);
    first = false;
  }
  return rows;
}

}  // namespace

TEST_CASE("an exported concrete specimen reads back as the same spheres, phases and clumps, bit for bit", "[csv][output]") {
  const auto dir = test::temp_dir("specimen-export");
  // The compression study's small concrete: mortar, aggregates (clumps), ITZ.
  const auto parsed = parse_scene(std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml");
  const SceneRun<2> built(parsed);
  const auto files = write_specimen_csv(built.sim, dir);
  const auto& P = built.sim.particles;
  ParticleStore<2> back;
  read_sphere_csv<2>(files.spheres, built.sim.interfaces, back);  // what particles.source = "csv" reads
  REQUIRE(back.size() == P.size());
  std::size_t clumped = 0;
  for (std::size_t s = 0; s < P.size(); ++s) {
    const auto k = static_cast<std::size_t>(P.id[s]);  // row k is particle id k
    CHECK(back.position[k] == P.position[s]);
    CHECK(back.radius[k] == P.radius[s]);
    CHECK(back.phase[k] == P.phase[s]);
    CHECK(back.clump[k] == P.clump[s]);
    clumped += P.clump[s] >= 0;
  }
  CHECK(clumped > 0);  // aggregates were there to be read back
  std::vector<std::string> header;
  const auto bonds = csv_rows(files.bonds, &header);
  REQUIRE(bonds.size() == built.sim.bonds.size());
  std::size_t itz = 0;
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    CHECK(std::stoi(bonds[b][0]) == P.id[built.sim.bonds.i[b]]);
    CHECK(std::stoi(bonds[b][1]) == P.id[built.sim.bonds.j[b]]);
    CHECK(bonds[b][2] == built.sim.interfaces[built.sim.bonds.interface_type[b]].name);
    CHECK(std::stod(bonds[b][3]) == built.sim.bonds.initial_overlap_m[b]);
    itz += bonds[b][2] == "itz";
  }
  CHECK(itz > 0);
}

TEST_CASE("every exported bond has K_n = E_c 2 R_A R_B / (R_A + R_B), K_s = nu_c K_n, T R^2 and C R^2 of the scene's values",
          "[csv][output]") {
  const auto dir = test::temp_dir("specimen-law");
  const auto scene = test::write_scene(test::platen_scene(2, 6.0, "", 24, 48), "specimen-law");
  SpecimenOptions o;
  o.scene_path = scene;
  o.output_dir = dir;
  REQUIRE(specimen_command(o) == 0);
  std::vector<std::string> sh, bh, ph;
  const auto spheres = csv_rows(dir + "/spheres.csv", &sh);
  const auto bonds = csv_rows(dir + "/bonds.csv", &bh);
  const auto phases = csv_rows(dir + "/phases.csv", &ph);
  REQUIRE(sh == std::vector<std::string>{"x", "y", "z", "r", "phase", "clump"});
  REQUIRE(bh == std::vector<std::string>{"i", "j", "interface", "U_0_m", "state", "k_n_N_per_m", "k_s_N_per_m", "tensile_strength_N",
                                         "cohesion_N", "tan_friction"});
  REQUIRE(bonds.size() > 100);
  // The scene's literal values (test::platen_scene): E_c 11.2 GPa, nu_c 0.2, mu_c 18 deg, C 48 MPa, T 24 MPa.
  const double E = 11.2e9, nu = 0.2, tan_mu = std::tan(18.0 * M_PI / 180.0), C = 48e6, T = 24e6;
  for (const auto& b : bonds) {
    const double ra = std::stod(spheres[std::stoul(b[0])][3]), rb = std::stod(spheres[std::stoul(b[1])][3]);
    const double k_n = E * 2.0 * ra * rb / (ra + rb), r = std::min(ra, rb);
    // 17 significant digits written; the engine's product order may differ by an ulp or two.
    CHECK(b[4] == "intact");
    CHECK(std::stod(b[5]) == Approx(k_n).epsilon(1e-14));
    CHECK(std::stod(b[6]) == Approx(nu * k_n).epsilon(1e-14));
    CHECK(std::stod(b[7]) == Approx(T * r * r).epsilon(1e-14));
    CHECK(std::stod(b[8]) == Approx(C * r * r).epsilon(1e-14));
    CHECK(std::stod(b[9]) == Approx(tan_mu).epsilon(1e-14));
    // Bonded by coordination 4.6: pairs closer than 1.5 (R_A + R_B), U_0 = R_A + R_B - d.
    CHECK(std::stod(b[3]) > -0.5 * (ra + rb));
  }
  REQUIRE(phases.size() == 1);
  CHECK(phases[0][0] == "mortar");
  CHECK(std::stod(phases[0][1]) == 2400.0);
  CHECK(std::stod(phases[0][3]) == E);
  // A scene that does not parse: exit status 2, nothing written.
  o.scene_path = dir + "/missing.toml";
  o.output_dir = dir + "/never";
  CHECK(specimen_command(o) == 2);
  CHECK(!std::filesystem::exists(dir + "/never"));
}
