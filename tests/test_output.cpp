// The run's HDF5 file and CSV: the documented layout, 2D runs exactly in the plane, and a run killed
// mid-way leaves its series readable.
#include <fcntl.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <catch2/catch.hpp>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>

#include "io/bounded_read.hpp"
#include "io/run_file.hpp"
#include "io/run_file_reader.hpp"
#include "io/series_recorder.hpp"
#include "run_files.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

std::vector<double> read_doubles(hid_t f, const char* name, hsize_t* cols = nullptr) {
  hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  REQUIRE(d >= 0);
  hid_t s = H5Dget_space(d);
  hsize_t dims[2] = {0, 1};
  const int rank = H5Sget_simple_extent_dims(s, dims, nullptr);
  if (cols) *cols = rank == 2 ? dims[1] : 1;
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  if (!v.empty()) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s);
  H5Dclose(d);
  return v;
}

std::string read_text_attribute(hid_t f, const char* obj, const char* name) {
  hid_t o = H5Oopen(f, obj, H5P_DEFAULT);
  hid_t a = H5Aopen(o, name, H5P_DEFAULT);
  hid_t t = H5Aget_type(a);
  std::string s(H5Tget_size(t), '\0');
  H5Aread(a, t, s.data());
  H5Tclose(t);
  H5Aclose(a);
  H5Oclose(o);
  return s.c_str();
}

}  // namespace

