// A run split over MPI ranks (engine/rank_layout.hpp): the cut of the force blocks, and runs of each
// loading on 2 and 4 ranks (mpirun, oversubscribed on this machine) that end bit-identical to the
// same run on one rank: series, final state and snapshots, byte for byte. A split run stopped by a
// signal resumes from its checkpoint on another rank count, bit-identical too.
#include <signal.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <numeric>
#include <regex>
#include <random>
#include <thread>

#include "engine/rank_layout.hpp"
#include "run/checkpoint.hpp"
#include "run_files.hpp"
#include "support.hpp"

using namespace kolsky;
using test::wait_status;
namespace fs = std::filesystem;

namespace {

bool have_mpirun() { return std::system("command -v mpirun > /dev/null 2>&1") == 0; }

// `kolsky run SCENE -o DIR -q --threads 1 ARGS...` on `ranks` ranks (mpirun for more than one),
// its output into DIR.log; returns the child's pid.
pid_t spawn_on_ranks(int ranks, const std::string& scene, const std::string& dir, const std::vector<std::string>& args) {
  fs::create_directories(fs::path(dir).parent_path());
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);  // CI runs as root
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  std::vector<std::string> all;
  if (ranks > 1) all = {"mpirun", "-np", std::to_string(ranks), "--oversubscribe"};
  for (const std::string& a : {std::string(KOLSKY_BINARY), std::string("run"), scene, std::string("-o"), dir, std::string("-q"),
                               std::string("--threads"), std::string("1")})
    all.push_back(a);
  all.insert(all.end(), args.begin(), args.end());
  return test::spawn_logged(all, dir + ".log");
}

// SCENE on one rank, then on each of `rank_counts`: every run file equal to the first. `inspect`, if
// given, sees each split run's log.
void check_split_runs(const std::string& scene, const std::vector<std::string>& sets, const std::vector<int>& rank_counts = {2, 4},
                      const std::function<void(const std::string&)>& inspect = {}) {
  if (!have_mpirun()) {
    WARN("mpirun not installed: runs split over ranks are not tested");
    return;
  }
  const auto dir = test::temp_dir("split");
  REQUIRE(wait_status(spawn_on_ranks(1, scene, dir + "/one", sets)) == 0);
  for (int ranks : rank_counts) {
    const std::string part = dir + "/ranks-" + std::to_string(ranks);
    const int status = wait_status(spawn_on_ranks(ranks, scene, part, sets));
    INFO(ranks << " ranks: " << test::slurp(part + ".log"));
    REQUIRE(status == 0);
    CHECK(test::require_identical_runs(dir + "/one", part) > 20);
    if (inspect) inspect(test::slurp(part + ".log"));
  }
  fs::remove_all(dir);
}

const std::string kCases = std::string(KOLSKY_SOURCE_DIR) + "/cases";

}  // namespace

TEST_CASE("the force blocks are cut into one range a rank, each within a block of an equal share of the work", "[ranks]") {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> work(0.5, 1.5);
  for (int ranks = 1; ranks <= 6; ++ranks)
    for (std::size_t blocks : {std::size_t(ranks), std::size_t(8 * ranks), std::size_t(101)}) {
      if (blocks < static_cast<std::size_t>(ranks)) continue;
      std::vector<double> w(blocks);
      for (auto& x : w) x = work(random);
      const auto cut = split_blocks(w, ranks);
      INFO(ranks << " ranks, " << blocks << " blocks");
      REQUIRE(cut.size() == static_cast<std::size_t>(ranks) + 1);
      CHECK(cut.front() == 0);
      CHECK(cut.back() == blocks);
      const double total = std::accumulate(w.begin(), w.end(), 0.0);
      for (int r = 1; r <= ranks; ++r) CHECK(cut[r] > cut[r - 1]);  // every rank has its blocks
      // With room to choose (8 blocks a rank and more), each cut is the boundary nearest its equal
      // share, so it is off by at most half a block (0.75) and a rank's work by at most 2 x 0.75.
      if (blocks >= std::size_t(8 * ranks))
        for (int r = 0; r < ranks; ++r) {
          const double mine = std::accumulate(w.begin() + cut[r], w.begin() + cut[r + 1], 0.0);
          CHECK(std::abs(mine - total / ranks) <= 2 * 0.75);
        }
    }
  CHECK_THROWS_WITH(split_blocks(std::vector<double>(3, 1.0), 4), Catch::Contains("too few for 4 ranks") && Catch::Contains("at most 3 ranks"));
  CHECK(split_blocks(std::vector<double>(1, 1.0), 1) == std::vector<std::size_t>{0, 1});
}

