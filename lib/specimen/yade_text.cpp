#include "yade_text.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "io/checked_number.hpp"
#include "io/input_file.hpp"
#include "io/text_output.hpp"
#include "sphere_csv.hpp"

namespace kolsky {

template <int D>
void read_yade_text(const std::string& path, const std::vector<std::uint8_t>& phase_of_material, std::uint8_t phase,
                    const InterfaceTable& table, ParticleStore<D>& out) {
  require_input_file(path, "a YADE sphere text (ymport.text)");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the YADE sphere text");
  auto fail = [&](int line, const std::string& what) { throw InputError(path + ":" + std::to_string(line) + ": " + what); };
  std::string format = "x_y_z_r", line;
  int ln = 0;
  SphereRows rows;
  while (std::getline(in, line)) {
    ++ln;
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string t; words >> t;) w.push_back(t);
    if (w.empty()) continue;
    if (w[0] == "#format") {
      if (w.size() < 2 || (w[1] != "x_y_z_r" && w[1] != "x_y_z_r_matId" && w[1] != "x_y_z_r_clumpId"))
        fail(ln, "expected \"#format x_y_z_r\", \"#format x_y_z_r_matId\" or \"#format x_y_z_r_clumpId\", found \"" + line + "\"");
      if (!rows.xyzr.empty()) fail(ln, "a #format line after spheres; expected it before the first sphere");
      format = w[1];
      continue;
    }
    if (w[0][0] == '#') continue;
    const std::size_t want = format == "x_y_z_r" ? 4 : 5;
    if (w.size() != want)
      fail(ln, "expected " + std::to_string(want) + " numbers (" + format + "), found " + std::to_string(w.size()) + " words");
    std::array<double, 4> v{};
    const char* names[] = {"x", "y", "z", "r"};
    for (int k = 0; k < 4; ++k) {
      char* end = nullptr;
      v[k] = std::strtod(w[k].c_str(), &end);
      if (*end != '\0' || !std::isfinite(v[k])) fail(ln, std::string(names[k]) + ": expected a finite number, found \"" + w[k] + "\"");
    }
    if (v[3] <= 0.0) fail(ln, "r: expected a radius > 0, found \"" + w[3] + "\"");
    if (D == 2 && v[2] != 0.0) fail(ln, "z: a 2D scene needs z = 0, found \"" + w[2] + "\"");
    std::uint8_t ph = phase;
    std::int32_t clump = -1;
    if (format == "x_y_z_r_matId") {
      if (phase_of_material.empty())
        fail(ln, "matId: a phase for each material id in particles.yade.materials (matId k -> materials[k]), found none given");
      const auto m = parse_integer(w[4]);
      if (!m || *m < 0 || *m >= static_cast<std::int64_t>(phase_of_material.size()))
        fail(ln, "matId: expected a material with a phase in particles.yade.materials (0 to " +
                     std::to_string(static_cast<long>(phase_of_material.size()) - 1) + "), found \"" + w[4] + "\"");
      ph = phase_of_material[static_cast<std::size_t>(*m)];
    } else if (format == "x_y_z_r_clumpId") {
      const auto c = parse_integer(w[4]);
      if (!c || *c < -1 || *c > INT32_MAX) fail(ln, "clumpId: expected an integer from -1, found \"" + w[4] + "\"");
      clump = static_cast<std::int32_t>(*c);
    }
    rows.add(v, ph, clump, ln);
  }
  if (rows.xyzr.empty()) fail(ln, "expected at least one sphere, found none");
  (void)table;
  take_sphere_rows(path, rows, out);
}

template <int D>
std::string write_yade_text(const Simulation<D>& sim, const std::string& dir) {
  const auto& P = sim.particles;
  const std::size_t n = P.size();
  std::vector<std::size_t> slot(n);
  for (std::size_t s = 0; s < n; ++s) slot[static_cast<std::size_t>(P.id[s])] = s;
  const std::string path = dir + "/spheres.yade.txt";
  TextFile f(path);
  f.line("# %zu spheres of a Kolsky specimen in specimen order (row k = particle id k), SI units; matId k = phase k of phases.csv:",
         n);
  for (std::size_t p = 0; p < sim.interfaces.phases().size(); ++p) f.line(" %zu %s", p, sim.interfaces.phases()[p].name.c_str());
  f.line("%s", "\n#format x_y_z_r_matId\n");
  for (std::size_t k = 0; k < n; ++k) {
    const auto s = slot[k];
    const auto& x = P.position[s];
    f.line("%.17g %.17g %.17g %.17g %d\n", x[0], x[1], D == 3 ? x[D - 1] : 0.0, P.radius[s], static_cast<int>(P.phase[s]));
  }
  f.close();
  return path;
}

template void read_yade_text<2>(const std::string&, const std::vector<std::uint8_t>&, std::uint8_t, const InterfaceTable&,
                                ParticleStore<2>&);
template void read_yade_text<3>(const std::string&, const std::vector<std::uint8_t>&, std::uint8_t, const InterfaceTable&,
                                ParticleStore<3>&);
template std::string write_yade_text<2>(const Simulation<2>&, const std::string&);
template std::string write_yade_text<3>(const Simulation<3>&, const std::string&);

}  // namespace kolsky
