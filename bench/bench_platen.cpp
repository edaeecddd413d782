// Cost of the engine on the seed's specimen sizes: a 2D bonded plate (30,000 spheres, d = 0.25-0.50
// mm, coordination 4.6) and a 3D bonded block (200,000 spheres) under platen compression with the
// compression study's damping. Prints ns per particle-step, particle-steps per second, memory per
// particle and the share of each pipeline stage, for each thread count. The thread counts take turns
// in windows of one run, so a speed-up compares the same states and the same minutes of the machine.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run/scene_run.hpp"

using namespace kolsky;

namespace {

std::string scene_text(int dim, std::size_t particles, double rate) {
  // Side from the target count at the generator's default solid fraction.
  const double a = 0.125e-3, b = 0.25e-3;
  const double mean_area = M_PI * (a * a + a * b + b * b) / 3.0;
  const double mean_vol = 4.0 / 3.0 * M_PI * (a + b) * (a * a + b * b) / 4.0;
  const double side = dim == 2 ? std::sqrt(particles * mean_area / 0.80) : std::cbrt(particles * mean_vol / 0.58);
  std::ostringstream s;
  s << "dimension = " << dim << "\nseed = 1\n[materials.mortar]\ndensity = 2400\n"
    << "[interfaces.mortar]\nphases = [\"mortar\", \"mortar\"]\nE_c = \"11.2 GPa\"\nnu_c = 0.2\nmu_c = 18\n"
    << "C = \"48 MPa\"\nT = \"24 MPa\"\n[particles]\nsource = \"generate\"\ncoordination = 4.6\n"
    << "[particles.generate]\nsize = [" << side << ", " << side << (dim == 3 ? ", " + std::to_string(side) : "")
    << "]\nr_min = " << a << "\nr_max = " << b << "\nphase = \"mortar\"\n"
    << "[platen]\nstrain_rate = " << rate << "\n[damping]\nalpha = 0.05\n[stop]\nsteps = 1000000000\n";
  return s.str();
}

double peak_rss_bytes() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmHWM:") {
      double kb;
      in >> kb;
      return kb * 1024.0;
    }
    std::getline(in, key);
  }
  return 0.0;
}

