#pragma once
// Small builders shared by the tests: hand-made particle systems with known answers.
#include <cmath>

#include "engine/simulation.hpp"

namespace kolsky::test {

inline InterfaceParams interface(double E, double nu, double mu_deg, double C, double T) {
  InterfaceParams p;
  p.name = "test";
  p.E_c_Pa = E;
  p.nu_c = nu;
  p.tan_mu = std::tan(mu_deg * M_PI / 180.0);
  p.C_Pa = C;
  p.T_Pa = T;
  return p;
}

// One phase, one interface.
template <int D>
void single_material(Simulation<D>& sim, double density, const InterfaceParams& p) {
  sim.interfaces = InterfaceTable{};
  const auto ph = sim.interfaces.add_phase({"solid", density});
  const auto k = sim.interfaces.add_interface(p);
  sim.interfaces.set_rule(ph, ph, k);
}

template <int D>
std::size_t add_sphere(Simulation<D>& sim, const typename Dim<D>::Vec& x, double r,
                       const typename Dim<D>::Vec& v = Dim<D>::Vec::Zero()) {
  auto& P = sim.particles;
  const std::size_t i = P.size();
  P.position.push_back(x);
  P.velocity.push_back(v);
  P.angular_velocity.push_back(Dim<D>::zero_ang());
  P.force.push_back(Dim<D>::Vec::Zero());
  P.torque.push_back(Dim<D>::zero_ang());
  P.radius.push_back(r);
  P.mass.push_back(0);
  P.inv_mass.push_back(0);
  P.inv_inertia.push_back(0);
  P.phase.push_back(0);
  P.clump.push_back(-1);
  P.id.push_back(static_cast<std::int32_t>(i));
  P.set_sphere_mass(i, sim.interfaces.phases()[0].density_kg_m3);
  return i;
}

// Mortar and steel phases with the RC-beam study's moduli (Table 1: mortar 11.2 GPa, steel 67.2 GPa,
// their ITZ 7.84 GPa) and the given bond strengths (T = C), as scene text.
inline std::string mortar_and_steel(const std::string& mortar_strength, const std::string& steel_strength,
                                    const std::string& itz_strength) {
  const auto iface = [](const std::string& name, const std::string& a, const std::string& b, const std::string& E,
                        double nu, const std::string& mu, const std::string& strength) {
    return "[interfaces." + name + "]\nphases = [\"" + a + "\", \"" + b + "\"]\nE_c = \"" + E + "\"\nnu_c = " +
           std::to_string(nu) + "\nmu_c = \"" + mu + "\"\nC = \"" + strength + "\"\nT = \"" + strength + "\"\n";
  };
  return "[materials.mortar]\ndensity = \"2100 kg/m^3\"\n[materials.steel]\ndensity = \"7850 kg/m^3\"\n" +
         iface("mortar", "mortar", "mortar", "11.2 GPa", 0.2, "18 deg", mortar_strength) +
         iface("steel", "steel", "steel", "67.2 GPa", 0.3, "0 deg", steel_strength) +
         iface("steel-itz", "steel", "mortar", "7.84 GPa", 0.2, "18 deg", itz_strength);
}

// A 60 x 12 mm mortar beam with a ribbed steel bar 3 mm above its bottom face, struck through a
// Hopkinson bar's nose for 0.15 ms (scene text): bars' waves, the rig's gauges and the bar's N(s).
inline std::string reinforced_hopkinson_beam() {
  return "dimension = 2\nseed = 2\n" + mortar_and_steel("24 MPa", "3 GPa", "16.8 MPa") + R"(
[particles]
source = "generate"
bond_range = 1.02
[particles.generate]
size = ["60 mm", "12 mm"]
r_min = "0.3 mm"
r_max = "0.6 mm"
phase = "mortar"
[reinforcement.bar]
diameter = "2 mm"
position = ["3 mm"]
rib_height = "0.3 mm"
rib_width = "0.5 mm"
rib_spacing = "2 mm"
r_min = "0.12 mm"
r_max = "0.15 mm"
[bending]
span = "50 mm"
roller_radius = "5 mm"
roller_E_c = "200 GPa"
control = "hopkinson_bar"
speed = "2 m/s"
bar_length = "1 m"
striker_length = "0.1 m"
[damping]
alpha = 0.0
[stop]
time = "0.15 ms"
)";
}

}  // namespace kolsky::test

#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

