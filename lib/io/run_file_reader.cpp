#include "run_file_reader.hpp"

#include <algorithm>
#include <cmath>

#include "bounded_read.hpp"
#include "input_error.hpp"
#include "input_file.hpp"

namespace kolsky {

RunFileReader::RunFileReader(const std::string& path) : path_(path) {
  require_input_file(path, "a kolsky run file (HDF5)");
  require_readable_run_file(path);  // a damaged file is an error within seconds, never a hang
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // our messages, not HDF5's error stack
  // SWMR read: a run still being written (or killed while writing) is readable.
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT);
  if (file_ < 0) file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) throw InputError(path + ": cannot open as HDF5 (expected a kolsky run.h5)");
}

RunFileReader::~RunFileReader() {
  if (file_ >= 0) H5Fclose(file_);
}

bool RunFileReader::has_attribute(const std::string& object, const std::string& name) const {
  return H5Oexists_by_name(file_, object.c_str(), H5P_DEFAULT) > 0 &&
         H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

bool RunFileReader::has_dataset(const std::string& name) const {
  // Each level must exist before the next is asked about.
  for (std::size_t p = name.find('/', 1);; p = name.find('/', p + 1)) {
    if (H5Lexists(file_, name.substr(0, p).c_str(), H5P_DEFAULT) <= 0) return false;
    if (p == std::string::npos) return true;
  }
}

std::optional<double> RunFileReader::number_if(const std::string& object, const std::string& name) const {
  if (!has_attribute(object, name)) return std::nullopt;
  hid_t a = H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  double v = NAN;
  const herr_t ok = H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  if (ok < 0) throw InputError(path_ + ": attribute " + object + " " + name + " is not a number");
  return v;
}

double RunFileReader::number(const std::string& object, const std::string& name) const {
  const auto v = number_if(object, name);
  if (!v) throw InputError(path_ + ": attribute " + object + " " + name + " is missing");
  return *v;
}

std::string RunFileReader::text_or(const std::string& object, const std::string& name, const std::string& fallback) const {
  if (!has_attribute(object, name)) return fallback;
  hid_t a = H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  hid_t t = H5Aget_type(a);
  std::string s;
  if (H5Tget_class(t) == H5T_STRING && !H5Tis_variable_str(t)) {
    s.assign(H5Tget_size(t), '\0');
    H5Aread(a, t, s.data());
    s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
  } else {
    H5Tclose(t);
    H5Aclose(a);
    throw InputError(path_ + ": attribute " + object + " " + name + " is not a fixed-length string");
  }
  H5Tclose(t);
  H5Aclose(a);
  return s;
}

std::string RunFileReader::text(const std::string& object, const std::string& name) const {
  if (!has_attribute(object, name)) throw InputError(path_ + ": attribute " + object + " " + name + " is missing");
  return text_or(object, name, "");
}

std::vector<double> RunFileReader::doubles(const std::string& dataset, std::size_t* cols) const {
  if (!has_dataset(dataset)) throw InputError(path_ + ": no dataset " + dataset);
  hid_t d = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
  hid_t s = H5Dget_space(d);
  hsize_t dims[2] = {0, 1};
  const int rank = H5Sget_simple_extent_dims(s, dims, nullptr);
  if (cols) *cols = rank == 2 ? dims[1] : 1;
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  const herr_t ok = v.empty() ? 0 : H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s);
  H5Dclose(d);
  if (ok < 0) throw InputError(path_ + ": dataset " + dataset + " is not numeric");
  return v;
}

std::vector<std::int64_t> RunFileReader::ints(const std::string& dataset) const {
  if (!has_dataset(dataset)) throw InputError(path_ + ": no dataset " + dataset);
  hid_t d = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
  hid_t s = H5Dget_space(d);
  std::vector<std::int64_t> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  const herr_t ok = v.empty() ? 0 : H5Dread(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s);
  H5Dclose(d);
  if (ok < 0) throw InputError(path_ + ": dataset " + dataset + " is not integer");
  return v;
}

std::vector<std::string> RunFileReader::strings(const std::string& dataset) const {
  if (!has_dataset(dataset)) throw InputError(path_ + ": no dataset " + dataset);
  hid_t d = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
  hid_t s = H5Dget_space(d);
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(s));
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  std::vector<char*> ptrs(n, nullptr);
  const herr_t ok = n ? H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) : 0;
  std::vector<std::string> out;
  for (auto* p : ptrs) out.emplace_back(p ? p : "");
  if (n && ok >= 0) H5Dvlen_reclaim(type, s, H5P_DEFAULT, ptrs.data());
  H5Tclose(type);
  H5Sclose(s);
  H5Dclose(d);
  if (ok < 0) throw InputError(path_ + ": dataset " + dataset + " is not text");
  return out;
}



std::vector<std::string> RunFileReader::children(const std::string& group) const {
  std::vector<std::string> names;
  if (!has_dataset(group)) return names;  // has_dataset checks that the link exists
  hid_t g = H5Gopen2(file_, group.c_str(), H5P_DEFAULT);
  if (g < 0) return names;
  H5Literate(
      g, H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
        static_cast<std::vector<std::string>*>(out)->emplace_back(name);
        return 0;
      },
      &names);
  H5Gclose(g);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace kolsky
