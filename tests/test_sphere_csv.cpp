// Importing a specimen from a CSV sphere list (x,y,z,r,phase,clump): every sphere arrives with its
// radius, phase and clump, outputs keep the file's numbering, and bonds follow the stated range.
#include <hdf5.h>

#include <catch2/catch.hpp>
#include <fstream>

#include "run/scene_run.hpp"
#include "run/specimen_export.hpp"
#include "specimen/sphere_csv.hpp"
#include "support.hpp"

using namespace kolsky;

TEST_CASE("a CSV sphere list is read with phases by name or index and clumps", "[input][csv]") {
  InterfaceTable t;
  t.add_phase({"mortar", 2400});
  t.add_phase({"aggregate", 2650});
  const auto dir = test::temp_dir("csv");
  std::filesystem::create_directories(dir);
  const auto path = dir + "/spheres.csv";
  std::ofstream(path) << "# three spheres\nx,y,z,r,phase,clump\n0,0,0,1e-3,mortar,-1\n"
                         "2e-3,0,0,1e-3,1,4\n4e-3, 0 ,0,0.5e-3,aggregate,\n";
  ParticleStore<3> p;
  read_sphere_csv<3>(path, t, p);
  REQUIRE(p.size() == 3);
  CHECK(p.position[1][0] == 2e-3);
  CHECK(p.radius[2] == 0.5e-3);
  CHECK(p.phase[0] == 0);
  CHECK(p.phase[1] == 1);
  CHECK(p.phase[2] == 1);
  CHECK(p.clump[1] == 4);
  CHECK(p.clump[2] == -1);
  // A 2D scene refuses z != 0, naming the line.
  ParticleStore<2> q;
  std::ofstream(path) << "x,y,z,r,phase,clump\n0,0,1e-3,1e-3,mortar,-1\n";
  CHECK_THROWS_WITH(read_sphere_csv<2>(path, t, q), Catch::Contains("spheres.csv:2") && Catch::Contains("z = 0"));
}

TEST_CASE("a scene built from a sphere list bonds touching spheres and keeps the file's order in its output",
          "[input][csv][output]") {
  const auto dir = test::temp_dir("csvscene");
  std::filesystem::create_directories(dir);
  // A row of 6 touching spheres along x, listed in scrambled order, loaded by a platen along x.
  std::ofstream(dir + "/row.csv") << "x,y,z,r,phase,clump\n"
                                     "0.005,0,0,0.0005,mortar,-1\n0.001,0,0,0.0005,mortar,-1\n"
                                     "0.003,0,0,0.0005,mortar,-1\n0.000,0,0,0.0005,mortar,-1\n"
                                     "0.004,0,0,0.0005,mortar,-1\n0.002,0,0,0.0005,mortar,-1\n";
  std::ofstream(dir + "/scene.toml")
      << "dimension = 2\n[materials.mortar]\ndensity = 2400\n[interfaces.mortar]\nphases = [\"mortar\", \"mortar\"]\n"
         "E_c = 1e9\nnu_c = 0.2\nmu_c = 18\nC = 1e12\nT = 1e12\n[particles]\nsource = \"csv\"\nbond_range = 1.001\n"
         "[particles.csv]\nfile = \"row.csv\"\n[platen]\nstrain_rate = 1\naxis = \"x\"\n[stop]\nsteps = 200\n";
  const auto parsed = parse_scene(dir + "/scene.toml");
  SceneRun<2> run(parsed);
  CHECK(run.specimen.particles == 6);
  CHECK(run.specimen.bonds == 5);  // neighbours in the row, none further
  const auto out = dir + "/out";
  const auto r = test::run_kolsky(dir + "/scene.toml", out);
  REQUIRE(r.status == 0);
  hid_t f = H5Fopen((out + "/run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t d = H5Dopen2(f, "/particles/radius", H5P_DEFAULT);
  std::vector<double> radius(6);
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, radius.data());
  H5Dclose(d);
  d = H5Dopen2(f, "/particles/position", H5P_DEFAULT);
  std::vector<double> pos(18);
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, pos.data());
  H5Dclose(d);
  H5Fclose(f);
  // Row k of the output is row k of the file (memory order is spatial, outputs are not).
  const double x_file[6] = {0.005, 0.001, 0.003, 0.000, 0.004, 0.002};
  for (int k = 0; k < 6; ++k) CHECK(pos[3 * k] == Approx(x_file[k]).margin(1e-5));
}

