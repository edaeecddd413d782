// Checkpoints and --resume: a run killed (SIGKILL, at any moment) and resumed from its latest
// checkpoint ends with the same series, final state and snapshots, bit for bit, as one that was
// never interrupted, whatever the thread counts of its parts; a checkpoint of another scene, other
// overrides or another build is refused; a damaged one falls back to the previous one; one writer
// per output directory.
#include <fcntl.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>
#include <regex>
#include <thread>

#include "io/checkpoint_file.hpp"
#include "run/checkpoint.hpp"
#include "run_files.hpp"
#include "support.hpp"

using namespace kolsky;
using test::require_identical_runs;
using test::raw;
using test::slurp;
using test::wait_status;
namespace fs = std::filesystem;

namespace {

const std::string kSmallPlaten = std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml";
const std::string kSmallShpb = std::string(KOLSKY_SOURCE_DIR) + "/cases/shpb/small-2d.toml";
const std::string kCube = std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/cube-3d.toml";
const std::string kNotchedBeam = std::string(KOLSKY_SOURCE_DIR) + "/cases/bending/notched-mortar-2d.toml";

// `kolsky run SCENE -o DIR ARGS...` in a child process, its output into DIR.log.
pid_t spawn_run(const std::string& scene, const std::string& dir, const std::vector<std::string>& args) {
  fs::create_directories(fs::path(dir).parent_path());
  std::vector<std::string> all = {KOLSKY_BINARY, "run", scene, "-o", dir, "-q"};
  all.insert(all.end(), args.begin(), args.end());
  return test::spawn_logged(all, dir + ".log");
}

// The step of DIR's latest checkpoint, or -1 while there is none.
std::int64_t checkpoint_step(const std::string& dir) {
  const auto p = checkpoint_progress(dir);
  return p ? p->step : -1;
}

// Waits until DIR's checkpoint is past `after` (a new one was written), up to a minute.
std::int64_t wait_for_checkpoint(const std::string& dir, std::int64_t after) {
  for (int k = 0; k < 6000; ++k) {
    const auto s = checkpoint_step(dir);
    if (s > after) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  FAIL("no new checkpoint in " << dir << " within a minute");
  return -1;
}

// The steps and stepping seconds a run's log reports ("N steps in T s").
std::pair<std::int64_t, double> steps_and_seconds(const std::string& log) {
  std::smatch m;
  REQUIRE(std::regex_search(log, m, std::regex(R"(([0-9]+) steps in ([0-9.eE+-]+) s)")));
  return {std::stoll(m[1]), std::stod(m[2])};
}

// The run of SCENE uninterrupted into DIR/whole (on `threads`), then killed with SIGKILL `kills`
// times into DIR/parts (each time after a new checkpoint, at a random moment before the run could
// end), resumed on alternating thread counts, and finished; both ends compared.
// `inspect`, if given, sees the uninterrupted run's directory before it is removed.
void check_kill_and_resume(const std::string& scene, const std::vector<std::string>& sets, int kills, int threads,
                           std::int64_t every_steps, const std::function<void(const std::string&)>& inspect = {}) {
  const auto dir = test::temp_dir("resume");
  std::vector<std::string> args = sets;
  args.push_back("--set");
  args.push_back("checkpoint.every_steps=" + std::to_string(every_steps));
  auto with_threads = [&](std::vector<std::string> a, int t, bool resume) {
    a.push_back("--threads");
    a.push_back(std::to_string(t));
    if (resume) a.push_back("--resume");
    return a;
  };
  REQUIRE(wait_status(spawn_run(scene, dir + "/whole", with_threads(args, threads, false))) == 0);
  const auto [total_steps, stepping_s] = steps_and_seconds(slurp(dir + "/whole.log"));
  INFO(total_steps << " steps, a checkpoint every " << every_steps);
  REQUIRE(kills * every_steps < total_steps);  // each part writes a new checkpoint before the end
  std::mt19937 random(12345);
  std::int64_t last = -1;
  for (int k = 0; k < kills; ++k) {
    const pid_t child = spawn_run(scene, dir + "/parts", with_threads(args, k % 2 ? threads : 3 - threads, k > 0));
    last = wait_for_checkpoint(dir + "/parts", last);
    // A random moment up to 60 ms on, but within a quarter of the time the steps left took the
    // uninterrupted run: a fast machine must not finish the run before the kill (speed here
    // swings by 2x from minute to minute).
    const double left_ms = 1e3 * stepping_s * static_cast<double>(total_steps - last) / static_cast<double>(total_steps);
    const double bound_ms = std::min(60.0, 0.25 * left_ms);
    std::this_thread::sleep_for(std::chrono::microseconds(
        static_cast<std::int64_t>(1e3 * bound_ms * std::uniform_real_distribution<double>(0.0, 1.0)(random))));
    kill(child, SIGKILL);
    INFO("part " << k << " (" << slurp(dir + "/parts.log") << ")");
    REQUIRE(wait_status(child) == 128 + SIGKILL);  // killed while running, not ended on its own
    last = checkpoint_step(dir + "/parts");
  }
  REQUIRE(wait_status(spawn_run(scene, dir + "/parts", with_threads(args, threads, true))) == 0);
  const std::string log = slurp(dir + "/parts.log");
  INFO(log);
  REQUIRE_THAT(log, Catch::Contains("run completed") && Catch::Contains("after resuming at step"));
  CHECK(require_identical_runs(dir + "/whole", dir + "/parts") > 20);
  if (inspect) inspect(dir + "/whole");
  // A completed run keeps no checkpoint.
  CHECK_FALSE(fs::exists(checkpoint_path(dir + "/parts")));
  fs::remove_all(dir);
}

// `kolsky run SCENE -o DIR --resume` in-process, its output captured (quiet: no progress line;
// otherwise the notes on stderr are there too).
test::CommandResult resume_in_process(const std::string& scene, const std::string& dir, const std::vector<std::string>& overrides,
                                      bool quiet = true, int threads = 0) {
  RunRequest q;
  q.scene_path = scene;
  q.output_dir = dir;
  q.overrides = overrides;
  q.resume = true;
  q.quiet = quiet;
  q.threads = threads;
  return test::run_request(q);
}

}  // namespace

TEST_CASE("a platen run with rigid clumps, killed and resumed on 1 and 2 threads, ends bit-identical", "[checkpoint]") {
  check_kill_and_resume(kSmallPlaten, {"--set", "concrete.aggregates=rigid", "--set", "platen.strain_rate=3"}, 1, 2, 500);
}

TEST_CASE("an SHPB run with rigid clumps and a pulse shaper, killed at random 5 times, ends bit-identical",
          "[checkpoint]") {
  check_kill_and_resume(kSmallShpb,
                        {"--set", "concrete.aggregates=rigid", "--set", "shpb.pulse_shaper.diameter=30 mm", "--set",
                         "shpb.pulse_shaper.thickness=3 mm", "--set", "particles.generate.r_min=0.2 mm", "--set",
                         "particles.generate.r_max=0.4 mm"},
                        5, 1, 300);
}

TEST_CASE("a disc split between the bars, killed 3 times, resumes bit-identical with its centre gauge and peak state",
          "[checkpoint][brazilian]") {
  check_kill_and_resume(std::string(KOLSKY_SOURCE_DIR) + "/cases/tension/shpb-brazilian-2d.toml",
                        {"--set", "particles.generate.r_min=0.2 mm", "--set", "particles.generate.r_max=0.4 mm"}, 3, 1, 500);
}

TEST_CASE("a notched half disc between the bars, killed 3 times, resumes bit-identical with its clip gauge and peak state",
          "[checkpoint][nscb]") {
  check_kill_and_resume(std::string(KOLSKY_SOURCE_DIR) + "/cases/tension/shpb-nscb-2d.toml", {}, 3, 1, 500);
}

TEST_CASE("a cylinder glued to the bars of a tension bar, killed 3 times, resumes bit-identical with its glue",
          "[checkpoint][tension]") {
  check_kill_and_resume(std::string(KOLSKY_SOURCE_DIR) + "/cases/tension/shtb-3d.toml",
                        {"--set", "particles.generate.r_min=1.2 mm", "--set", "particles.generate.r_max=1.6 mm", "--set",
                         "mesostructure.min_gap=1.2 mm", "--set", "stop.time=400 us", "--set", "shpb.glue_strength=3 MPa"},
                        3, 2, 300);
}

TEST_CASE("a Brazilian disc between platens, killed 3 times, resumes bit-identical with its centre gauge",
          "[checkpoint][brazilian]") {
  check_kill_and_resume(std::string(KOLSKY_SOURCE_DIR) + "/cases/tension/brazilian-2d.toml", {}, 3, 1, 1000);
}

TEST_CASE("a spalling bar, killed 3 times, resumes bit-identical with its bar and free-end records", "[checkpoint][spall]") {
  check_kill_and_resume(std::string(KOLSKY_SOURCE_DIR) + "/cases/tension/spall-2d.toml",
                        {"--set", "particles.generate.r_min=0.5 mm", "--set", "particles.generate.r_max=1 mm", "--set",
                         "mesostructure.min_gap=1 mm", "--set", "stop.time=200 us"},
                        3, 1, 500);
}

TEST_CASE("a 3D platen run with rigid clumps, frictional platens and strain snapshots resumes bit-identical",
          "[checkpoint]") {
  check_kill_and_resume(kCube, {"--set", "concrete.aggregates=rigid", "--set", "platen.mu_c=10", "--set",
                                "platen.snapshot_strains=[0.001, 0.002]"},
                        2, 1, 500);
}

TEST_CASE("a notched beam in bending with a pinned support and deflection snapshots, killed 3 times, resumes bit-identical",
          "[checkpoint]") {
  check_kill_and_resume(kNotchedBeam, {"--set", "particles.generate.r_min=0.4 mm", "--set", "particles.generate.r_max=0.8 mm",
                                       "--set", "bending.snapshot_deflections=[\"0.02 mm\", \"0.04 mm\"]"},
                        3, 1, 2000);
}

TEST_CASE("a reinforced beam under a Hopkinson bar's nose, killed 3 times, resumes bit-identical", "[checkpoint]") {
  // The bars' waves and gauge record (the rig's) and the reinforcement's record of N(s) both go on
  // from a checkpoint as if never stopped.
  const auto scene = test::write_scene(test::reinforced_hopkinson_beam(), "reinforced-hopkinson");
  check_kill_and_resume(scene, {}, 3, 1, 1500);
}

TEST_CASE("a beam whose steel yields, killed 3 times, resumes bit-identical with its bonds' plastic stretch",
          "[checkpoint]") {
  // The yielding bonds' moved U_0 and plastic stretch are state that earlier steps wrote: a resumed
  // run must carry them on. 3D, so that the lanes hand the yielding bonds to the scalar law.
  std::string materials = test::mortar_and_steel("24 MPa", "3 GPa", "16.8 MPa");
  const std::string steel_T = "T = \"3 GPa\"\n";
  const auto at = materials.find(steel_T);
  REQUIRE(at != std::string::npos);
  materials.insert(at + steel_T.size(), "T_yield = \"20 MPa\"\nhardening = 0.1\n");
  const auto scene = test::write_scene("dimension = 3\nseed = 2\n" + materials + R"(
[particles]
source = "generate"
bond_range = 1.02
[particles.generate]
size = ["24 mm", "4 mm", "6 mm"]
r_min = "0.35 mm"
r_max = "0.5 mm"
phase = "mortar"
[reinforcement.bar]
diameter = "2 mm"
position = ["2 mm", "1.8 mm"]
rib_height = "0.3 mm"
rib_width = "0.5 mm"
rib_spacing = "2 mm"
r_min = "0.14 mm"
r_max = "0.15 mm"
[bending]
span = "20 mm"
roller_radius = "3 mm"
roller_E_c = "200 GPa"
speed = "0.5 m/s"
[damping]
alpha = 0.05
[stop]
time = "0.06 ms"
)",
                                       "yielding-steel");
  check_kill_and_resume(scene, {}, 3, 1, 800, [](const std::string& whole) {
    const hid_t f = H5Fopen((whole + "/run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(f >= 0);
    REQUIRE(H5Lexists(f, "/bonds/plastic_stretch", H5P_DEFAULT) > 0);
    const auto bytes = raw(f, "/bonds/plastic_stretch");
    H5Fclose(f);
    std::vector<double> stretch(bytes.size() / sizeof(double));
    std::memcpy(stretch.data(), bytes.data(), bytes.size());
    const auto yielded = std::count_if(stretch.begin(), stretch.end(), [](double p) { return p > 0.0; });
    INFO(yielded << " bonds yielded");
    CHECK(yielded > 0);  // else the test would not test the plastic state
  });
}

TEST_CASE("SIGTERM writes a checkpoint and stops the run with status 3, and a resumed run goes on from it", "[checkpoint]") {
  const auto dir = test::temp_dir("sigterm");
  // At 2 1/s the run takes some 30,000 steps: the signal arrives well before its end.
  const pid_t child = spawn_run(kSmallPlaten, dir, {"--set", "checkpoint.every_steps=100000", "--set", "platen.strain_rate=2"});
  // Wait until the run is stepping (its series has rows), then ask it to stop as a batch system does.
  for (int k = 0; k < 6000 && !(fs::exists(dir + "/series.csv") && fs::file_size(dir + "/series.csv") > 20000); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(child, SIGTERM);
  CHECK(wait_status(child) == 3);
  const std::string log = slurp(dir + ".log");
  CHECK_THAT(log, Catch::Contains("interrupted by SIGTERM") && Catch::Contains("checkpoint written: continue with --resume"));
  const auto step = checkpoint_step(dir);
  CHECK(step > 0);
  CHECK_THAT(slurp(dir + "/series.csv"), Catch::Contains("# run aborted: interrupted by SIGTERM"));
  REQUIRE(wait_status(spawn_run(kSmallPlaten, dir,
                                {"--set", "checkpoint.every_steps=100000", "--set", "platen.strain_rate=2", "--resume"})) == 0);
  CHECK_THAT(slurp(dir + ".log"), Catch::Contains("after resuming at step " + std::to_string(step)));
  CHECK_THAT(slurp(dir + "/series.csv"), !Catch::Contains("# run"));  // the resumed CSV is whole
  fs::remove_all(dir);
}

TEST_CASE("a checkpoint of another scene, other overrides or another build is refused, naming the difference",
          "[checkpoint]") {
  const auto dir = test::temp_dir("refuse");
  // The small concrete at 2 1/s (some 30,000 steps): killed long before its end.
  std::string text = slurp(kSmallPlaten);
  text.replace(text.find("strain_rate = \"10 1/s\""), 22, "strain_rate = \"2 1/s\"");
  const auto scene = test::write_scene(text, "refuse");
  const pid_t child = spawn_run(scene, dir, {"--set", "checkpoint.every_steps=200", "--set", "damping.alpha=0.05"});
  wait_for_checkpoint(dir, -1);
  kill(child, SIGKILL);
  wait_status(child);
  const std::string checkpoint = slurp(checkpoint_path(dir));

  SECTION("another scene text: the first line that differs") {
    std::ofstream(scene, std::ios::app) << "# an edit\n";
    const auto res = resume_in_process(scene, dir, {"checkpoint.every_steps=200", "damping.alpha=0.05"});
    CHECK(res.status == 2);
    CHECK_THAT(res.err, Catch::Contains("written for another scene text") && Catch::Contains("'# an edit' in the scene") &&
                            Catch::Contains("start again without --resume"));
  }
  SECTION("other overrides, checkpoint.* aside") {
    const auto res = resume_in_process(scene, dir, {"checkpoint.every_steps=999", "damping.alpha=0.06"});
    CHECK(res.status == 2);
    CHECK_THAT(res.err, Catch::Contains("--set damping.alpha=0.05") && Catch::Contains("--set damping.alpha=0.06"));
    CHECK(slurp(checkpoint_path(dir)) == checkpoint);  // a refused resume leaves the checkpoint alone
  }
  SECTION("another build") {
    // The same state under another build's name, written as that build would have.
    const ParsedScene parsed = parse_scene(scene, {"damping.alpha=0.05"});
    SceneRun<2> run(parsed);
    CheckpointIdentity id = checkpoint_identity(parsed, {"damping.alpha=0.05"});
    id.build = "kolsky 0.0 (git 000000000000, x86-64, GCC 1.0)";
    write_checkpoint(checkpoint_path(dir), run, id, 0.0);
    const auto res = resume_in_process(scene, dir, {"damping.alpha=0.05"});
    CHECK(res.status == 2);
    CHECK_THAT(res.err, Catch::Contains("written by kolsky 0.0 (git 000000000000") && Catch::Contains("and this is kolsky") &&
                            Catch::Contains("would not go on exactly"));
  }
  fs::remove_all(dir);
}

TEST_CASE("a damaged latest checkpoint falls back to the previous one, and two damaged ones are refused", "[checkpoint]") {
  const auto dir = test::temp_dir("damaged");
  const std::vector<std::string> sets = {"checkpoint.every_steps=300", "platen.strain_rate=2"};
  const pid_t child = spawn_run(kSmallPlaten, dir, {"--set", sets[0], "--set", sets[1]});
  wait_for_checkpoint(dir, 300);  // so that there is a previous one too
  kill(child, SIGKILL);
  wait_status(child);
  REQUIRE(fs::exists(previous_checkpoint_path(checkpoint_path(dir))));
  auto flip_a_byte = [](const fs::path& p) {
    std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
    const auto middle = static_cast<std::streamoff>(fs::file_size(p) / 2);
    f.seekg(middle);
    const char c = static_cast<char>(f.get());
    f.seekp(middle);
    f.put(static_cast<char>(~c));
  };
  flip_a_byte(checkpoint_path(dir));
  SECTION("the previous one is used, and the run says why") {
    const auto res = resume_in_process(kSmallPlaten, dir, sets, false);
    CHECK(res.status == 0);
    CHECK_THAT(res.err, Catch::Contains("damaged (its CRC-32 does not match") && Catch::Contains("resuming from the previous checkpoint"));
  }
  SECTION("both damaged: refused, nothing written") {
    flip_a_byte(previous_checkpoint_path(checkpoint_path(dir)));
    const auto before = fs::last_write_time(dir + "/run.h5");
    const auto res = resume_in_process(kSmallPlaten, dir, sets);
    CHECK(res.status == 2);
    CHECK_THAT(res.err, Catch::Contains("damaged") && Catch::Contains("and the previous one"));
    CHECK(fs::last_write_time(dir + "/run.h5") == before);
  }
  fs::remove_all(dir);
}

TEST_CASE("resuming without a checkpoint starts from step 0, and resuming a completed run does nothing", "[checkpoint]") {
  const auto dir = test::temp_dir("fresh");
  const auto first = resume_in_process(kSmallPlaten, dir, {}, false);
  CHECK(first.status == 0);
  CHECK_THAT(first.err, Catch::Contains("no checkpoint in " + dir + ": starting from step 0"));
  const auto again = resume_in_process(kSmallPlaten, dir, {});
  CHECK(again.status == 0);
  CHECK_THAT(again.out, Catch::Contains("run already completed") && Catch::Contains("nothing to resume"));
  fs::remove_all(dir);
}

TEST_CASE("one writer per output directory: a live writer's directory is refused, a dead writer's lock taken over",
          "[checkpoint]") {
  const auto dir = test::temp_dir("lock");
  const pid_t child = spawn_run(kSmallPlaten, dir, {"--set", "checkpoint.every_steps=200", "--set", "platen.strain_rate=2"});
  wait_for_checkpoint(dir, -1);
  const auto second = test::run_kolsky(kSmallPlaten, dir);
  CHECK(second.status == 2);
  CHECK_THAT(second.err, Catch::Contains("another run is writing there (kolsky pid " + std::to_string(child) + " on host") &&
                             Catch::Contains("give this run another output directory"));
  kill(child, SIGKILL);  // the lock file keeps its text, but the lock is gone with the process
  wait_status(child);
  const auto res = resume_in_process(kSmallPlaten, dir, {"checkpoint.every_steps=200", "platen.strain_rate=2"}, false, 2);
  CHECK(res.status == 0);
  CHECK_THAT(res.err, Catch::Contains("took over " + dir + " from a writer that ended without releasing it (kolsky pid " +
                                      std::to_string(child)));
  fs::remove_all(dir);
}
