// Results are bit-for-bit reproducible for a scene and seed, whatever the thread count: pair forces
// are summed per particle in a fixed order and every reduction uses fixed blocks.
#include <omp.h>

#include <catch2/catch.hpp>
#include <cstring>

#include "run/scene_run.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

template <int D>
struct Outcome {
  std::vector<std::vector<double>> rows;
  std::vector<typename Dim<D>::Vec> position;
  std::vector<std::int64_t> step_broken;
  std::int64_t broken = 0;
};

// `threads` threads, or with switch_every > 0 a count that changes between 1 and 2 every that many
// steps (as the thread governor may change it, engine/thread_governor.hpp).
template <int D>
Outcome<D> run_with_threads(const std::string& path, int threads, std::int64_t switch_every = 0) {
  omp_set_num_threads(threads);
  const auto parsed = parse_scene(path);
  SceneRun<D> run(parsed);
  run.runner.progress = false;
  if (switch_every > 0)
    run.sim.pipeline.add({"switch_threads", "the thread count changes between steps", Hook::after_integrate,
                          [switch_every](std::int64_t step) { omp_set_num_threads(1 + static_cast<int>(step / switch_every % 2)); }});
  const auto res = run.runner.run();
  INFO(res.status);
  REQUIRE_FALSE(res.aborted());
  Outcome<D> o{run.recorder.rows(), run.sim.particles.position, run.sim.bonds.step_broken, 0};
  for (auto b : run.sim.broken) o.broken += b;
  return o;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("the same scene on 1 and 2 threads, or a count switched between steps, gives bit-identical series and final state",
                       "[reproducibility]", ((int D), D), 2, 3) {
  // Breakage, friction, damping, walls with friction and a rebuilt neighbour list: every stage.
  const std::string extra = "[damping]\nalpha = 0.05\n";
  std::string text = test::platen_scene(D, D == 2 ? 20.0 : 5.2, extra, 24, 48, 200.0, 0.006);
  text.replace(text.find("[platen]\n"), 9, "[platen]\nmu_c = 10\n");  // frictional platens
  const auto path = test::write_scene(text, "threads");
  const auto one = run_with_threads<D>(path, 1);
  REQUIRE(one.position.size() > kParallelMin);  // large enough that the stages do run in parallel
  // On 2 threads throughout, and switching between 1 and 2 every 7 steps.
  for (const std::int64_t switch_every : {std::int64_t{0}, std::int64_t{7}}) {
    INFO("thread count switched every " << switch_every << " steps (0: never)");
    const auto two = run_with_threads<D>(path, 2, switch_every);
    omp_set_num_threads(2);
    REQUIRE(one.broken > 0);  // the test covers breakage
    REQUIRE(one.rows.size() == two.rows.size());
    for (std::size_t r = 0; r < one.rows.size(); ++r)
      REQUIRE(std::memcmp(one.rows[r].data(), two.rows[r].data(), one.rows[r].size() * sizeof(double)) == 0);
    REQUIRE(one.position.size() == two.position.size());
    for (std::size_t i = 0; i < one.position.size(); ++i)
      REQUIRE(std::memcmp(one.position[i].data(), two.position[i].data(), D * sizeof(double)) == 0);
    CHECK(one.step_broken == two.step_broken);
  }
}

TEST_CASE("repeated runs of the same scene and seed are identical, another seed is not", "[reproducibility]") {
  const auto path = test::write_scene(test::platen_scene(2, 6.0, "", 24, 48, 100.0, 0.002), "seed");
  const auto a = run_with_threads<2>(path, 2);
  const auto b = run_with_threads<2>(path, 2);
  CHECK(a.rows == b.rows);
  std::string other = test::platen_scene(2, 6.0, "", 24, 48, 100.0, 0.002);
  other.replace(other.find("seed = 3"), 8, "seed = 4");
  const auto c = run_with_threads<2>(test::write_scene(other, "seed"), 2);
  CHECK(a.rows != c.rows);
}
