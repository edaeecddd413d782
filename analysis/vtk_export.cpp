#include "vtk_export.hpp"

#include <fstream>
#include <stdexcept>

namespace kolsky {

namespace {

template <class T>
void array(std::ofstream& o, const char* type, const char* name, int components, const std::vector<T>& v) {
  o << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << components
    << "\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < v.size(); ++k) o << v[k] << ((k + 1) % 9 == 0 ? "\n" : " ");
  o << "\n        </DataArray>\n";
}

void points(std::ofstream& o, const std::vector<double>& xyz) {
  o << "      <Points>\n";
  array(o, "Float64", "position", 3, xyz);
  o << "      </Points>\n";
}

void header(std::ofstream& o, std::size_t n_points, std::size_t n_cells) {
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
    << "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << n_points << "\" NumberOfCells=\"" << n_cells << "\">\n";
  o.precision(9);
}

void footer(std::ofstream& o) { o << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n"; }

void cells(std::ofstream& o, const std::vector<std::int64_t>& connectivity, int per_cell, int vtk_type) {
  const std::size_t n = connectivity.size() / static_cast<std::size_t>(per_cell);
  std::vector<std::int64_t> offsets(n), types(n, vtk_type);
  for (std::size_t c = 0; c < n; ++c) offsets[c] = static_cast<std::int64_t>((c + 1) * static_cast<std::size_t>(per_cell));
  o << "      <Cells>\n";
  array(o, "Int64", "connectivity", 1, connectivity);
  array(o, "Int64", "offsets", 1, offsets);
  array(o, "UInt8", "types", 1, types);
  o << "      </Cells>\n";
}

}  // namespace

std::vector<std::string> write_vtk_frame(const std::string& dir, const VtkStatic& s, const VtkFrame& f) {
  const std::size_t n = s.radius_m.size(), m = s.bond_i.size();
  if (f.position_m.size() != 3 * n || s.initial_position_m.size() != 3 * n || f.bond_failure.size() != m)
    throw std::invalid_argument("VTK export: the snapshot's arrays do not match the specimen");
  // Fragments at this frame and the damage of each sphere.
  FragmentInput in;
  in.dimension = s.dimension;
  in.position_m = f.position_m;
  in.radius_m = s.radius_m;
  in.mass_kg.assign(n, 1.0);  // ids only: the order of equal-mass fragments is by first member
  in.phase = s.phase;
  in.clump = s.clump;
  in.bond_i = s.bond_i;
  in.bond_j = s.bond_j;
  for (auto b : f.bond_failure) in.bond_intact.push_back(b == 0);
  in.rigid_clumps = s.rigid_clumps;
  std::vector<std::int64_t> fragment(n, -1);
  const auto fr = find_fragments(in);
  for (std::size_t k = 0; k < fr.size(); ++k)
    for (auto i : fr[k].members) fragment[static_cast<std::size_t>(i)] = static_cast<std::int64_t>(k);
  std::vector<double> bonds_of(n, 0.0), broken_of(n, 0.0), damage(n, 0.0), displacement(3 * n);
  for (std::size_t b = 0; b < m; ++b)
    for (auto i : {s.bond_i[b], s.bond_j[b]}) {
      bonds_of[static_cast<std::size_t>(i)] += 1.0;
      broken_of[static_cast<std::size_t>(i)] += f.bond_failure[b] != 0;
    }
  for (std::size_t i = 0; i < n; ++i) damage[i] = bonds_of[i] > 0 ? broken_of[i] / bonds_of[i] : 0.0;
  for (std::size_t k = 0; k < 3 * n; ++k) displacement[k] = f.position_m[k] - s.initial_position_m[k];

  const std::string pname = "particles_" + f.name + ".vtu", bname = "bonds_" + f.name + ".vtu";
  {
    std::ofstream o(dir + "/" + pname);
    header(o, n, n);
    points(o, f.position_m);
    std::vector<std::int64_t> conn(n);
    for (std::size_t i = 0; i < n; ++i) conn[i] = static_cast<std::int64_t>(i);
    cells(o, conn, 1, 1);  // VTK_VERTEX
    o << "      <PointData Scalars=\"radius\" Vectors=\"displacement\">\n";
    array(o, "Float64", "radius", 1, s.radius_m);
    array(o, "Int64", "phase", 1, s.phase);
    array(o, "Int64", "clump", 1, s.clump);
    array(o, "Int64", "fragment", 1, fragment);
    array(o, "Float64", "displacement", 3, displacement);
    array(o, "Float64", "velocity", 3, f.velocity_m_s);
    array(o, "Float64", "angular_velocity", 3, f.angular_velocity_rad_s);
    array(o, "Float64", "damage", 1, damage);
    o << "      </PointData>\n";
    footer(o);
    if (!o) throw std::runtime_error("cannot write " + dir + "/" + pname);
  }
  {
    std::ofstream o(dir + "/" + bname);
    header(o, n, m);
    points(o, f.position_m);
    std::vector<std::int64_t> conn(2 * m), broken(m);
    for (std::size_t b = 0; b < m; ++b) {
      conn[2 * b] = s.bond_i[b];
      conn[2 * b + 1] = s.bond_j[b];
      broken[b] = f.bond_failure[b] != 0;
    }
    cells(o, conn, 2, 3);  // VTK_LINE
    o << "      <CellData Scalars=\"state\">\n";
    array(o, "Int64", "state", 1, f.bond_failure);
    array(o, "Int64", "broken", 1, broken);
    array(o, "Int64", "interface", 1, s.bond_interface);
    o << "      </CellData>\n";
    footer(o);
    if (!o) throw std::runtime_error("cannot write " + dir + "/" + bname);
  }
  return {pname, bname};
}

void write_pvd(const std::string& path, const std::vector<std::pair<double, std::vector<std::string>>>& frames) {
  std::ofstream o(path);
  o.precision(12);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n  <Collection>\n";
  for (const auto& [t, files] : frames)
    for (std::size_t p = 0; p < files.size(); ++p)
      o << "    <DataSet timestep=\"" << t << "\" part=\"" << p << "\" file=\"" << files[p] << "\"/>\n";
  o << "  </Collection>\n</VTKFile>\n";
  if (!o) throw std::runtime_error("cannot write " + path);
}

}  // namespace kolsky