template <int D>
void bench(std::size_t particles, std::int64_t steps, int rounds, const std::vector<int>& threads, double rate, bool own_values) {
  const std::string path = "/tmp/kolsky-bench-" + std::to_string(D) + "d.toml";
  std::ofstream(path) << scene_text(D, particles, rate);
  const auto parsed = parse_scene(path);
  omp_set_num_threads(threads.back());
  const auto t0 = std::chrono::steady_clock::now();
  SceneRun<D> run(parsed);
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  auto& sim = run.sim;
  // Every bond with values of its own, equal to its interface's: the same forces, read per bond.
  if (own_values) {
    sim.bonds.own_params.reserve(sim.bonds.size());
    for (std::size_t b = 0; b < sim.bonds.size(); ++b) sim.bonds.own_params.push_back(sim.interfaces[sim.bonds.interface_type[b]]);
  }
  const std::size_t n = sim.particles.size();
  std::printf("\n%dD bonded %s: %zu spheres, %zu bonds, coordination %.2f, built in %.1f s; %zu pairs in the list;"
              " platen at %g 1/s\n", D, D == 2 ? "plate" : "block", n, sim.bonds.size(), run.specimen.coordination, build_s,
              sim.pairs.size(), rate);
  // Warm up (first neighbour rebuilds, page faults). Then the thread counts take turns in windows of
  // steps / rounds steps, so that each sees the same mix of the run's states (at 100 1/s the rebuild
  // rate changes as the platen advances) and of this VM's slow and fast minutes.
  for (int k = 0; k < 50; ++k) sim.advance();
  const std::size_t nt = threads.size();
  const std::int64_t window = std::max<std::int64_t>(1, steps / rounds);
  std::vector<double> seconds(nt, 0.0), fastest(nt, INFINITY), rebuild_s(nt, 0.0);
  std::vector<std::int64_t> rebuilds(nt, 0);
  std::vector<std::vector<double>> stage_s(nt, std::vector<double>(sim.pipeline.stages().size(), 0.0));
  for (int round = 0; round < rounds; ++round)
    for (std::size_t t = 0; t < nt; ++t) {
      omp_set_num_threads(threads[t]);
      std::vector<double> stage0;
      for (const auto& s : sim.pipeline.stages()) stage0.push_back(s.seconds);
      const auto rebuilds0 = sim.rebuilds;
      const double rebuild_s0 = sim.rebuild_seconds;
      const auto a = std::chrono::steady_clock::now();
      for (std::int64_t k = 0; k < window; ++k) sim.advance();
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
      seconds[t] += sec;
      fastest[t] = std::min(fastest[t], sec);
      rebuilds[t] += sim.rebuilds - rebuilds0;
      rebuild_s[t] += sim.rebuild_seconds - rebuild_s0;
      for (std::size_t k = 0; k < stage0.size(); ++k) stage_s[t][k] += sim.pipeline.stages()[k].seconds - stage0[k];
    }
  const double per_step = 1e9 / (static_cast<double>(window) * n);  // ns per particle-step per second
  std::printf("| threads | ns / particle-step | fastest window | particle-steps / s | speed-up | engine bytes / particle |\n");
  std::printf("|---|---|---|---|---|---|\n");
  std::string shares;
  for (std::size_t t = 0; t < nt; ++t) {
    const double ns = seconds[t] / rounds * per_step;
    std::printf("| %d | %.1f | %.1f | %.3g | %.2fx | %.0f |\n", threads[t], ns, fastest[t] * per_step, 1e9 / ns,
                seconds[0] / seconds[t], static_cast<double>(sim.memory_bytes()) / n);
    std::ostringstream o;
    double total = 0.0;
    for (double s : stage_s[t]) total += s;
    o << "  stage shares at " << threads[t] << " thread(s):";
    for (std::size_t k = 0; k < stage_s[t].size(); ++k)
      if (stage_s[t][k] > 0.005 * total)
        o << " " << sim.pipeline.stages()[k].name << " " << std::lround(100.0 * stage_s[t][k] / total) << "%";
    o << " (" << rebuilds[t] << " pair-list rebuilds, " << std::lround(1e3 * rebuild_s[t]) << " ms)";
    shares += o.str() + "\n";
  }
  std::printf("  %d rounds of %lld steps per thread count, taken in turn; speed-up from the totals\n", rounds,
              static_cast<long long>(window));
  std::printf("%s  peak resident memory of the process so far: %.0f bytes / particle (includes the generator)\n",
              shares.c_str(), peak_rss_bytes() / n);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"kolsky_bench: engine cost on the seed's specimen sizes"};
  std::size_t n2 = 30000, n3 = 200000;
  std::int64_t s2 = 3000, s3 = 400;
  std::vector<int> threads{1, 2};
  std::string which = "both";
  double rate = 100.0;
  int rounds = 5;
  bool own_values = false;
  app.add_option("--2d-particles", n2, "spheres in the 2D plate");
  app.add_option("--3d-particles", n3, "spheres in the 3D block");
  app.add_option("--2d-steps", s2, "timed steps, 2D");
  app.add_option("--3d-steps", s3, "timed steps, 3D");
  app.add_option("--threads", threads, "thread counts to time");
  app.add_option("--rounds", rounds, "windows per thread count, the counts taking turns (steps / rounds each)")
      ->check(CLI::PositiveNumber);
  app.add_option("--only", which, "2d, 3d or both")->check(CLI::IsMember({"2d", "3d", "both"}));
  app.add_option("--rate", rate, "platen strain rate in 1/s (high rates rebuild the pair list more often)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--own-bond-values", own_values,
               "give every bond values of its own (its interface's, so the same forces): the cost of reading them per bond");
  CLI11_PARSE(app, argc, argv);
  try {
    if (which != "3d") bench<2>(n2, s2, rounds, threads, rate, own_values);
    if (which != "2d") bench<3>(n3, s3, rounds, threads, rate, own_values);
  } catch (const InputError& e) {
    std::fprintf(stderr, "kolsky_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
