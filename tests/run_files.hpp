#pragma once
// Runs in child processes, and two runs' output directories compared byte for byte: every dataset
// of run.h5 (the wall-clock timings of /pipeline aside) and series.csv. For the tests that claim
// bit-identical runs (checkpoints, thread and rank counts).
#include <fcntl.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace kolsky::test {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// `argv` (a path, or a program on PATH) in a child process (exec: OpenMP's threads do not survive a
// fork), its stdout and stderr appended to `log`; returns the child's pid.
inline pid_t spawn_logged(std::vector<std::string> argv, const std::string& log) {
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    execvp(args[0], args.data());
    std::_Exit(127);
  }
  return child;
}

// The child's exit status, or 128 + the signal that ended it.
inline int wait_status(pid_t child) {
  int status = 0;
  waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

inline int visit_dataset(hid_t, const char* name, const H5O_info_t* info, void* data) {
  if (info->type == H5O_TYPE_DATASET) static_cast<std::vector<std::string>*>(data)->push_back(std::string("/") + name);
  return 0;
}

inline std::vector<unsigned char> raw(hid_t f, const std::string& name) {
  const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  REQUIRE(d >= 0);
  const hid_t type = H5Dget_type(d), space = H5Dget_space(d);
  const hid_t native = H5Tget_native_type(type, H5T_DIR_ASCEND);
  std::vector<unsigned char> bytes(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)) * H5Tget_size(native));
  if (H5Tget_class(type) != H5T_STRING && !H5Tis_variable_str(type) && !bytes.empty())
    H5Dread(d, native, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
  H5Tclose(native);
  H5Sclose(space);
  H5Tclose(type);
  H5Dclose(d);
  return bytes;
}

// A number attribute of /meta (NaN when the file has none).
inline double number_attribute(hid_t f, const char* name) {
  double value = std::nan("");
  if (H5Aexists_by_name(f, "/meta", name, H5P_DEFAULT) <= 0) return value;
  const hid_t a = H5Aopen_by_name(f, "/meta", name, H5P_DEFAULT, H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(a);
  return value;
}

// Every dataset of A's run file (the wall-clock timings of /pipeline aside) equal byte for byte to
// B's, its steps and pair-list rebuilds the same, and the two CSVs equal; returns how many datasets
// were compared.
inline std::size_t require_identical_runs(const std::string& a, const std::string& b) {
  const hid_t fa = H5Fopen((a + "/run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t fb = H5Fopen((b + "/run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(fa >= 0);
  REQUIRE(fb >= 0);
  std::vector<std::string> names;
  H5Ovisit2(fa, H5_INDEX_NAME, H5_ITER_INC, visit_dataset, &names, H5O_INFO_BASIC);
  std::size_t compared = 0;
  for (const auto& n : names) {
    if (n.rfind("/pipeline/", 0) == 0) continue;
    INFO("dataset " << n);
    REQUIRE(H5Lexists(fb, n.c_str(), H5P_DEFAULT) > 0);
    CHECK(raw(fa, n) == raw(fb, n));
    ++compared;
  }
  // The same steps and the same rebuilds of the pair list: a resumed run that rebuilt at other
  // steps (its reference positions wrong) may keep its forces and still differ in its cost.
  for (const char* attribute : {"steps", "pair_list_rebuilds"}) {
    INFO("/meta " << attribute);
    CHECK(number_attribute(fa, attribute) == number_attribute(fb, attribute));
  }
  H5Fclose(fa);
  H5Fclose(fb);
  CHECK(slurp(a + "/series.csv") == slurp(b + "/series.csv"));
  return compared;
}

}  // namespace kolsky::test