TEST_CASE("a 2D run writes the documented layout and stays exactly in the plane", "[output]") {
  const std::string text = test::platen_scene(2, 6.0, "[damping]\nalpha = 0.05\n", 24, 48, 100.0, 0.004);
  const auto scene = test::write_scene(text, "layout");
  const auto out = test::temp_dir("layout");
  const auto r = test::run_kolsky(scene, out);
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("peak stress f_c") && Catch::Contains(out + "/run.h5"));
  hid_t f = H5Fopen((out + "/run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  CHECK(read_text_attribute(f, "/meta", "status") == "completed");
  CHECK_FALSE(read_text_attribute(f, "/meta", "git_revision").empty());
  CHECK_FALSE(read_text_attribute(f, "/meta", "version").empty());
  CHECK_FALSE(read_text_attribute(f, "/meta", "instruction_set").empty());
  for (const char* a : {"seed", "threads", "dt"}) CHECK(H5Aexists_by_name(f, "/meta", a, H5P_DEFAULT) > 0);
  CHECK(test::number_attribute(f, "pair_list_rebuilds") >= 1.0);  // the first build counts
  // The process's peak holds at least the engine's arrays, and the log says the same as the file.
  std::smatch engine, resident;
  REQUIRE(std::regex_search(r.out, engine, std::regex(R"(engine memory ([0-9.e+-]+) MB)")));
  REQUIRE(std::regex_search(r.out, resident, std::regex(R"(peak resident memory ([0-9.e+-]+) MB \(the process)")));
  const double peak = test::number_attribute(f, "peak_resident_bytes");
  CHECK(peak > std::stod(engine[1]) * 1e6);
  CHECK(std::stod(resident[1]) * 1e6 >= peak * (1 - 1e-5));  // printed after the file closed: no lower
  std::smatch built;
  REQUIRE(std::regex_search(r.out, built, std::regex(R"(pair list built ([0-9]+) times)")));
  CHECK(std::stod(built[1]) == test::number_attribute(f, "pair_list_rebuilds"));
  // 2D: the engine's skin is 0.3 mean radii, fixed; the summary and the file give it alike.
  std::smatch skin;
  REQUIRE(std::regex_search(r.out, skin, std::regex(R"(times \(skin ([0-9.e+-]+) m:)")));
  CHECK(std::stod(skin[1]) == Approx(test::number_attribute(f, "pair_list_skin_m")).epsilon(1e-5));
  const auto time = read_doubles(f, "/series/time");
  const auto stress = read_doubles(f, "/series/stress");
  REQUIRE(time.size() > 100);
  CHECK(stress.size() == time.size());
  for (const char* s : {"/series/strain", "/series/work_walls", "/series/energy_damping",
                        "/series/broken_mortar_tensile", "/series/broken_mortar_shear", "/series/wall_top_force_y",
                        "/series/energy_balance_error"})
    CHECK(read_doubles(f, s).size() == time.size());
  hsize_t cols = 0;
  const auto pos = read_doubles(f, "/particles/position", &cols);
  REQUIRE(cols == 3);
  const auto ang = read_doubles(f, "/particles/angular_velocity", &cols);
  // 2D: every z coordinate and every x/y rotation exactly zero.
  bool spun = false;
  for (std::size_t i = 0; i < pos.size() / 3; ++i) {
    CHECK(pos[3 * i + 2] == 0.0);
    CHECK(ang[3 * i] == 0.0);
    CHECK(ang[3 * i + 1] == 0.0);
    spun = spun || ang[3 * i + 2] != 0.0;
  }
  CHECK(spun);  // rotation about z does happen
  for (const char* b : {"/bonds/particles", "/bonds/interface", "/bonds/step_broken", "/bonds/failure_mode"})
    CHECK(H5Lexists(f, b, H5P_DEFAULT) > 0);
  H5Fclose(f);
  // The CSV has a header and one line per series row.
  std::ifstream csv(out + "/series.csv");
  std::string line;
  std::getline(csv, line);
  CHECK_THAT(line, Catch::StartsWith("step,time [s],dt [s]"));
  std::size_t rows = 0;
  while (std::getline(csv, line)) rows += !line.empty() && line[0] != '#';
  CHECK(rows == time.size());
}

namespace {

// Starts `kolsky run` on a scene in a child process and returns once its run.h5 holds a few batches.
pid_t start_run_until_recorded(const std::string& scene, const std::string& out) {
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // exec, not a forked copy of this process: OpenMP's thread pool does not survive fork().
    execl(KOLSKY_BINARY, KOLSKY_BINARY, "run", scene.c_str(), "-o", out.c_str(), "-q", static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  // Until the CSV holds more than one batch of rows (SeriesRecorder::batch_rows = 200): the first
  // batch has then reached the run file too (it is flushed as its last row is sampled). Counted, not
  // timed: a slow machine or a sanitizer build takes longer, not fewer rows.
  const auto csv = out + "/series.csv";
  for (int k = 0; k < 1200; ++k) {
    usleep(50000);
    std::ifstream in(csv);
    const auto lines = std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n');
    if (lines > 1 + 220) break;
  }
  return child;
}

void check_series_increasing(hid_t f) {
  const auto time = read_doubles(f, "/series/time");
  CHECK(time.size() >= 200);  // at least one batch
  for (std::size_t k = 1; k < time.size(); ++k) CHECK(time[k] > time[k - 1]);
}

}  // namespace

TEST_CASE("a run killed mid-way leaves the series recorded so far readable", "[output]") {
  std::string text = test::platen_scene(2, 12.0, "[output]\nsample_every = 20\n", 24, 48, 0.01, 0.5);
  const auto scene = test::write_scene(text, "killed");
  const auto out = test::temp_dir("killed");
  const pid_t child = start_run_until_recorded(scene, out);
  kill(child, SIGKILL);  // without warning
  int status = 0;
  waitpid(child, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  hid_t f = H5Fopen((out + "/run.h5").c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT);
  REQUIRE(f >= 0);
  check_series_increasing(f);
  CHECK(read_text_attribute(f, "/meta", "status") == "running");  // it never claims to be complete
  H5Fclose(f);
}

TEST_CASE("a run stopped by SIGTERM (a batch system's time limit) ends as stopped and writes all it has", "[output]") {
  std::string text = test::platen_scene(2, 12.0, "[output]\nsample_every = 20\n", 24, 48, 0.01, 0.5);
  const auto scene = test::write_scene(text, "terminated");
  const auto out = test::temp_dir("terminated");
  const pid_t child = start_run_until_recorded(scene, out);
  kill(child, SIGTERM);
  int status = 0;
  waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 3);  // stopped, as for a watchdog abort: not a completed run
  hid_t f = H5Fopen((out + "/run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  check_series_increasing(f);
  const auto st = read_text_attribute(f, "/meta", "status");
  INFO(st);
  CHECK(st.rfind("aborted: interrupted by SIGTERM", 0) == 0);
  // The final state is written, as after any stop: positions of every sphere, all finite.
  const auto pos = read_doubles(f, "/particles/position");
  CHECK(pos.size() > 0);
  CHECK(std::all_of(pos.begin(), pos.end(), [](double x) { return std::isfinite(x); }));
  H5Fclose(f);
}

namespace {

std::vector<long long> read_ints(hid_t f, const char* name) {
  hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  REQUIRE(d >= 0);
  hid_t s = H5Dget_space(d);
  std::vector<long long> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  if (!v.empty()) H5Dread(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s);
  H5Dclose(d);
  return v;
}

double read_number_attribute(hid_t f, const char* obj, const char* name) {
  double v = NAN;
  hid_t o = H5Oopen(f, obj, H5P_DEFAULT);
  hid_t a = H5Aopen(o, name, H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  H5Oclose(o);
  return v;
}

}  // namespace

TEST_CASE("a platen run keeps snapshots at its peak and its end, and broken percentages in its series", "[output]") {
  const auto out = test::temp_dir("snap");
  const auto r = test::run_kolsky(std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml", out, 0,
                                  {"platen.snapshot_strains=[0.0005, 0.001]"});
  REQUIRE(r.status == 0);
  hid_t f = H5Fopen((out + "/run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const auto stress = read_doubles(f, "/series/stress");
  const auto strain = read_doubles(f, "/series/strain");
  const auto step = read_doubles(f, "/series/step");
  // The peak snapshot is the sample with the highest stress.
  const auto top = static_cast<std::size_t>(std::max_element(stress.begin(), stress.end()) - stress.begin());
  CHECK(read_number_attribute(f, "/snapshots/peak", "stress_Pa") == stress[top]);
  CHECK(read_number_attribute(f, "/snapshots/peak", "strain") == strain[top]);
  CHECK(read_number_attribute(f, "/snapshots/peak", "step") == step[top]);
  // Its cracks are those counted in the series at that row, and every one of them is still there
  // at the end with the same failure mode (a broken bond never heals).
  const auto at_peak = read_ints(f, "/snapshots/peak/bond_failure");
  const auto at_end = read_ints(f, "/snapshots/end/bond_failure");
  const auto iface = read_ints(f, "/bonds/interface");
  REQUIRE(at_peak.size() == iface.size());
  long long broken_peak = 0, broken_end = 0, itz_tensile_peak = 0, itz_bonds = 0;
  for (std::size_t b = 0; b < at_peak.size(); ++b) {
    if (at_peak[b] != 0) CHECK(at_end[b] == at_peak[b]);
    broken_peak += at_peak[b] != 0;
    broken_end += at_end[b] != 0;
    itz_bonds += iface[b] == 2;
    itz_tensile_peak += iface[b] == 2 && at_peak[b] == 1;
  }
  CHECK(broken_end > broken_peak);
  CHECK(read_doubles(f, "/series/broken_itz_tensile")[top] == itz_tensile_peak);
  CHECK(read_doubles(f, "/series/broken_percent_itz_tensile")[top] ==
        Approx(100.0 * itz_tensile_peak / itz_bonds).epsilon(1e-12));
  // The end snapshot is the final state; the initial one is before any loading (no broken bond).
  CHECK(read_doubles(f, "/snapshots/end/position") == read_doubles(f, "/particles/position"));
  for (auto b : read_ints(f, "/snapshots/initial/bond_failure")) CHECK(b == 0);
  // Snapshots at given strains (crack maps): the first sample at or past each strain.
  for (double at : {0.0005, 0.001}) {
    const std::string g = "/snapshots/strain-" + std::string(at == 0.0005 ? "0.0005" : "0.001");
    INFO(g);
    const double e = read_number_attribute(f, g.c_str(), "strain");
    const auto k = static_cast<std::size_t>(std::find(strain.begin(), strain.end(), e) - strain.begin());
    REQUIRE(k < strain.size());
    CHECK(e >= at);
    CHECK(strain[k - 1] < at);
  }
  H5Fclose(f);
}

namespace {

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

std::size_t data_rows(const std::vector<std::string>& csv) {
  std::size_t n = 0;
  for (std::size_t k = 1; k < csv.size(); ++k) n += !csv[k].empty() && csv[k][0] != '#';
  return n;
}

}  // namespace

TEST_CASE("a killed run loses at most one batch of its series, and h5clear -s makes its file plainly readable",
          "[output]") {
  std::string text = test::platen_scene(2, 12.0, "[output]\nsample_every = 20\n", 24, 48, 0.01, 0.5);
  const auto scene = test::write_scene(text, "killed-batch");
  const auto out = test::temp_dir("killed-batch");
  const pid_t child = start_run_until_recorded(scene, out);
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  // The CSV has every sampled row; the run file all but the batch not yet flushed (at most
  // SeriesRecorder::batch_rows = 200 rows, or 10 s of them).
  const auto csv = lines_of(out + "/series.csv");
  hid_t f = H5Fopen((out + "/run.h5").c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const auto rows = read_doubles(f, "/series/step").size();
  INFO("CSV rows " << data_rows(csv) << ", run file rows " << rows);
  CHECK(rows <= data_rows(csv));
  CHECK(data_rows(csv) - rows < 200);
  // What does not change is there from the start: the specimen and its initial state.
  CHECK(read_doubles(f, "/particles/radius").size() > 100);
  CHECK(read_doubles(f, "/snapshots/initial/position").size() == 3 * read_doubles(f, "/particles/radius").size());
  H5Fclose(f);
  // A plain (not SWMR) reader refuses the killed file until its consistency flags are cleared.
  REQUIRE(std::system(("h5clear -s '" + out + "/run.h5'").c_str()) == 0);
  f = H5Fopen((out + "/run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  CHECK(read_doubles(f, "/series/step").size() == rows);
  CHECK(read_text_attribute(f, "/meta", "status") == "running");
  H5Fclose(f);
}

namespace {

// Runs `kolsky run` on the quick start sampled every step (9,885 rows) into `dir` in a child
// process, with a file-size limit if `fsize_limit` > 0; returns the exit status and the log.
std::pair<int, std::string> run_quickstart_into(const std::string& dir, rlim_t fsize_limit) {
  const std::string scene = std::string(KOLSKY_SOURCE_DIR) + "/cases/quickstart.toml";
  const std::string log_path = std::filesystem::temp_directory_path() / ("kolsky-full-" + std::to_string(getpid()) + ".log");
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    if (fsize_limit > 0) {
      const rlimit limit{fsize_limit, fsize_limit};
      setrlimit(RLIMIT_FSIZE, &limit);
      signal(SIGXFSZ, SIG_IGN);  // a write beyond the limit then fails with EFBIG instead of killing
    }
    const int log = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(log, STDERR_FILENO);
    dup2(log, STDOUT_FILENO);
    execl(KOLSKY_BINARY, KOLSKY_BINARY, "run", scene.c_str(), "-o", dir.c_str(), "-q", "--threads", "1", "--set",
          "output.sample_every=1", static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  int status = 0;
  waitpid(child, &status, 0);
  std::ifstream in(log_path);
  const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), log};
}

// Both files of a run stopped by its output: every CSV line complete (as many fields as the header,
// or a comment), the run file closed properly (a plain reader opens it) with every row the CSV has
// and the final state.
void check_stopped_output(const std::string& dir) {
  const auto csv = lines_of(dir + "/series.csv");
  REQUIRE(csv.size() > 3);
  const auto fields = std::count(csv[0].begin(), csv[0].end(), ',');
  for (std::size_t k = 1; k < csv.size(); ++k)
    if (csv[k][0] != '#') CHECK(std::count(csv[k].begin(), csv[k].end(), ',') == fields);
  hid_t f = H5Fopen((dir + "/run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  CHECK_THAT(read_text_attribute(f, "/meta", "status"), Catch::StartsWith("aborted: output failed:"));
  CHECK(read_doubles(f, "/series/step").size() == data_rows(csv));
  CHECK(data_rows(csv) > 100);
  CHECK(data_rows(csv) < 9000);  // it did stop early (the whole run has 9,885 steps)
  const auto pos = read_doubles(f, "/particles/position");
  CHECK(pos.size() == 3 * read_doubles(f, "/particles/radius").size());
  CHECK(std::all_of(pos.begin(), pos.end(), [](double x) { return std::isfinite(x); }));
  H5Fclose(f);
}

}  // namespace

TEST_CASE("a full disk stops the run with exit status 1, the file and the reason named, and both files readable",
          "[output]") {
  // An 8 MB file system (tmpfs; mounting needs root, as the suite's build does): the quick start's
  // run file reserves about 6.2 MB for its end beyond the series, and the rest runs out half-way.
  const auto disk = test::temp_dir("full-disk");
  std::filesystem::create_directories(disk);
  if (mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=8m") != 0) {
    WARN("cannot mount a tmpfs here (" << std::strerror(errno) << "): the full-disk case is not run");
    return;
  }
  const auto [status, log] = run_quickstart_into(disk + "/run", 0);
  INFO(log);
  CHECK(status == 1);
  CHECK_THAT(log, Catch::Contains(disk + "/run/") && Catch::Contains("No space left on device") &&
                      Catch::Contains("what was written before is kept"));
  CHECK_THAT(lines_of(disk + "/run/series.csv").back(), Catch::StartsWith("# run aborted: output failed:"));
  check_stopped_output(disk + "/run");
  umount(disk.c_str());
}

TEST_CASE("a file-size limit (ulimit -f) stops the run before a write is cut short, both files readable",
          "[output]") {
  // The quick start sampled every step writes 3.6 MB of run file and 2.9 MB of CSV, and keeps about
  // 6 MB reserved beyond the run file's series for its end (final_output_bytes): 8 MiB lets it
  // start and stops it when the series has grown past what the limit leaves for that reserve.
  const auto dir = test::temp_dir("file-limit");
  const auto [status, log] = run_quickstart_into(dir, 8 << 20);
  INFO(log);
  CHECK(status == 1);
  CHECK_THAT(log, Catch::Contains(dir + "/run.h5") && Catch::Contains("File too large") &&
                      Catch::Contains("the file-size limit, ulimit -f, is 8192 KiB"));
  CHECK_THAT(lines_of(dir + "/series.csv").back(), Catch::StartsWith("# run aborted: output failed:"));
  check_stopped_output(dir);
}

TEST_CASE("a run whose output cannot fit from the start writes nothing and says how much it needs", "[output]") {
  const auto dir = test::temp_dir("file-limit-start");
  const auto [status, log] = run_quickstart_into(dir, 2 << 20);
  INFO(log);
  CHECK(status == 1);
  CHECK_THAT(log, Catch::Contains("the run's output needs about 6 MiB there, and nothing was written"));
  CHECK(!std::filesystem::exists(dir + "/run.h5"));
  CHECK(!std::filesystem::exists(dir + "/series.csv"));
}

TEST_CASE("rows reach the run file within the flush interval even when a batch is not full", "[output]") {
  const auto dir = test::temp_dir("flush-interval");
  std::filesystem::create_directories(dir);
  RunFile file;
  SeriesRecorder rec;
  double t = 0.0;
  rec.add({"time", "s", "a clock"}, [&] { return t; });
  file.create(dir + "/run.h5", {}, {}, "", rec.columns());
  file.start_series();
  rec.batch_rows = 1000;
  rec.flush_interval_s = 0.2;
  rec.open(&file, dir + "/series.csv");
  auto rows_in_file = [&] {
    hid_t f = H5Fopen((dir + "/run.h5").c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT);
    REQUIRE(f >= 0);
    const auto n = read_doubles(f, "/series/time").size();
    H5Fclose(f);
    return n;
  };
  for (int k = 0; k < 5; ++k, t += 1.0) rec.sample();
  CHECK(rows_in_file() == 0);  // a batch of 1,000 is not full, and 0.2 s have not passed
  usleep(250000);
  rec.sample();  // the sixth row comes after the interval: all six go out
  CHECK(rows_in_file() == 6);
  rec.close("completed");
  file.close_series();
  file.close();
}

TEST_CASE("a read that does not finish is cut off within its bound, and a damaged run file is an error, not a hang",
          "[output]") {
  // The bound itself: a child that never returns is killed when its time is up.
  const auto t0 = std::chrono::steady_clock::now();
  CHECK(run_bounded([] {
          for (;;) pause();
          return true;
        },
                    0.3) == BoundedResult::timed_out);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 10.0);
  CHECK(run_bounded([] { return true; }, 5.0) == BoundedResult::ok);
  CHECK(run_bounded([] { return false; }, 5.0) == BoundedResult::failed);
  // A run file whose metadata was overwritten (what two writers at once leave): an error naming it.
  const std::string scene = test::write_scene(test::platen_scene(2, 6.0, "", 24, 48, 100.0, 0.002), "damaged");
  const auto out = test::temp_dir("damaged-h5");
  REQUIRE(test::run_kolsky(scene, out).status == 0);
  const std::string h5 = out + "/run.h5";
  {
    std::fstream f(h5, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(512);
    const std::string garbage(8192, '\x7f');
    f.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  const auto t1 = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(RunFileReader(h5), Catch::Contains(h5) && (Catch::Contains("damaged")));
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count() < 12.0);  // the 10 s bound
}

TEST_CASE("large arrays are stored chunked and deflated, integers in the narrowest type, and read back exactly",
          "[output]") {
  const std::string dir = test::temp_dir("run-file-storage");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/tables.h5";
  // A snapshot-like state of 200,000 spheres: positions on a jittered lattice (what compresses
  // least), zero velocities, failure modes 0-2 and bond pairs up to 200,000.
  const std::size_t n = 200000;
  std::vector<double> position(3 * n), velocity(3 * n, 0.0);
  std::vector<std::int64_t> failure(3 * n), pairs(2 * n), small(10);
  for (std::size_t i = 0; i < 3 * n; ++i) {
    position[i] = 1e-3 * static_cast<double>(i % 1000) + 1e-9 * std::sin(static_cast<double>(i));
    failure[i] = static_cast<std::int64_t>((i * 7919) % 97 == 0 ? 1 + i % 2 : 0);
  }
  for (std::size_t i = 0; i < 2 * n; ++i) pairs[i] = static_cast<std::int64_t>((i * 104729) % n);
  for (std::size_t i = 0; i < small.size(); ++i) small[i] = -static_cast<std::int64_t>(i) * 1000000000000LL;
  {
    RunFile f;
    f.create_tables(path, "storage test");
    f.write_doubles("/state/position", position, 3, "m");
    f.write_doubles("/state/velocity", velocity, 3, "m/s");
    f.write_ints("/state/failure", failure);
    f.write_ints("/state/pairs", pairs, 2);
    f.write_ints("/state/small", small);
    f.close();
  }
  RunFileReader r(path);
  CHECK(r.doubles("/state/position") == position);
  CHECK(r.doubles("/state/velocity") == velocity);
  CHECK(r.ints("/state/failure") == failure);
  CHECK(r.ints("/state/pairs") == pairs);
  CHECK(r.ints("/state/small") == small);
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  auto layout = [&](const char* name, std::size_t* stored_bytes, std::size_t* element_bytes) {
    hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    hid_t plist = H5Dget_create_plist(d);
    const bool deflated = H5Pget_layout(plist) == H5D_CHUNKED && H5Pget_nfilters(plist) == 2;
    hid_t t = H5Dget_type(d);
    *element_bytes = H5Tget_size(t);
    *stored_bytes = static_cast<std::size_t>(H5Dget_storage_size(d));
    H5Tclose(t);
    H5Pclose(plist);
    H5Dclose(d);
    return deflated;
  };
  std::size_t stored = 0, element = 0;
  CHECK(layout("/state/position", &stored, &element));
  CHECK(element == 8);
  CHECK(stored < 3 * n * 8);
  CHECK(layout("/state/velocity", &stored, &element));
  CHECK(stored < 3 * n * 8 / 100);  // zeros: deflate's run lengths leave well under 1 %
  CHECK(!layout("/state/failure", &stored, &element));  // one byte each: 600 kB, under the 1 MiB for chunks
  CHECK(element == 1);
  CHECK(layout("/state/pairs", &stored, &element));
  CHECK(element == 4);  // 200,000 does not fit 16 bits
  CHECK(!layout("/state/small", &stored, &element));
  CHECK(element == 8);  // -9e12 needs 64 bits
  H5Fclose(f);
}
