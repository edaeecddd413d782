// Hard cases stay numerically stable, and a run that goes unstable anyway stops with a message that
// names the likely cause and leaves no NaN in its output (principle 2).
#include <hdf5.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "scene_run.hpp"
#include "support.hpp"

using namespace kolsky;

TEST_CASE("safety factor 0.9 stays bounded for 1e5 steps", "[stability]") {
  // Elastic plate, alpha_d = 0, slow platen: any instability would grow without bound in 1e5 steps.
  std::string text = test::platen_scene(2, 9.0, "[time_step]\nsafety_factor = 0.9\n", 1e6, 1e6, 0.1, 1.0);
  text.replace(text.find("[stop]\n"), 7, "[stop]\nsteps = 100000\n");
  const auto parsed = parse_scene(test::write_scene(text, "s09"));
  SceneRun<2> run(parsed);
  run.runner.progress = false;
  const auto res = run.runner.run();
  INFO(res.status);
  REQUIRE_FALSE(res.aborted());
  CHECK(run.sim.step == 100000);
  const auto& L = run.sim.ledger;
  CHECK(std::isfinite(L.kinetic_J));
  // Kinetic energy bounded by the work done; the ledger closes (1e-3: geometry changes over 1e5 steps).
  CHECK(L.kinetic_J <= L.input_J());
  CHECK(std::abs(L.residual_J()) < 1e-3 * L.work_walls_J);
}

TEST_CASE("a fixed time step far above the stability limit is refused before the run", "[stability][input]") {
  std::string text = test::platen_scene(2, 6.0, "[time_step]\nfixed = \"1e-6 s\"\n");
  const auto scene = test::write_scene(text, "bigdt");
  const auto out = test::temp_dir("bigdt");
  const auto r = test::run_kolsky(scene, out);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("time_step.fixed") && Catch::Contains("stability limit") &&
                        Catch::Contains(scene + ":"));
  CHECK_FALSE(std::filesystem::exists(out));  // nothing written that could pass for a result
}

TEST_CASE("a run that becomes unstable stops with the likely cause and no NaN in its output", "[stability]") {
  // The user switched the up-front check off and chose a step 3x the limit.
  std::string text = test::platen_scene(2, 6.0, "[time_step]\nfixed = \"1.5e-7 s\"\nenforce_limit = false\n");
  const auto out = test::temp_dir("unstable");
  const auto r = test::run_kolsky(test::write_scene(text, "unstable"), out);
  INFO(r.out << r.err);
  CHECK(r.status == 3);
  CHECK_THAT(r.out, Catch::Contains("STOPPED") && Catch::Contains("above the stability limit"));
  // The output keeps what was recorded, all finite, and says how the run ended.
  const auto h5 = out + "/run.h5";
  hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  for (const char* name : {"/series/energy_kinetic", "/series/stress", "/series/time"}) {
    hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    REQUIRE(d >= 0);
    hid_t s = H5Dget_space(d);
    const hssize_t n = H5Sget_simple_extent_npoints(s);
    std::vector<double> v(static_cast<std::size_t>(n));
    if (n > 0) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    for (double x : v) CHECK(std::isfinite(x));
    H5Sclose(s);
    H5Dclose(d);
  }
  // The final state, if written, is finite too.
  if (H5Lexists(f, "/particles", H5P_DEFAULT) > 0) {
    hid_t d = H5Dopen2(f, "/particles/position", H5P_DEFAULT);
    hid_t s = H5Dget_space(d);
    std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    for (double x : v) CHECK(std::isfinite(x));
    H5Sclose(s);
    H5Dclose(d);
  }
  hid_t meta = H5Gopen2(f, "/meta", H5P_DEFAULT);
  hid_t a = H5Aopen(meta, "status", H5P_DEFAULT);
  hid_t t = H5Aget_type(a);
  std::string status(H5Tget_size(t), '\0');
  H5Aread(a, t, status.data());
  CHECK(status.rfind("aborted", 0) == 0);
  H5Tclose(t);
  H5Aclose(a);
  H5Gclose(meta);
  H5Fclose(f);
}
