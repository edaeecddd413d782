// ParaView export: the .vtu files of a run's snapshots hold its own numbers (positions,
// displacement from the initial snapshot, bond states, fragments) and the .pvd orders them by time;
// the XML is well formed (Python's xml.etree reads every file).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "export_command.hpp"
#include "fragment_input.hpp"
#include "io/run_file_reader.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// The numbers of the DataArray named `name`.
std::vector<double> data_array(const std::string& xml, const std::string& name) {
  const auto at = xml.find("Name=\"" + name + "\"");
  REQUIRE(at != std::string::npos);
  const auto begin = xml.find('>', at) + 1, end = xml.find("</DataArray>", begin);
  std::istringstream in(xml.substr(begin, end - begin));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

}  // namespace

TEST_CASE("kolsky export writes ParaView files that hold the run's own snapshots", "[output][paraview]") {
  const auto dir = test::temp_dir("vtk");
  const auto scene = test::write_scene(test::platen_scene(2, 6.0, "post_peak_fraction = 0.5\n", 24, 48, 100.0, 0.02), "vtk");
  REQUIRE(test::run_kolsky(scene, dir).status == 0);
  ExportOptions o;
  o.run = dir + "/run.h5";
  std::ostringstream quiet;
  auto* old = std::cout.rdbuf(quiet.rdbuf());
  const int status = export_command(o);
  std::cout.rdbuf(old);
  REQUIRE(status == 0);
  const RunFileReader f(o.run);
  const auto initial = f.doubles("/snapshots/initial/position"), end = f.doubles("/snapshots/end/position");
  const auto failure = f.ints("/snapshots/end/bond_failure");
  const std::string vtu = slurp(dir + "/paraview/particles_end.vtu");
  const auto n = initial.size() / 3;
  CHECK(vtu.find("NumberOfPoints=\"" + std::to_string(n) + "\"") != std::string::npos);
  const auto pos = data_array(vtu, "position"), disp = data_array(vtu, "displacement");
  REQUIRE(pos.size() == 3 * n);
  REQUIRE(disp.size() == 3 * n);
  for (std::size_t k = 0; k < 3 * n; ++k) {
    CHECK(pos[k] == Approx(end[k]).margin(1e-11));  // 9 significant digits written, coordinates ~1e-3 m
    CHECK(disp[k] == Approx(end[k] - initial[k]).margin(1e-11));
  }
  // Fragment ids: the same number of fragments as the fragment analysis finds.
  const auto frag = data_array(vtu, "fragment");
  const auto fr = find_fragments(read_fragment_input(o.run, "end"));
  CHECK(*std::max_element(frag.begin(), frag.end()) + 1 == Approx(static_cast<double>(fr.size())));
  // Bonds: one line per bond, its state the snapshot's.
  const std::string bonds = slurp(dir + "/paraview/bonds_end.vtu");
  const auto state = data_array(bonds, "state");
  REQUIRE(state.size() == failure.size());
  for (std::size_t b = 0; b < failure.size(); ++b) CHECK(state[b] == static_cast<double>(failure[b]));
  std::size_t broken = 0;
  for (auto s : failure) broken += s != 0;
  CHECK(broken > 0);  // the run went past its peak
  // The series in time order, and every file well formed.
  const std::string pvd = slurp(dir + "/paraview/run.pvd");
  CHECK(pvd.find("particles_initial.vtu") < pvd.find("particles_peak.vtu"));
  CHECK(pvd.find("particles_peak.vtu") < pvd.find("particles_end.vtu"));
  const std::string check = "/usr/bin/python3 -c \"import sys, xml.etree.ElementTree as E; [E.parse(p) for p in sys.argv[1:]]\" " +
                            dir + "/paraview/*.vtu " + dir + "/paraview/run.pvd";
  CHECK(std::system(check.c_str()) == 0);
}
