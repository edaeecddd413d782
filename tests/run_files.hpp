#pragma once
// Two runs' output directories compared byte for byte: every dataset of run.h5 (the wall-clock
// timings of /pipeline aside) and series.csv. For the tests that claim bit-identical runs
// (checkpoints, thread and rank counts).
#include <hdf5.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <string>
#include <vector>

namespace kolsky::test {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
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

// Every dataset of A's run file (the wall-clock timings of /pipeline aside) equal byte for byte to
// B's, and the two CSVs equal; returns how many datasets were compared.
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
  H5Fclose(fa);
  H5Fclose(fb);
  CHECK(slurp(a + "/series.csv") == slurp(b + "/series.csv"));
  return compared;
}

}  // namespace kolsky::test
