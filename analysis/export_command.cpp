#include "export_command.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "io/run_file_reader.hpp"
#include "io/scene_reader.hpp"
#include "vtk_export.hpp"

namespace kolsky {

int export_command(const ExportOptions& o) {
  namespace fs = std::filesystem;
  try {
    if (!fs::is_regular_file(o.run)) throw InputError(o.run + ": no such run file");
    const RunFileReader f(o.run);
    if (!f.has_dataset("/snapshots/initial/position"))
      throw InputError(o.run + ": no /snapshots/initial (written by kolsky run of this version or later)");
    VtkStatic s;
    s.dimension = static_cast<int>(std::stod(f.text("/meta", "dimension")));
    s.radius_m = f.doubles("/particles/radius");
    s.phase = f.ints("/particles/phase");
    s.clump = f.ints("/particles/clump");
    s.initial_position_m = f.doubles("/snapshots/initial/position");
    const auto ij = f.ints("/bonds/particles");
    for (std::size_t b = 0; 2 * b < ij.size(); ++b) {
      s.bond_i.push_back(ij[2 * b]);
      s.bond_j.push_back(ij[2 * b + 1]);
    }
    s.bond_interface = f.ints("/bonds/interface");
    s.rigid_clumps = f.number_if("/meta", "rigid_clumps").value_or(0.0) > 0.0;
    const std::string dir = o.output_dir.empty() ? (fs::path(o.run).parent_path() / "paraview").string() : o.output_dir;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) throw InputError("output directory " + dir + ": cannot be created");
    std::vector<std::pair<double, std::vector<std::string>>> frames;
    for (const auto& name : f.children("/snapshots")) {  // initial, peak, end and any strain-X; ordered by time below
      const std::string g = "/snapshots/" + name;
      if (!f.has_dataset(g + "/position")) continue;
      VtkFrame fr;
      fr.name = name;
      fr.time_s = f.number(g, "time");
      fr.position_m = f.doubles(g + "/position");
      fr.velocity_m_s = f.doubles(g + "/velocity");
      fr.angular_velocity_rad_s = f.doubles(g + "/angular_velocity");
      fr.bond_failure = f.ints(g + "/bond_failure");
      frames.emplace_back(fr.time_s, write_vtk_frame(dir, s, fr));
    }
    std::stable_sort(frames.begin(), frames.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    write_pvd(dir + "/run.pvd", frames);
    std::cout << "ParaView: " << dir << "/run.pvd (" << frames.size() << " snapshots; part 0 spheres with radius, phase, "
              << "clump, fragment, displacement, velocity, angular_velocity, damage; part 1 bonds with state, broken, "
              << "interface)\n";
    return 0;
  } catch (const InputError& e) {
    std::cerr << "kolsky: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace kolsky