namespace kolsky::test {

// Writes a scene text to a fresh file in the temp directory and returns its path.
inline std::string write_scene(const std::string& text, const std::string& stem = "scene") {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() / "kolsky-tests";
  std::filesystem::create_directories(dir);
  const auto path = dir / (stem + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".toml");
  std::ofstream(path) << text;
  return path.string();
}

// A bonded mortar specimen compressed by a platen; `extra` is appended (more sections or keys).
inline std::string platen_scene(int dimension, double side_mm, const std::string& extra, double T_MPa = 24,
                                double C_MPa = 48, double rate = 10.0, double strain = 5e-4) {
  std::string size = dimension == 2 ? "[\"" + std::to_string(side_mm) + " mm\", \"" + std::to_string(side_mm) + " mm\"]"
                                    : "[\"" + std::to_string(side_mm) + " mm\", \"" + std::to_string(side_mm) +
                                          " mm\", \"" + std::to_string(side_mm) + " mm\"]";
  return "dimension = " + std::to_string(dimension) +
         "\nseed = 3\n[materials.mortar]\ndensity = 2400\n"
         "[interfaces.mortar]\nphases = [\"mortar\", \"mortar\"]\nE_c = \"11.2 GPa\"\nnu_c = 0.2\nmu_c = 18\n"
         "C = \"" + std::to_string(C_MPa) + " MPa\"\nT = \"" + std::to_string(T_MPa) + " MPa\"\n"
         "[particles]\nsource = \"generate\"\ncoordination = 4.6\n"
         "[particles.generate]\nsize = " + size + "\nr_min = \"0.125 mm\"\nr_max = \"0.25 mm\"\nphase = \"mortar\"\n"
         "[platen]\nstrain_rate = " + std::to_string(rate) + "\n"
         "[stop]\nstrain = " + std::to_string(strain) + "\n" + extra;
}

}  // namespace kolsky::test

#include <iostream>
#include <sstream>

#include "platen_loading.hpp"
#include "run/run.hpp"
#include "run/scene_run.hpp"
#include "shpb_loading.hpp"

namespace kolsky::test {

struct CommandResult {
  int status = 0;
  std::string out, err;
};

// Runs a command's entry point with std::cout and std::cerr captured (restored on the way out).
template <class Command>
CommandResult captured(Command&& command) {
  std::ostringstream o, e;
  auto* old_out = std::cout.rdbuf(o.rdbuf());
  auto* old_err = std::cerr.rdbuf(e.rdbuf());
  CommandResult r;
  try {
    r.status = command();
  } catch (...) {
    std::cout.rdbuf(old_out);
    std::cerr.rdbuf(old_err);
    throw;
  }
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  r.out = o.str();
  r.err = e.str();
  return r;
}

// Runs `kolsky run` in-process (the run layer's run_scene) with its output and errors captured.
inline CommandResult run_request(const RunRequest& request) {
  std::ostringstream o, e;
  CommandResult r;
  r.status = run_scene(request, o, e);
  r.out = o.str();
  r.err = e.str();
  return r;
}

inline CommandResult run_kolsky(const std::string& scene, const std::string& out_dir, int threads = 0,
                                const std::vector<std::string>& overrides = {}, bool explain = false) {
  RunRequest request;
  request.scene_path = scene;
  request.output_dir = out_dir;
  request.threads = threads;
  request.overrides = overrides;
  request.quiet = true;
  request.explain = explain;
  return run_request(request);
}

// A 6 mm 2D mortar plate (past its peak to 0.7 of it) run at 1, 100 and 1000 1/s into
// DIR/rate-<rate>: a quasi-static reference, a dynamic run and a wave-dominated one, in about a second.
// Returns the scene's path (its stem names the runs).
inline std::string run_plate_at_three_rates(const std::string& dir, const std::string& stem) {
  const auto scene = write_scene(platen_scene(2, 6.0, "post_peak_fraction = 0.7\n", 24, 48, 10.0, 0.01), stem);
  for (const char* rate : {"1", "100", "1000"})
    REQUIRE(run_kolsky(scene, dir + "/rate-" + rate, 0, {std::string("platen.strain_rate=") + rate}).status == 0);
  return scene;
}

// The loadings of a built run, as their own types (a failed REQUIRE if the scene has another).
template <int D>
const PlatenLoading<D>& platen_loading_of(const SceneRun<D>& run) {
  const auto* l = run.template loading_as<PlatenLoading<D>>();
  REQUIRE(l != nullptr);
  return *l;
}
template <int D>
const PlatenTest<D>& platen_of(const SceneRun<D>& run) {
  return platen_loading_of(run).test();
}
template <int D>
const SplitHopkinsonBar<D>& shpb_of(const SceneRun<D>& run) {
  const auto* l = run.template loading_as<ShpbLoading<D>>();
  REQUIRE(l != nullptr);
  return l->bar();
}

inline std::string temp_dir(const std::string& stem) {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() / "kolsky-tests" /
                   (stem + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  return dir.string();
}

}  // namespace kolsky::test