// Both have 8 force blocks: 2 and 4 ranks cut them at even blocks (4; 2, 4, 6), 3 ranks at odd ones
// (3, 5), so both orders of rank_layout.hpp are run.
TEST_CASE("a 2D platen run split over 2, 3 and 4 ranks ends bit-identical to one rank", "[ranks]") {
  check_split_runs(kCases + "/compression/small-2d.toml", {}, {2, 3, 4});
}

TEST_CASE("a run whose rebuilds move the cuts, so that rows of the pair list pass between ranks, ends bit-identical",
          "[ranks]") {
  // Each rank holds only its own spheres' rows. A crushed 2D specimen of 17,095 spheres (67 force
  // blocks) changes its pairs' work per block and their largest index gap as it fails, and the
  // rebuilds move the cuts: the rows that change hands go with their bonds' codes and springs.
  check_split_runs(kCases + "/compression/small-2d.toml",
                   {"--set", "particles.generate.r_min=\"0.125 mm\"", "--set", "particles.generate.r_max=\"0.25 mm\"", "--set",
                    "platen.strain_rate=300", "--set", "stop.strain=0.012", "--set", "stop.post_peak_fraction=0.0001"},
                   {2, 3}, [](const std::string& log) {
                     std::smatch m;
                     REQUIRE(std::regex_search(log, m, std::regex(R"(the cuts moved at ([0-9]+) of ([0-9]+) pair-list rebuilds)")));
                     INFO(m[0]);
                     CHECK(std::stoi(m[1]) > 0);
                   });
}

TEST_CASE("a 3D platen run (touching pairs on SIMD lanes) split over 2, 3 and 4 ranks ends bit-identical", "[ranks]") {
  check_split_runs(kCases + "/compression/cube-3d.toml", {}, {2, 3, 4});
}

TEST_CASE("a 3D platen run under YADE's conventions (tensile breaks delete their contacts) split over 2 ranks ends bit-identical",
          "[ranks][conventions]") {
  // A deleted contact's pair changes its bond code and its interface on the rank that owns it; the
  // bond's break reaches the others through its row, though no pair names the bond any more.
  check_split_runs(kCases + "/compression/cube-3d.toml", {"--set", "contacts.preset=yade"}, {2});
}

TEST_CASE("a 2D run with rigid aggregates (clumps across the cuts) split over 2, 3 and 4 ranks ends bit-identical", "[ranks][clumps]") {
  // A body's members lie in several blocks, on several ranks: their forces reach every rank, which
  // steps every body in one order.
  check_split_runs(kCases + "/compression/small-2d.toml", {"--set", "concrete.aggregates=rigid"}, {2, 3, 4});
}

TEST_CASE("a 3D run with rigid aggregates split over 2 ranks ends bit-identical", "[ranks][clumps]") {
  check_split_runs(kCases + "/compression/cube-3d.toml", {"--set", "concrete.aggregates=rigid"}, {2});
}

TEST_CASE("an SHPB run with its bars split over 2 and 4 ranks ends bit-identical", "[ranks]") {
  check_split_runs(kCases + "/shpb/small-2d.toml", {});
}

TEST_CASE("a Brazilian disc whose centre gauge reads spheres at every sample, split over ranks, ends bit-identical", "[ranks]") {
  check_split_runs(kCases + "/tension/brazilian-2d.toml", {});
}

TEST_CASE("a notched half disc between the bars, whose clip gauge's spheres are shared at each sample, split over ranks ends bit-identical",
          "[ranks]") {
  check_split_runs(kCases + "/tension/shpb-nscb-2d.toml", {});
}

TEST_CASE("a beam in a Hopkinson bend rig (gauges shared, crack length and momentum reduced over the ranks) split over ranks ends bit-identical",
          "[ranks]") {
  check_split_runs(kCases + "/bending/hopkinson-bend-2d.toml", {});
}

TEST_CASE("a notched beam whose rollers follow its crack mouth's opening, to the load's fall after the peak, split over ranks ends bit-identical",
          "[ranks][bending]") {
  // The CMOD control reads the mouth's gauge after every leapfrog, the stops read the deflection
  // gauges between steps and the post-peak stop is armed by the first crack: each rank must see
  // what one rank sees, or its rollers move otherwise (a 2-rank run whose other rank read stale
  // gauges peaked at 6.169 N against 6.133 N, its ledger off by 0.7 % against 0.1 %).
  check_split_runs(kCases + "/bending/notched-mortar-2d.toml",
                   {"--set", "bending.speed=\"200 mm/s\"", "--set", "bending.ramp_time=\"0.05 ms\"", "--set", "bending.control=\"cmod\"",
                    "--set", "bending.cmod_rate=\"50 mm/s\"", "--set", "stop.deflection=\"0.1 mm\""},
                   {2, 3});
}

