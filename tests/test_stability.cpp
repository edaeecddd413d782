// Hard cases stay numerically stable, and a run that goes unstable anyway stops with a message that
// names the likely cause and leaves no NaN in its output (principle 2).
#include <hdf5.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "run/scene_run.hpp"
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

namespace {

struct HardCase {
  bool completed = false, finite = true;
  double worst_balance = 0.0;  // largest |energy residual| / work done by the platens, over the samples
  double max_speed = 0.0, platen_speed = 0.0, max_speed_outside = 0.0;
  bool faster_than_work = false;
  double p99_speed = 0.0;  // largest over the samples
  double f_c = 0.0;
  std::int64_t broken = 0;
  Eigen::Vector2d where;
  double when = 0, top = 0;
};

// The small concrete at a high rate; samples the fastest sphere and the ledger as it goes.
HardCase run_hard_case(const std::vector<std::string>& overrides) {
  const auto parsed = parse_scene(std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml", overrides);
  SceneRun<2> run(parsed);
  run.runner.progress = false;
  HardCase h;
  auto& sim = run.sim;
  // Spheres whose centres are beyond the lateral faces by more than a diameter have left the specimen.
  const double x_lo = run.specimen.box_min[0] - 1.2e-3, x_hi = run.specimen.box_max[0] + 1.2e-3;
  sim.pipeline.add({"test_probe", "fastest sphere and ledger", Hook::sample,
                    [&](std::int64_t) {
                      for (std::size_t i = 0; i < sim.particles.size(); ++i) {
                        const auto& v = sim.particles.velocity[i];
                        h.finite = h.finite && v.allFinite();
                        const double x = sim.particles.position[i].x();
                        if (x < x_lo || x > x_hi) h.max_speed_outside = std::max(h.max_speed_outside, v.norm());
                        // No sphere holds more kinetic energy than the platens have put in.
                        const double work = sim.ledger.input_J();
                        if (0.5 * sim.particles.mass[i] * v.squaredNorm() > work) h.faster_than_work = true;
                        if (v.norm() > h.max_speed) {
                          h.max_speed = v.norm();
                          h.where = sim.particles.position[i];
                          h.when = sim.time_s;
                          h.top = sim.walls[1].point.y();
                        }
                      }
                      // The 99th percentile of the speeds: a robust statistic of the motion, where
                      // the fastest single sphere of a fragmenting specimen is not.
                      std::vector<double> speed(sim.particles.size());
                      for (std::size_t i = 0; i < speed.size(); ++i) speed[i] = sim.particles.velocity[i].norm();
                      const auto p99 = speed.begin() + static_cast<long>(0.99 * static_cast<double>(speed.size()));
                      std::nth_element(speed.begin(), p99, speed.end());
                      h.p99_speed = std::max(h.p99_speed, *p99);
                      const auto& L = sim.ledger;
                      h.finite = h.finite && std::isfinite(L.residual_J());
                      if (L.work_walls_J > 0.0) h.worst_balance = std::max(h.worst_balance, std::abs(L.residual_J()) / L.work_walls_J);
                    },
                    sim.sample_every});
  const auto res = run.runner.run();
  INFO(res.status);
  h.completed = !res.aborted();
  h.platen_speed = test::platen_of(run).platen_speed_m_s();
  h.f_c = test::platen_of(run).peak().stress_Pa;
  for (auto b : sim.broken) h.broken += b;
  return h;
}

// `h` at the scene's step, `half` at half of it. `loaded` says the platen drives the motion (so its
// speed bounds the bulk of it); false where the specimen's own stored energy does.
void check_hard_case(const HardCase& h, const HardCase& half, bool loaded = true) {
  for (const auto* c : {&h, &half}) {
    CHECK(c->completed);
    CHECK(c->finite);
    // Energy: the ledger closes within 2 % of the work done at every sample: the lab's threshold for
    // a run to be trusted (its watchdog stops one that creates 10 %).
    INFO("worst ledger residual / work " << c->worst_balance);
    CHECK(c->worst_balance < 0.02);
  }
  // Speed bounds from the loading. No sphere's kinetic energy exceeds the work the platens have done
  // so far (an unstable step creates energy and breaks this). A compressive wave moves the material
  // at the platen speed v_p and a free face (the lateral faces, the pores) reflects it into tension,
  // doubling it: 2 v_p bounds the bulk of the motion, and the 99th percentile of the speeds must stay
  // below 2.5 v_p (measured 1.98-2.03 v_p). Single spheres go faster where pores and fragments focus
  // the waves (measured 3.2-4.7 v_p); those are checked against half the step below.
  for (const auto* c : {&h, &half}) CHECK_FALSE(c->faster_than_work);
  INFO("fastest sphere that left the specimen " << h.max_speed_outside << " m/s");
  INFO("fastest sphere " << h.max_speed << " m/s (" << half.max_speed << " at half the step), platen " << h.platen_speed
                         << " m/s, at " << h.where.transpose() << " m, t " << h.when << " s");
  CHECK(h.max_speed > 0.5 * h.platen_speed);  // the probe saw the loading at all
  if (loaded) CHECK(h.p99_speed < 2.5 * h.platen_speed);
  // Halving the step: the motion as a whole (99th percentile of the speeds) agrees within 5 %; the
  // single fastest sphere and the top of the oscillating, wave-dominated stress at 1000 1/s are
  // extreme values of a fragmenting specimen and move more (measured up to 9 % and 16 %). An unstable
  // step would change them by orders of magnitude.
  INFO("99th percentile speed " << h.p99_speed << " / " << half.p99_speed << " m/s");
  CHECK(half.p99_speed == Approx(h.p99_speed).epsilon(0.05));
  CHECK(half.max_speed == Approx(h.max_speed).epsilon(0.25));
  INFO("f_c " << h.f_c << " / " << half.f_c << " Pa, broken " << h.broken << " / " << half.broken);
  CHECK(half.f_c == Approx(h.f_c).epsilon(0.25));
  // The cracking does not depend on the step (measured 1-2 %).
  CHECK(static_cast<double>(half.broken) == Approx(static_cast<double>(h.broken)).epsilon(0.05));
}

}  // namespace

namespace {

// The small concrete at `rate` with `variants`, at the step of `safety` and at half of it.
HardCase check_hard(const std::vector<std::string>& variants, const char* rate = "1000 1/s", double safety = 0.5,
                    const char* strain = "0.08", bool loaded = true) {
  std::vector<std::string> set = {std::string("platen.strain_rate=\"") + rate + "\"", std::string("stop.strain=") + strain,
                                  "time_step.safety_factor=" + std::to_string(safety)};
  set.insert(set.end(), variants.begin(), variants.end());
  auto half = set;
  half.push_back("time_step.safety_factor=" + std::to_string(safety / 2.0));  // the later --set wins
  const auto h = run_hard_case(set);
  check_hard_case(h, run_hard_case(half), loaded);
  CHECK(h.broken > 0);
  return h;
}

void check_at_1000(const std::string& variant) { check_hard({variant}); }

}  // namespace

TEST_CASE("1000 1/s with 10x aggregate stays stable: finite, ledger within 2 %, speed bounded", "[stability][concrete]") {
  check_at_1000("concrete.aggregate_factor=10");
}

TEST_CASE("rigid aggregates at 1000 1/s stay stable: finite, ledger within 2 %, speed bounded", "[stability][concrete][clumps]") {
  check_at_1000("concrete.aggregates=rigid");
}

TEST_CASE("SHPB at a high striker speed fragments the concrete and stays stable", "[stability][shpb]") {
  // The small concrete between 50 mm bars, striker at 40 m/s: above 500 1/s, most bonds break.
  const auto parsed = parse_scene(std::string(KOLSKY_SOURCE_DIR) + "/cases/shpb/small-2d.toml",
                                  {"shpb.striker.velocity=\"40 m/s\"", "stop.time=\"120 us\""});
  SceneRun<2> run(parsed);
  run.runner.progress = false;
  const auto res = run.runner.run();
  INFO(res.status);
  REQUIRE_FALSE(res.aborted());
  const auto& sim = run.sim;
  const auto& b = test::shpb_of(run);
  for (const auto& v : sim.particles.velocity) REQUIRE(v.allFinite());
  const double rate = b.specimen_strain() / sim.time_s;
  std::int64_t broken = 0;
  for (auto k : sim.broken) broken += k;
  INFO("mean strain rate " << rate << " 1/s, broken " << broken << " of " << sim.bonds.size() << ", ledger "
                           << sim.ledger.sampled_error);
  CHECK(rate > 500.0);
  CHECK(broken > static_cast<std::int64_t>(sim.bonds.size()) / 2);
  // The specimen's ledger within 2 % (as every hard case), the coupling's energy within 1e-3 of the
  // striker's (the bars' ledger is exact to the trapezoidal rule: measured 1e-5).
  CHECK(std::abs(sim.ledger.sampled_error) < 0.02);
  const double e0 = b.striker_energy_J();
  CHECK(std::abs(e0 - b.bar_energy_J() - sim.ledger.work_walls_J) < 1e-3 * e0);
}

TEST_CASE("no damping (alpha_d = 0) at 1000 1/s stays stable: finite, ledger within 2 %, speed bounded",
          "[stability][concrete]") {
  // Without Cundall damping nothing takes energy out but friction and breakage: an unstable step
  // would show as energy created, which the ledger and the speed bounds catch.
  check_at_1000("damping.alpha=0");
}

TEST_CASE("safety factor 0.9 on the concrete at 1000 1/s stays stable: finite, ledger within 2 %, speed bounded",
          "[stability][concrete]") {
  // 0.9 of the stability limit of the stiffest spheres, while the cracks change the network every step.
  check_hard({}, "1000 1/s", 0.9);
}

TEST_CASE("steel platens on the concrete (27x the ITZ stiffness) at 1000 1/s stay stable", "[stability][concrete]") {
  // E_c 210 GPa against the ITZ's 7.84 GPa (and the aggregate's 22.4): the stiffest contacts are the
  // platen's, so they set the step; the run is checked as the others.
  check_at_1000("platen.E_c=\"210 GPa\"");
}

TEST_CASE("a specimen generated with large initial overlaps stays stable under load", "[stability][concrete]") {
  // The densest packing the generator takes (0.86 in 2D) leaves overlaps of ~0.13 radius that no bond
  // holds at U_0: those contacts push apart from the first step. A 30 mm specimen keeps it short.
  // The motion then comes from that stored energy, not the platen (99th percentile of the speeds
  // 14 m/s against a 3 m/s platen), so the bound is the energy itself: no sphere holds more kinetic
  // energy than the work done plus the energy stored at the start (the ledger's input), the ledger
  // closes, and half the step gives the same motion.
  const auto h = check_hard({"particles.generate.packing_fraction=0.86", "particles.generate.size=[\"30 mm\", \"30 mm\"]"},
                            "100 1/s", 0.5, "0.01", false);
  CHECK(h.f_c > 0.0);
}

TEST_CASE("a fully fragmented specimen stays stable: bonds 1000x weaker, compressed to 5 % at 100 1/s",
          "[stability][concrete]") {
  // Every bond breaks in the first strains; the rest is a granular flow of single spheres and small
  // fragments under the platens, which the ledger, the speed bounds and the half step must still hold.
  const auto h = check_hard({"concrete.mortar.C=\"0.048 MPa\"", "concrete.mortar.T=\"0.024 MPa\""}, "100 1/s", 0.5, "0.05");
  CHECK(static_cast<double>(h.broken) > 0.9 * 6826);  // of the 6,826 bonds of small-2d
}
