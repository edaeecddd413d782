// The bad-input corpus: one mistake per case, in a scene, a --set, a sphere list or an image, each
// given to `kolsky run` (in-process). Every one must give exit status 2, a message that names where
// the mistake is (file and line, or the --set, or the file) and what was expected, and write nothing;
// none may crash or hang. A case's fragments are what its message must contain.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>

#include "support.hpp"

using namespace kolsky;

namespace {

// The test suite's 6 mm 2D mortar plate under a platen.
std::string base() { return test::platen_scene(2, 6.0, ""); }

// `text` with the first occurrence of `from` replaced by `to` (which must be there).
std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

std::string write_file(const std::string& stem, const std::string& ext, const std::string& content) {
  const auto dir = std::filesystem::temp_directory_path() / "kolsky-tests";
  std::filesystem::create_directories(dir);
  static int counter = 0;
  const auto path = dir / (stem + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ext);
  std::ofstream(path, std::ios::binary) << content;
  return path.string();
}

// A scene that reads its spheres from `csv` (a path).
std::string csv_path_scene(const std::string& csv) {
  std::string t = base();
  t = with(t, "source = \"generate\"", "source = \"csv\"");
  t = with(t, "[particles.generate]\nsize = [\"6.000000 mm\", \"6.000000 mm\"]\nr_min = \"0.125 mm\"\nr_max = \"0.25 mm\"\nphase = \"mortar\"\n",
           "[particles.csv]\nfile = \"" + csv + "\"\n");
  return t;
}

// A scene that reads its spheres from a CSV with these rows (after the header).
std::string csv_scene(const std::string& rows) {
  return csv_path_scene(write_file("spheres", ".csv", "x,y,z,r,phase,clump\n" + rows));
}

// The plate between the bars of a 50 mm SHPB, stopped after 10 us of DEM time.
std::string shpb_scene() {
  return with(with(base(), "[platen]\nstrain_rate = 10.000000\n",
                   "[shpb]\nbar_diameter = \"50 mm\"\n[shpb.striker]\nlength = 0.3\nvelocity = 10\n"),
              "[stop]\nstrain = 0.000500\n", "[stop]\ntime = 1e-5\n");
}

// A 2D scene whose mesostructure is the image at `image_path`.
std::string image_scene(const std::string& image_path) {
  std::string t = "dimension = 2\nseed = 1\n[concrete]\naggregate_factor = 2\n[particles]\nsource = \"generate\"\n"
                  "coordination = 4.6\n[particles.generate]\nr_min = \"0.3 mm\"\nr_max = \"0.6 mm\"\nphase = \"mortar\"\n"
                  "[mesostructure.image]\nfile = \"" + image_path + "\"\npixel_size = \"0.5 mm\"\n"
                  "[platen]\nstrain_rate = 10\n[stop]\nstrain = 1e-4\n";
  return t;
}

struct Case {
  std::string name;
  std::function<std::string()> scene;  // the scene text (written to a file), or a path (see path_given)
  std::vector<std::string> overrides;
  std::vector<std::string> fragments;  // the message must contain each
  bool path_given = false;             // scene() returns a path to give as the scene
};

}  // namespace