TEST_CASE("a reinforced beam (its bar's axial forces summed in force blocks, each rank its own rows) split over ranks ends bit-identical",
          "[ranks][reinforcement]") {
  check_split_runs(test::write_scene(test::reinforced_hopkinson_beam(), "reinforced-hopkinson"), {}, {2});  // 2 force blocks
}

TEST_CASE("a spalling bar (free-end gauge from the spheres, three phases) split over ranks ends bit-identical", "[ranks]") {
  check_split_runs(kCases + "/tension/spall-2d.toml", {});
}

TEST_CASE("a split run that cannot be split is refused with exit status 2 and the reason, writing nothing", "[ranks]") {
  if (!have_mpirun()) {
    WARN("mpirun not installed: runs split over ranks are not tested");
    return;
  }
  const auto dir = test::temp_dir("split-refused");
  const std::string scene = kCases + "/compression/small-2d.toml";
  struct Refusal {
    int ranks;
    std::vector<std::string> sets;
    std::string reason;
  };
  // An 8 mm plate of the small case's spheres is one force block: one rank at most.
  for (const auto& [ranks, sets, reason] :
       {Refusal{2, {"--set", "particles.generate.size=[\"8 mm\", \"8 mm\"]"}, "1 force block, too few for 2 ranks"}}) {
    const std::string out = dir + "/ranks-" + std::to_string(ranks);
    const int status = wait_status(spawn_on_ranks(ranks, scene, out, sets));
    const std::string log = test::slurp(out + ".log");
    INFO(log);
    CHECK(status == 2);
    CHECK_THAT(log, Catch::Contains(reason));
    CHECK_FALSE(fs::exists(out + "/run.h5"));
  }
  fs::remove_all(dir);
}

namespace {

// small-2d at 2 1/s with `extra` on 1 rank, and on 2 ranks stopped by SIGTERM and resumed on 4.
void check_split_resume(const std::vector<std::string>& extra) {
  if (!have_mpirun()) {
    WARN("mpirun not installed: runs split over ranks are not tested");
    return;
  }
  const auto dir = test::temp_dir("split-resume");
  const std::string scene = kCases + "/compression/small-2d.toml";
  // At 2 1/s the run takes some 30,000 steps: the signal arrives well before its end.
  std::vector<std::string> sets = {"--set", "checkpoint.every_steps=100000", "--set", "platen.strain_rate=2"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  REQUIRE(wait_status(spawn_on_ranks(1, scene, dir + "/whole", sets)) == 0);
  const pid_t child = spawn_on_ranks(2, scene, dir + "/parts", sets);
  for (int k = 0; k < 6000 && !(fs::exists(dir + "/parts/series.csv") && fs::file_size(dir + "/parts/series.csv") > 20000); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(child, SIGTERM);  // mpirun passes it to both ranks; they agree on the step to stop at
  wait_status(child);
  INFO(test::slurp(dir + "/parts.log"));
  const auto progress = checkpoint_progress(dir + "/parts");
  REQUIRE(progress);
  CHECK(progress->step > 0);
  CHECK_THAT(test::slurp(dir + "/parts/series.csv"), Catch::Contains("# run aborted: interrupted by SIGTERM"));
  std::vector<std::string> resume = sets;
  resume.push_back("--resume");
  REQUIRE(wait_status(spawn_on_ranks(4, scene, dir + "/parts", resume)) == 0);
  CHECK_THAT(test::slurp(dir + "/parts.log"), Catch::Contains("after resuming at step " + std::to_string(progress->step)));
  CHECK(test::require_identical_runs(dir + "/whole", dir + "/parts") > 20);
  fs::remove_all(dir);
}

}  // namespace

TEST_CASE("a split run stopped by SIGTERM resumes from its checkpoint on another rank count, bit-identical", "[ranks][checkpoint]") {
  check_split_resume({});
}

TEST_CASE("a split run with rigid aggregates stopped by SIGTERM resumes on another rank count, bit-identical",
          "[ranks][checkpoint][clumps]") {
  check_split_resume({"--set", "concrete.aggregates=rigid"});
}
