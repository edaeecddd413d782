#include "specimen_command.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "io/output_error.hpp"
#include "scene_run.hpp"
#include "specimen/lammps_data.hpp"
#include "specimen/yade_text.hpp"
#include "specimen_export.hpp"

namespace kolsky {

namespace {

template <int D>
void build_and_write(const ParsedScene& scene, const std::string& dir, const std::vector<std::string>& formats) {
  const SceneRun<D> run(scene);
  const auto has = [&](const char* f) { return std::find(formats.begin(), formats.end(), f) != formats.end(); };
  std::vector<std::string> written;
  if (has("csv") || has("yade")) {  // a YADE script takes the phases and bonds from the CSV files
    const auto files = write_specimen_csv(run.sim, dir);
    written.insert(written.end(), {files.spheres, files.bonds, files.phases});
  }
  if (has("yade")) written.push_back(write_yade_text(run.sim, dir));
  if (has("lammps")) written.push_back(write_lammps_data(run.sim, dir));
  std::cout << "specimen: " << run.sim.particles.size() << " spheres, " << run.sim.bonds.size() << " bonds (built in "
            << run.specimen.build_seconds << " s)\nwritten:";
  for (std::size_t k = 0; k < written.size(); ++k) std::cout << (k ? ", " : " ") << written[k];
  std::cout << "\n";
}

}  // namespace

int specimen_command(const SpecimenOptions& o) {
  try {
    const auto scene = parse_scene(o.scene_path, o.overrides);
    const std::string dir = !o.output_dir.empty()
                                ? o.output_dir
                                : "out/" + std::filesystem::path(o.scene_path).stem().string() + "-specimen";
    try {
      if (scene.engine.dimension == 2) build_and_write<2>(scene, dir, o.formats);
      else build_and_write<3>(scene, dir, o.formats);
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