TEST_CASE("a sphere list with velocities starts its spheres moving, each with its own", "[input][csv]") {
  const auto dir = test::temp_dir("csvvelocity");
  std::filesystem::create_directories(dir);
  // Three spheres far apart (no contact, no bond): each moves at its own constant velocity.
  std::ofstream(dir + "/moving.csv") << "x,y,z,r,phase,clump,vx,vy,vz\n0.02,0,0,0.001,mortar,-1,0,0,0\n"
                                        "0,0,0,0.001,mortar,-1,1.5,0,-2\n0,0.02,0,0.001,mortar,-1,0,0.25,0\n";
  // A mortar scene of 100 steps whose spheres come from `particles`.
  auto write_scene = [&](const std::string& name, const std::string& particles) {
    std::ofstream(dir + "/" + name)
        << "dimension = 3\n[materials.mortar]\ndensity = 2400\n[interfaces.mortar]\nphases = [\"mortar\", \"mortar\"]\n"
           "E_c = 1e9\nnu_c = 0.2\nmu_c = 18\nC = 1e6\nT = 1e6\n[particles]\n"
        << particles << "[stop]\nsteps = 100\n";
  };
  write_scene("scene.toml", "source = \"csv\"\nbond_range = 1.0\n[particles.csv]\nfile = \"moving.csv\"\n");
  SceneRun<3> run(parse_scene(dir + "/scene.toml"));
  REQUIRE(run.sim.bonds.size() == 0);
  // The velocities go out with the specimen (`kolsky specimen`) and come in again, to the bit.
  write_specimen_csv(run.sim, dir + "/exported");
  write_scene("again.toml", "source = \"csv\"\nbond_range = 1.0\n[particles.csv]\nfile = \"exported/spheres.csv\"\n");
  SceneRun<3> again(parse_scene(dir + "/again.toml"));
  for (std::size_t s = 0; s < 3; ++s) CHECK(again.sim.particles.velocity[s] == run.sim.particles.velocity[s]);
  // And through a run's file (its initial snapshot): particles.source = "run".
  REQUIRE(test::run_kolsky(dir + "/scene.toml", dir + "/earlier").status == 0);
  write_scene("from-run.toml", "source = \"run\"\n[particles.run]\nfile = \"earlier/run.h5\"\n");
  SceneRun<3> from_run(parse_scene(dir + "/from-run.toml"));
  for (std::size_t s = 0; s < 3; ++s) CHECK(from_run.sim.particles.velocity[s] == run.sim.particles.velocity[s]);
  const double dt = run.sim.dt_s;
  for (int k = 0; k < 100; ++k) run.sim.advance();
  const Eigen::Vector3d start[] = {{0.02, 0, 0}, {0, 0, 0}, {0, 0.02, 0}}, v[] = {{0, 0, 0}, {1.5, 0, -2}, {0, 0.25, 0}};
  for (std::size_t s = 0; s < 3; ++s) {
    const auto k = static_cast<std::size_t>(run.sim.particles.id[s]);  // the file's row
    // x = x0 + v t, 100 leapfrog steps of a free sphere: round-off only (1e-12 of the 0.02 m scale).
    CHECK((run.sim.particles.position[s] - (start[k] + v[k] * (100 * dt))).norm() < 1e-12 * 0.02);
  }
  // A 2D list with vz != 0 is refused, naming the line.
  InterfaceTable t;
  t.add_phase({"mortar", 2400});
  ParticleStore<2> q;
  std::ofstream(dir + "/flat.csv") << "x,y,z,r,phase,clump,vx,vy,vz\n0,0,0,1e-3,mortar,-1,0,0,1\n";
  CHECK_THROWS_WITH(read_sphere_csv<2>(dir + "/flat.csv", t, q), Catch::Contains("flat.csv:2") && Catch::Contains("vz = 0"));
}
