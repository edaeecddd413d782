#include "sphere_csv.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <array>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "engine/cell_list.hpp"
#include "io/checked_number.hpp"
#include "io/csv_line.hpp"
#include "io/input_file.hpp"

namespace kolsky {

// A specimen a million times wider than its largest sphere is a unit mistake (mm for m) or a stray
// row: named with the sphere farthest from the first one. Two spheres overlapping by more than half
// the smaller radius (coincident ones included) are no specimen: the engine's watchdog stops any run
// at that overlap, and coincident centres have no normal. Refused with both spheres' numbers and lines.
template <int D>
void check_imported_spheres(const std::string& path, const ParticleStore<D>& p, const std::vector<int>& lines) {
  const std::size_t n = p.size();
  if (n == 0) return;
  double r_max = 0.0, far = 0.0;
  std::size_t farthest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    r_max = std::max(r_max, p.radius[i]);
    const double d2 = (p.position[i] - p.position[0]).squaredNorm();
    if (d2 > far) {
      far = d2;
      farthest = i;
    }
  }
  if (std::sqrt(far) > 1e6 * 2.0 * r_max) {
    std::ostringstream m;
    m << path << ":" << lines[farthest] << ": expected spheres within a million diameters of each other (" << 2e6 * r_max
      << " m), found sphere " << farthest << " at " << std::sqrt(far) << " m from the first (a unit mistake, or a stray row?)";
    throw InputError(m.str());
  }
  CellList<D> cells;
  cells.build(p.position, 2.0 * r_max);
  for (std::size_t i = 0; i < n; ++i)
    cells.for_each_near(i, [&](std::int32_t j) {
      if (static_cast<std::size_t>(j) <= i) return;
      const double d = (p.position[j] - p.position[i]).norm();
      const double overlap = p.radius[i] + p.radius[j] - d;
      const double r_min = std::min(p.radius[i], p.radius[j]);
      if (overlap > 0.5 * r_min) {
        std::ostringstream m;
        m << path << ":" << lines[j] << ": spheres " << i << " (line " << lines[i] << ") and " << j
          << (d == 0.0 ? " are coincident" : " overlap by " + std::to_string(overlap / r_min) + " of the smaller radius")
          << "; expected overlaps below half a radius (a packing, or a specimen from another code)";
        throw InputError(m.str());
      }
    });
}

template <int D>
void read_sphere_csv(const std::string& path, const InterfaceTable& table, ParticleStore<D>& out) {
  require_input_file(path, "a sphere list (CSV)");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the sphere list");
  auto fail = [&](int line, const std::string& what) {
    throw InputError(path + ":" + std::to_string(line) + ": " + what);
  };
  std::string line;
  int ln = 0;
  read_header_line(in, line, ln);
  const auto header = split_csv_line(line);
  // The six columns, and optionally the initial velocity (m/s) after them.
  std::vector<std::string> want = {"x", "y", "z", "r", "phase", "clump"};
  const std::vector<std::string> moving = {"x", "y", "z", "r", "phase", "clump", "vx", "vy", "vz"};
  const bool velocities = header == moving;
  if (velocities) want = moving;
  if (header != want) {
    std::string got;
    for (const auto& h : header) got += (got.empty() ? "" : ",") + h;
    fail(ln, "expected the header x,y,z,r,phase,clump (or x,y,z,r,phase,clump,vx,vy,vz), found \"" + got + "\"");
  }
  SphereRows rows;
  while (std::getline(in, line)) {
    ++ln;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto c = split_csv_line(line);
    if (c.size() != want.size())
      fail(ln, "expected " + std::to_string(want.size()) + " comma-separated values, found " + std::to_string(c.size()));
    if (velocities) {
      std::array<double, 3> u{};
      for (int k = 0; k < 3; ++k) {
        const auto& text = c[6 + static_cast<std::size_t>(k)];
        char* end = nullptr;
        u[k] = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(u[k]))
          fail(ln, "column " + want[6 + static_cast<std::size_t>(k)] + ": expected a finite velocity (m/s), found \"" + text + "\"");
      }
      if (D == 2 && u[2] != 0.0) fail(ln, "column vz: a 2D scene needs vz = 0, found \"" + c[8] + "\"");
      rows.velocity.push_back(u);
    }
    std::array<double, 4> v{};
    for (int k = 0; k < 4; ++k) {
      char* end = nullptr;
      v[k] = std::strtod(c[k].c_str(), &end);
      if (c[k].empty() || *end != '\0' || !std::isfinite(v[k]))
        fail(ln, "column " + want[k] + ": expected a finite number, found \"" + c[k] + "\"");
    }
    if (v[3] <= 0.0) fail(ln, "column r: expected a radius > 0, found \"" + c[3] + "\"");
    if (D == 2 && v[2] != 0.0) fail(ln, "column z: a 2D scene needs z = 0, found \"" + c[2] + "\"");
    int ph = table.phase_index(c[4]);
    if (ph < 0)
      if (const auto k = parse_integer(c[4]); k && *k >= 0 && *k < static_cast<std::int64_t>(table.phases().size()))
        ph = static_cast<int>(*k);
    if (ph < 0) fail(ln, "column phase: expected a phase name or index from [materials], found \"" + c[4] + "\"");
    std::int64_t cl = -1;
    if (!c[5].empty()) {
      const auto k = parse_integer(c[5]);
      if (!k || *k < -1 || *k > INT32_MAX)
        fail(ln, "column clump: expected an integer from -1 to " + std::to_string(INT32_MAX) + ", found \"" + c[5] + "\"");
      cl = *k;
    }
    rows.add(v, static_cast<std::uint8_t>(ph), static_cast<std::int32_t>(cl), ln);
  }
  if (rows.xyzr.empty()) fail(ln, "expected at least one sphere after the header, found none");
  take_sphere_rows(path, rows, out);
}

template <int D>
void take_sphere_rows(const std::string& path, const SphereRows& rows, ParticleStore<D>& out) {
  out.resize(rows.xyzr.size());
  for (std::size_t i = 0; i < rows.xyzr.size(); ++i) {
    for (int k = 0; k < D; ++k) out.position[i][k] = rows.xyzr[i][k];
    out.radius[i] = rows.xyzr[i][3];
    out.phase[i] = rows.phase[i];
    out.clump[i] = rows.clump[i];
    out.id[i] = static_cast<std::int32_t>(i);
    if (!rows.velocity.empty())
      for (int k = 0; k < D; ++k) out.velocity[i][k] = rows.velocity[i][k];
  }
  check_imported_spheres(path, out, rows.line);
}

template void take_sphere_rows<2>(const std::string&, const SphereRows&, ParticleStore<2>&);
template void take_sphere_rows<3>(const std::string&, const SphereRows&, ParticleStore<3>&);
template void check_imported_spheres<2>(const std::string&, const ParticleStore<2>&, const std::vector<int>&);
template void check_imported_spheres<3>(const std::string&, const ParticleStore<3>&, const std::vector<int>&);
template void read_sphere_csv<2>(const std::string&, const InterfaceTable&, ParticleStore<2>&);
template void read_sphere_csv<3>(const std::string&, const InterfaceTable&, ParticleStore<3>&);

}  // namespace kolsky
