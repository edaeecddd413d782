#include "specimen_command.hpp"

#include <filesystem>
#include <iostream>

#include "io/output_error.hpp"
#include "scene_run.hpp"
#include "specimen_export.hpp"

namespace kolsky {

namespace {

template <int D>
SpecimenFiles build_and_write(const ParsedScene& scene, const std::string& dir) {
  const SceneRun<D> run(scene);
  const auto files = write_specimen_csv(run.sim, dir);
  std::cout << "specimen: " << run.sim.particles.size() << " spheres, " << run.sim.bonds.size() << " bonds (generated in "
            << run.specimen.build_seconds << " s)\nwritten: " << files.spheres << ", " << files.bonds << ", " << files.phases
            << "\n";
  return files;
}

}  // namespace

int specimen_command(const SpecimenOptions& o) {
  try {
    const auto scene = parse_scene(o.scene_path, o.overrides);
    const std::string dir = !o.output_dir.empty()
                                ? o.output_dir
                                : "out/" + std::filesystem::path(o.scene_path).stem().string() + "-specimen";
    try {
      if (scene.engine.dimension == 2) build_and_write<2>(scene, dir);
      else build_and_write<3>(scene, dir);
    } catch (const OutputError& err) {
      std::cerr << "kolsky: " << err.what() << "\n";
      return 1;
    }
    return 0;
  } catch (const InputError& err) {
    std::cerr << "kolsky: " << err.what() << "\n";
    return 2;
  } catch (const SimulationAborted& err) {
    std::cerr << "kolsky: " << o.scene_path << ": the run cannot be set up as given: " << err.what() << "\n";
    return 2;
  }
}

}  // namespace kolsky
