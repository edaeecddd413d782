// `kolsky report`: on three small platen runs it writes the DIF table, each run's fragments
// and the figures (PNG and SVG) drawn with matplotlib; the table's numbers are the runs' own.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "report_command.hpp"
#include "io/run_file_reader.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

// Width and height of a PNG from its IHDR chunk (0, 0 if the file is not a PNG).
std::pair<unsigned, unsigned> png_size(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  unsigned char h[24] = {};
  f.read(reinterpret_cast<char*>(h), 24);
  const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!f || !std::equal(sig, sig + 8, h)) return {0, 0};
  auto be = [&](int o) { return (unsigned(h[o]) << 24) | (unsigned(h[o + 1]) << 16) | (unsigned(h[o + 2]) << 8) | h[o + 3]; };
  return {be(16), be(20)};
}

}  // namespace

TEST_CASE("kolsky report writes the DIF table, fragments and figures of a set of runs", "[report]") {
  const auto dir = test::temp_dir("report");
  const auto scene = test::run_plate_at_three_rates(dir + "/runs", "report");
  ReportOptions o;
  o.inputs = {dir + "/runs"};
  o.output_dir = dir + "/report";
  std::ostringstream out;
  auto* old = std::cout.rdbuf(out.rdbuf());
  const int status = report_command(o);
  std::cout.rdbuf(old);
  INFO(out.str());
  REQUIRE(status == 0);
  // The table: DIF of the 1000 1/s run = its f_c over the 1 1/s run's.
  const RunFileReader slow(dir + "/runs/rate-1/run.h5"), fast(dir + "/runs/rate-1000/run.h5"),
      dif(o.output_dir + "/dif.h5");
  const auto d = dif.doubles("/dif/dif");
  REQUIRE(d.size() == 3);
  CHECK(d[2] == fast.number("/meta", "peak_stress_Pa") / slow.number("/meta", "peak_stress_Pa"));
  // The figures: real PNGs of a readable size, and SVG beside each.
  std::vector<std::string> figures = {"stress_strain", "dif"};
  const std::string stem = std::filesystem::path(scene).stem().string();
  int k = 0;
  for (const char* rate : {"1", "100", "1000"}) {  // runs are numbered in path order, which is rate order here
    const std::string name = std::to_string(k++) + "-" + stem + "-platen-" + rate;
    for (const char* kind : {"broken_", "cracks_end_", "fragments_"}) figures.push_back(kind + name);
    CHECK(std::filesystem::exists(o.output_dir + "/fragments-" + name + ".h5"));
  }
  for (const auto& fig : figures) {
    INFO(fig);
    const auto [w, h] = png_size(o.output_dir + "/" + fig + ".png");
    CHECK(w > 400);
    CHECK(h > 300);
    CHECK(std::filesystem::file_size(o.output_dir + "/" + fig + ".svg") > 1000);
  }
}