TEST_CASE("every case of the bad-input corpus gives exit status 2, a located message and no output", "[input]") {
  const std::string plate = "[\"6.000000 mm\", \"6.000000 mm\"]";
  const std::vector<Case> cases = {
      // The scene file itself.
      {"scene is a directory", [] { return std::filesystem::temp_directory_path().string(); }, {},
       {"expected a scene file (TOML), found a directory"}, true},
      {"scene does not exist", [] { return std::string("/nonexistent/scene.toml"); }, {}, {"found no such file"}, true},
      {"dimension 4", [] { return with(base(), "dimension = 2", "dimension = 4"); }, {}, {":1:", "'dimension'", "2 to 3"}},
      {"negative seed", [] { return with(base(), "seed = 3", "seed = -1"); }, {}, {":2:", "'seed'", "found -1"}},
      {"zero density", [] { return with(base(), "density = 2400", "density = 0"); }, {}, {"'materials.mortar.density'", "found 0"}},
      {"no materials", [] { return with(base(), "[materials.mortar]\ndensity = 2400\n", ""); }, {}, {"'materials'", "missing"}},
      {"friction angle 90", [] { return with(base(), "mu_c = 18", "mu_c = 90"); }, {}, {"'interfaces.mortar.mu_c'", "89.9", "found 90"}},
      {"stiffness ratio 20", [] { return with(base(), "nu_c = 0.2", "nu_c = 20"); }, {}, {"'interfaces.mortar.nu_c'", "found 20"}},
      {"negative cohesion", [] { return with(base(), "C = \"48.000000 MPa\"", "C = \"-1 MPa\""); }, {}, {"'interfaces.mortar.C'", "-1 MPa"}},
      {"strength without unit as text", [] { return with(base(), "T = \"24.000000 MPa\"", "T = \"strong\""); }, {},
       {"'interfaces.mortar.T'", "a pressure", "\"strong\""}},
      {"three phases in a pair", [] { return with(base(), "phases = [\"mortar\", \"mortar\"]", "phases = [\"mortar\", \"mortar\", \"mortar\"]"); }, {},
       {"'interfaces.mortar.phases'", "an array of 2 strings", "an array of 3"}},
      {"a pair of phases twice", [] { return with(base(), "[particles]", "[interfaces.again]\nphases = [\"mortar\", \"mortar\"]\nE_c = 1e9\nnu_c = 0.2\nmu_c = 18\nC = 1e6\nT = 1e6\n[particles]"); }, {},
       {"'interfaces.again.phases'", "'mortar' already"}},
      {"a pair of phases with no interface", [] { return with(base(), "[interfaces.mortar]", "[materials.steel]\ndensity = 7850\n[interfaces.mortar]"); }, {},
       {"key 'interfaces'", "none for [\"mortar\", \"steel\"]"}},
      {"concrete beside materials", [] { return with(base(), "[particles]", "[concrete]\naggregate_factor = 2\n[particles]"); }, {},
       {"'concrete'", "either [concrete] or [materials]"}},
      {"aggregate factor 0", [] { return "dimension = 2\n[concrete]\naggregate_factor = 0\n" + base().substr(base().find("[particles]")); }, {},
       {"'concrete.aggregate_factor'", "found 0"}},
      {"soft aggregates", [] { return "dimension = 2\n[concrete]\naggregate_factor = 2\naggregates = \"soft\"\n" + base().substr(base().find("[particles]")); }, {},
       {"'concrete.aggregates'", "\"breakable\", \"rigid\"", "\"soft\""}},
      // Particles.
      {"particle source misspelt", [] { return with(base(), "source = \"generate\"", "source = \"generat\""); }, {},
       {"'particles.source'", "did you mean \"generate\""}},
      {"coordination 30", [] { return with(base(), "coordination = 4.6", "coordination = 30"); }, {}, {"'particles.coordination'", "found 30"}},
      {"bond range 3", [] { return with(base(), "coordination = 4.6", "bond_range = 3"); }, {}, {"'particles.bond_range'", "found 3"}},
      {"size of one length in 2D", [plate] { return with(base(), "size = " + plate, "size = [\"6 mm\"]"); }, {},
       {"'particles.generate.size'", "an array of 2 values", "an array of 1"}},
      {"negative radius", [] { return with(base(), "r_min = \"0.125 mm\"", "r_min = \"-0.1 mm\""); }, {}, {"'particles.generate.r_min'", "-0.1 mm"}},
      {"r_max below r_min", [] { return with(base(), "r_max = \"0.25 mm\"", "r_max = \"0.1 mm\""); }, {}, {"'particles.generate.r_max'", "r_max >= r_min"}},
      {"box narrower than 4 r_max", [plate] { return with(base(), "size = " + plate, "size = [\"0.8 mm\", \"6 mm\"]"); }, {},
       {"'particles.generate.size'", "4 r_max"}},
      {"packing fraction 0.9 in 2D", [] { return with(base(), "phase = \"mortar\"", "phase = \"mortar\"\npacking_fraction = 0.9"); }, {},
       {"'particles.generate.packing_fraction'", "0.86", "found 0.9"}},
      {"a cylinder in 2D", [] { return with(base(), "phase = \"mortar\"", "phase = \"mortar\"\nshape = \"cylinder\""); }, {},
       {"'particles.generate.shape'", "\"box\", \"disc\"", "\"cylinder\""}},
      {"flats on a box", [] { return with(base(), "phase = \"mortar\"", "phase = \"mortar\"\nflats = 20"); }, {},
       {"'particles.generate.flats'", "only on a disc"}},
      {"an undefined phase", [] { return with(base(), "phase = \"mortar\"", "phase = \"steel\""); }, {},
       {"'particles.generate.phase'", "\"steel\""}},
      {"negative depth", [] { return with(base(), "coordination = 4.6", "coordination = 4.6\ndepth = \"-1 mm\""); }, {}, {"'particles.depth'", "-1 mm"}},
      {"a box of a kilometre", [plate] { return with(base(), "size = " + plate, "size = [\"1 km\", \"1 km\"]"); }, {},
       {"'particles.generate.size[0]'", "a length", "found \"1 km\""}},
      {"a box beyond the particle budget", [plate] { return with(base(), "size = " + plate, "size = [\"1e6 m\", \"1e6 m\"]"); }, {},
       {"'particles.generate.size'", "particle budget", "spheres ("}},
      {"a budget below the specimen", [] { return with(base(), "coordination = 4.6", "coordination = 4.6\nmax_count = 100"); }, {},
       {"'particles.generate.size'", "budget of 100 spheres", "particles.max_count"}},
      // Sphere lists.
      {"sphere list is a directory", [] { return csv_path_scene(std::filesystem::temp_directory_path().string()); }, {},
       {"a sphere list (CSV), found a directory"}},
      {"sphere list without spheres", [] { return csv_scene(""); }, {}, {".csv:", "at least one sphere"}},
      {"sphere list with another header", [] { return csv_path_scene(write_file("spheres", ".csv", "x,y,r\n0,0,1e-3\n")); }, {},
       {".csv:1:", "expected the header x,y,z,r,phase,clump", "\"x,y,r\""}},
      {"clump id beyond int64", [] { return csv_scene("0,0,0,1e-3,mortar,99999999999999999999\n"); }, {},
       {".csv:2:", "column clump", "99999999999999999999"}},
      {"clump id 2^32", [] { return csv_scene("0,0,0,1e-3,mortar,4294967296\n"); }, {}, {".csv:2:", "column clump", "4294967296"}},
      {"clump id 2^31", [] { return csv_scene("0,0,0,1e-3,mortar,2147483648\n"); }, {}, {".csv:2:", "column clump", "2147483648"}},
      {"clump id -2", [] { return csv_scene("0,0,0,1e-3,mortar,-2\n"); }, {}, {".csv:2:", "column clump", "\"-2\""}},
      {"phase index beyond the table", [] { return csv_scene("0,0,0,1e-3,7,\n"); }, {}, {".csv:2:", "column phase", "\"7\""}},
      {"a sphere a kilometre from the others (mm written as m)",
       [] { return csv_scene("0,0,0,1e-3,mortar,\n0.002,0,0,1e-3,mortar,\n5000,0,0,1e-3,mortar,\n"); }, {},
       {".csv:4:", "within a million diameters", "sphere 2 at 5000 m"}},
      {"coincident spheres", [] { return csv_scene("0,0,0,1e-3,mortar,\n0.01,0,0,1e-3,mortar,\n0,0,0,1e-3,mortar,\n"); }, {},
       {".csv:4:", "spheres 0 (line 2) and 2 are coincident"}},
      {"a sphere over its neighbours", [] { return csv_scene("0,0,0,1e-3,mortar,\n2e-3,0,0,1e-3,mortar,\n1e-3,0,0,1e-3,mortar,\n"); }, {},
       {".csv:", "overlap by", "of the smaller radius"}},
      {"z in a 2D sphere list", [] { return csv_scene("0,0,1e-3,1e-3,mortar,\n"); }, {}, {".csv:2:", "column z"}},
      {"a radius that is not a number", [] { return csv_scene("0,0,0,big,mortar,\n"); }, {}, {".csv:2:", "column r", "\"big\""}},
      {"five columns", [] { return csv_scene("0,0,0,1e-3,mortar\n"); }, {}, {".csv:2:", "6 comma-separated values", "found 5"}},
      // Images.
      {"image is a directory", [] { return image_scene(std::filesystem::temp_directory_path().string()); }, {},
       {"a labelled image or voxel volume, found a directory"}},
      {"image of 2^32 x 2^32 pixels", [] { return image_scene(write_file("huge", ".pgm", "P5\n4294967296 4294967296\n255\n")); }, {},
       {".pgm:", "at most 16777216 per side"}},
      {"image width beyond int64", [] { return image_scene(write_file("wide", ".pgm", "P5\n99999999999999999999 2\n255\n")); }, {},
       {".pgm:", "width (an integer)"}},
      {"NRRD volume beyond 4 Gi voxels", [] { return image_scene(write_file("vol", ".nrrd", "NRRD0004\ntype: uint8\ndimension: 2\nsizes: 100000 100000\nencoding: raw\n\n")); }, {},
       {".nrrd:", "4 Gi"}},
      {"a truncated PGM", [] { return image_scene(write_file("short", ".pgm", "P5\n4 4\n255\nabc")); }, {}, {".pgm:", "truncated"}},
      // A few bytes that claim gigabytes of pixels: refused before anything is allocated.
      {"a PGM header of 4 Gi pixels in 20 bytes", [] { return image_scene(write_file("claim", ".pgm", "P5\n16777216 255\n255\n")); }, {},
       {".pgm:", "truncated: expected 4278190080 bytes"}},
      {"an ASCII PGM claiming more values than its text holds",
       [] { return image_scene(write_file("claim", ".pgm", "P2\n4000 4000\n255\n1 2 3\n")); }, {},
       {".pgm:", "16000000 pixel values", "room for at most"}},
      {"a PNG header of 100000 x 100000 pixels in 70 bytes",
       [] {
         const char png[] =
             "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x01\x86\xa0\x00\x01\x86\xa0\x08\x00"
             "\x00\x00\x00\x8d\x39\x54\x14\x00\x00\x00\x0b\x49\x44\x41\x54\x78\x9c\x63\x60\x80\x01\x00\x00\x0a\x00\x01\x7f"
             "\x80\x74\x5e\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82";
         return image_scene(write_file("claim", ".png", std::string(png, sizeof png - 1)));
       },
       {}, {".png:", "a 100000 x 100000 image needs at least"}},
      // Walls, engine settings.
      {"a wall with a zero normal", [] { return base() + "[walls.floor]\npoint = [0, 0]\nnormal = [0, 0]\nE_c = 1e9\n"; }, {},
       {"'walls.floor.normal'", "non-zero"}},
      {"a wall without stiffness", [] { return base() + "[walls.floor]\npoint = [0, 0]\nnormal = [0, 1]\n"; }, {}, {"'walls.floor.E_c'", "missing"}},
      {"gravity of three components in 2D", [] { return "gravity = [0, -9.81, 0]\n" + base(); }, {}, {"'gravity'", "an array of 2 values"}},
      {"damping of 1", [] { return base() + "[damping]\nalpha = 1\n"; }, {}, {"'damping.alpha'", "0.99", "found 1"}},
      {"a fixed step and a safety factor", [] { return base() + "[time_step]\nfixed = 1e-9\nsafety_factor = 0.3\n"; }, {},
       {"'time_step.safety_factor'", "either time_step.fixed or time_step.safety_factor"}},
      {"a negative fixed step", [] { return base() + "[time_step]\nfixed = -1e-9\n"; }, {}, {"'time_step.fixed'", "found -1e-09"}},
      {"an unknown time-step rule", [] { return base() + "[time_step]\nrule = \"fast\"\n"; }, {}, {"'time_step.rule'", "\"stable\", \"paper\""}},
      {"a zero skin", [] { return base() + "[neighbours]\nskin = 0\n"; }, {}, {"'neighbours.skin'", "found 0"}},
      {"a skin neither a length nor auto", [] { return base() + "[neighbours]\nskin = \"fast\"\n"; }, {},
       {"'neighbours.skin'", "a length", "or \"auto\"", "found \"fast\""}},
      {"mass scaling below 1", [] { return base() + "[mass_scaling]\nfactor = 0.5\n"; }, {}, {"'mass_scaling.factor'", "found 0.5"}},
      {"mass scaling without its stress", [] { return base() + "[mass_scaling]\nfactor = 100\n"; }, {}, {"'mass_scaling.reference_stress'", "found none"}},
      {"mass scaling with a bar", [] { return shpb_scene(); }, {"mass_scaling.factor=10"},
       {"--set mass_scaling.factor", "judges the inertial number", "[shpb]"}},
      {"no stop condition", [] { return with(base(), "[stop]\nstrain = 0.000500\n", ""); }, {}, {"'stop'", "stop condition"}},
      {"zero steps", [] { return with(base(), "[stop]\n", "[stop]\nsteps = 0\n"); }, {}, {"'stop.steps'", "found 0"}},
      {"a strain of 2", [] { return with(base(), "strain = 0.000500", "strain = 2"); }, {}, {"'stop.strain'", "found 2"}},
      {"post-peak fraction alone", [] { return with(base(), "strain = 0.000500", "post_peak_fraction = 0.5"); }, {},
       {"'stop'", "stop.post_peak_fraction alone"}},
      {"five samples", [] { return base() + "[output]\nsamples = 5\n"; }, {}, {"'output.samples'", "found 5"}},
      // The platen.
      {"a zero strain rate", [] { return with(base(), "strain_rate = 10.000000", "strain_rate = 0"); }, {}, {"'platen.strain_rate'", "found 0"}},
      {"platen friction of 95 degrees", [] { return with(base(), "strain_rate = 10.000000", "strain_rate = 10\nmu_c = 95"); }, {},
       {"'platen.mu_c'", "found 95"}},
      {"an unknown platen test", [] { return with(base(), "strain_rate = 10.000000", "strain_rate = 10\ntest = \"bending\""); }, {},
       {"'platen.test'", "\"compression\", \"brazilian\""}},
      {"a Brazilian test on a box", [] { return with(base(), "strain_rate = 10.000000", "strain_rate = 10\ntest = \"brazilian\""); }, {},
       {"'platen.test'", "a disc"}},
      {"platen axis z in 2D", [] { return with(base(), "strain_rate = 10.000000", "strain_rate = 10\naxis = \"z\""); }, {},
       {"'platen.axis'", "\"x\", \"y\"", "\"z\""}},
      {"unsorted snapshot strains", [] { return with(base(), "strain_rate = 10.000000", "strain_rate = 10\nsnapshot_strains = [0.002, 0.001]"); }, {},
       {"'platen.snapshot_strains'", "ascending"}},
      {"the paper's step with no prescribed rate", [] { return shpb_scene() + "[time_step]\nrule = \"paper\"\n"; }, {},
       {"'time_step.rule'", "prescribed strain rate", "[shpb]"}},
      // The bar.
      {"a bar without a diameter", [] { return with(base(), "[platen]\nstrain_rate = 10.000000\n", "[shpb]\n[shpb.striker]\nlength = 0.3\nvelocity = 10\n"); }, {},
       {"'shpb.bar_diameter'", "missing"}},
      {"a striker at -5 m/s", [] { return with(base(), "[platen]\nstrain_rate = 10.000000\n", "[shpb]\nbar_diameter = \"50 mm\"\n[shpb.striker]\nlength = 0.3\nvelocity = -5\n"); }, {},
       {"'shpb.striker.velocity'", "found -5"}},
      {"a gauge beyond its bar", [] { return with(base(), "[platen]\nstrain_rate = 10.000000\n", "[shpb]\nbar_diameter = \"50 mm\"\nincident_gauge = \"3 m\"\n[shpb.striker]\nlength = 0.3\nvelocity = 10\n"); }, {},
       {"'shpb.incident_gauge'", "\"3 m\""}},
      {"a pulse shaper wider than the bar", [] { return with(base(), "[platen]\nstrain_rate = 10.000000\n", "[shpb]\nbar_diameter = \"50 mm\"\n[shpb.striker]\nlength = 0.3\nvelocity = 10\n[shpb.pulse_shaper]\ndiameter = \"60 mm\"\nthickness = \"1 mm\"\n"); }, {},
       {"'shpb.pulse_shaper.diameter'", "at most the bar diameter"}},
      {"a platen and a bar", [] { return base() + "[shpb]\nbar_diameter = \"50 mm\"\n[shpb.striker]\nlength = 0.3\nvelocity = 10\n"; }, {},
       {"one loading section", "[platen] and [shpb]"}},
      // Overrides.
      {"--set of a misspelt key", [] { return base(); }, {"platen.strain_rat=5"}, {"--set platen.strain_rat", "did you mean 'platen.strain_rate'"}},
      {"--set of an impossible value", [] { return base(); }, {"platen.strain_rate=-5"}, {"--set platen.strain_rate", "found -5"}},
      {"--set without a value", [] { return base(); }, {"platen.strain_rate"}, {"--set platen.strain_rate", "KEY=VALUE"}},
      {"--set with a line break", [] { return base(); }, {"platen.strain_rate=10\n[evil]\nx=1"}, {"--set platen.strain_rate", "line break"}},
      {"--set of a table that needs more keys", [] { return base(); }, {"walls.side.E_c=1e9"},
       {"in the table made by --set walls.side.E_c", "'walls.side.point'", "missing"}},
      {"--set into a value", [] { return base(); }, {"dimension.x=1"}, {"--set dimension.x", "'dimension' is a value"}},
  };
  CHECK(cases.size() >= 60);
  for (const auto& c : cases) {
    INFO(c.name);
    const std::string scene = c.path_given ? c.scene() : test::write_scene(c.scene(), "bad");
    const auto out = test::temp_dir("bad-input");
    const auto r = test::run_kolsky(scene, out, 1, c.overrides);
    INFO(r.err);
    CHECK(r.status == 2);
    for (const auto& f : c.fragments) CHECK_THAT(r.err, Catch::Contains(f));
    // Located: a file and a line, a --set, or the file that is wrong; never the line 0 of a file.
    CHECK_FALSE(std::regex_search(r.err, std::regex(":0: ")));
    CHECK(r.out.empty());
    CHECK_FALSE(std::filesystem::exists(out));
  }
}
