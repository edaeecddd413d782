#include "run_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <stdexcept>

#include "disk_space.hpp"
#include "output_error.hpp"

namespace kolsky {

void RunFile::fail(const std::string& what) const {
  const int e = errno;
  if (out_of_space(e)) throw OutputFull(output_failure(path_, what, e));
  throw OutputError(output_failure(path_, what, e));
}

void RunFile::check(herr_t status, const char* what) const {
  if (status < 0) fail(std::string("HDF5 ") + what);
}

hid_t RunFile::checked(hid_t id, const char* what) const {
  if (id < 0) fail(std::string("HDF5 ") + what);
  return id;
}

int RunFile::descriptor() const {
  void* handle = nullptr;
  if (file_ < 0 || H5Fget_vfd_handle(file_, H5P_DEFAULT, &handle) < 0 || !handle) return -1;
  return *static_cast<int*>(handle);  // the sec2 driver's file descriptor
}

void RunFile::reserve(std::uint64_t bytes) { reserve_beyond_end(descriptor(), path_, bytes); }

namespace {

// Attributes: errors reported by the caller's check.
herr_t attr_text(hid_t obj, const std::string& name, const std::string& value) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  hid_t space = H5Screate(H5S_SCALAR);
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  hid_t a = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = a < 0 ? -1 : H5Awrite(a, type, value.empty() ? "" : value.c_str());
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  return status;
}

herr_t attr_number(hid_t obj, const std::string& name, double value) {
  hid_t space = H5Screate(H5S_SCALAR);
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  hid_t a = H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = a < 0 ? -1 : H5Awrite(a, H5T_NATIVE_DOUBLE, &value);
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  return status;
}

}  // namespace

RunFile::~RunFile() {
  try {
    close();
  } catch (...) {
  }
}

hid_t RunFile::ensure_group(const std::string& path) {
  if (path.empty() || path == "/") return H5Gopen2(file_, "/", H5P_DEFAULT);
  std::string at;
  hid_t g = -1;
  std::size_t pos = 1;
  while (pos <= path.size()) {
    const auto next = path.find('/', pos);
    at = path.substr(0, next == std::string::npos ? path.size() : next);
    if (g >= 0) H5Gclose(g);
    if (H5Lexists(file_, at.c_str(), H5P_DEFAULT) > 0) g = H5Gopen2(file_, at.c_str(), H5P_DEFAULT);
    else g = checked(H5Gcreate2(file_, at.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group");
    if (next == std::string::npos) break;
    pos = next + 1;
  }
  return g;
}

void RunFile::create_file(const std::string& path) {
  path_ = path;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by return codes here
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
  errno = 0;
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (file_ < 0) fail("creating the file");
}

void RunFile::create_tables(const std::string& path, const std::string& kind) {
  create_file(path);
  hid_t meta = ensure_group("/meta");
  check(attr_text(meta, "kind", kind), "attribute");
  H5Gclose(meta);
}

void RunFile::create(const std::string& path, const std::vector<std::pair<std::string, std::string>>& meta_text,
                     const std::vector<std::pair<std::string, double>>& meta_numbers, const std::string& scene_text,
                     const std::vector<SeriesColumn>& columns) {
  create_file(path);
  hid_t meta = ensure_group("/meta");
  for (const auto& [k, v] : meta_text) check(attr_text(meta, k, v), "attribute");
  for (const auto& [k, v] : meta_numbers) check(attr_number(meta, k, v), "attribute");
  check(attr_text(meta, "status", "running"), "attribute");
  H5Gclose(meta);
  write_strings("/meta/scene", {scene_text});

  hid_t series = ensure_group("/series");
  for (const auto& c : columns) {
    hsize_t dims[1] = {0}, maxdims[1] = {H5S_UNLIMITED}, chunk[1] = {1024};
    hid_t space = H5Screate_simple(1, dims, maxdims);
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, 1, chunk);
    hid_t d = checked(H5Dcreate2(series, c.name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                      "series dataset");
    check(attr_text(d, "unit", c.unit), "attribute");
    check(attr_text(d, "description", c.description), "attribute");
    series_.push_back(d);
    H5Pclose(dcpl);
    H5Sclose(space);
  }
  H5Gclose(series);
}

void RunFile::start_series() {
  errno = 0;
  check(H5Fstart_swmr_write(file_), "start SWMR");
  series_mode_ = true;
}

void RunFile::append_rows(const std::vector<std::vector<double>>& rows) {
  if (rows.empty() || !series_mode_) return;
  const hsize_t n = rows.size();
  errno = 0;
  std::vector<double> col(n);
  for (std::size_t c = 0; c < series_.size(); ++c) {
    for (hsize_t r = 0; r < n; ++r) col[r] = rows[r][c];
    hsize_t new_size[1] = {rows_ + n};
    check(H5Dset_extent(series_[c], new_size), "extend series");
    hid_t fspace = H5Dget_space(series_[c]);
    hsize_t start[1] = {rows_}, count[1] = {n};
    H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr);
    hid_t mspace = H5Screate_simple(1, count, nullptr);
    check(H5Dwrite(series_[c], H5T_NATIVE_DOUBLE, mspace, fspace, H5P_DEFAULT, col.data()), "write series");
    H5Sclose(mspace);
    H5Sclose(fspace);
  }
  rows_ += n;
  check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush");
}

void RunFile::close_series() {
  if (!series_mode_) return;
  for (auto d : series_) H5Dclose(d);
  series_.clear();
  errno = 0;
  const herr_t closed = H5Fclose(file_);
  file_ = -1;
  series_mode_ = false;
  if (closed < 0) fail("closing the series");
  file_ = H5Fopen(path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file_ < 0) fail("reopening the file");
}

namespace {

// Arrays larger than this are stored in chunks of about kChunkBytes, byte-shuffled and deflated at
// zlib's fastest level: a 3D specimen of 1.7 million spheres has snapshots of 160 MB each, which
// would otherwise make a run file of most of a gigabyte. Small arrays stay contiguous (a chunk index
// would cost more than it saves).
constexpr std::size_t kCompressAboveBytes = std::size_t{1} << 20;
constexpr std::size_t kChunkBytes = std::size_t{1} << 20;

// The narrowest little-endian signed type holding every value: phases, failure modes and interface
// numbers take one byte in the file; readers get them in whatever integer type they ask for.
template <class Int>
hid_t narrowest_integer_type(const std::vector<Int>& data) {
  std::int64_t lo = 0, hi = 0;
  for (const auto v : data) {
    lo = std::min<std::int64_t>(lo, v);
    hi = std::max<std::int64_t>(hi, v);
  }
  if (lo >= INT8_MIN && hi <= INT8_MAX) return H5T_STD_I8LE;
  if (lo >= INT16_MIN && hi <= INT16_MAX) return H5T_STD_I16LE;
  if (lo >= INT32_MIN && hi <= INT32_MAX) return H5T_STD_I32LE;
  return H5T_STD_I64LE;
}

}  // namespace

hid_t RunFile::write_array(const std::string& name, hid_t file_type, hid_t memory_type, const void* data,
                           std::size_t count, std::size_t cols) {
  const auto slash = name.rfind('/');
  H5Gclose(ensure_group(name.substr(0, slash)));
  hsize_t dims[2] = {cols ? count / cols : 0, cols};
  const int rank = cols == 1 ? 1 : 2;
  hid_t space = H5Screate_simple(rank, dims, nullptr);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  const std::size_t element_bytes = H5Tget_size(file_type);
  if (count * element_bytes > kCompressAboveBytes && H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0 &&
      H5Zfilter_avail(H5Z_FILTER_SHUFFLE) > 0) {
    const hsize_t row_bytes = static_cast<hsize_t>(cols * element_bytes);
    hsize_t chunk[2] = {std::min<hsize_t>(dims[0], std::max<hsize_t>(1, kChunkBytes / row_bytes)), dims[1]};
    check(H5Pset_chunk(dcpl, rank, chunk), "chunking");
    check(H5Pset_shuffle(dcpl), "shuffle filter");
    check(H5Pset_deflate(dcpl, 1), "deflate filter");
  }
  errno = 0;
  hid_t d = checked(H5Dcreate2(file_, name.c_str(), file_type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), "dataset");
  H5Pclose(dcpl);
  if (count > 0) check(H5Dwrite(d, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), ("write of " + name).c_str());
  H5Sclose(space);
  return d;
}

void RunFile::write_doubles(const std::string& name, const std::vector<double>& data, std::size_t cols,
                            const std::string& unit) {
  hid_t d = write_array(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data.data(), data.size(), cols);
  if (!unit.empty()) check(attr_text(d, "unit", unit), "attribute");
  H5Dclose(d);
}

void RunFile::write_ints(const std::string& name, const std::vector<std::int64_t>& data, std::size_t cols) {
  H5Dclose(write_array(name, narrowest_integer_type(data), H5T_NATIVE_INT64, data.data(), data.size(), cols));
}

void RunFile::write_ints(const std::string& name, const std::vector<std::int32_t>& data, std::size_t cols) {
  H5Dclose(write_array(name, narrowest_integer_type(data), H5T_NATIVE_INT32, data.data(), data.size(), cols));
}

void RunFile::write_ints(const std::string& name, const std::vector<std::uint8_t>& data) {
  const bool small = std::all_of(data.begin(), data.end(), [](std::uint8_t v) { return v <= INT8_MAX; });
  H5Dclose(write_array(name, small ? H5T_STD_I8LE : H5T_STD_I16LE, H5T_NATIVE_UINT8, data.data(), data.size(), 1));
}

void RunFile::write_strings(const std::string& name, const std::vector<std::string>& data) {
  const auto slash = name.rfind('/');
  H5Gclose(ensure_group(name.substr(0, slash)));
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  hsize_t dims[1] = {data.size()};
  hid_t space = data.size() == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, dims, nullptr);
  errno = 0;
  hid_t d = checked(H5Dcreate2(file_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "dataset");
  std::vector<const char*> ptrs;
  for (const auto& s : data) ptrs.push_back(s.c_str());
  if (!ptrs.empty()) check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()), "write strings");
  H5Dclose(d);
  H5Sclose(space);
  H5Tclose(type);
}

void RunFile::create_group(const std::string& path) { H5Gclose(ensure_group(path)); }

void RunFile::link(const std::string& existing, const std::string& name) {
  H5Gclose(ensure_group(name.substr(0, name.rfind('/'))));
  errno = 0;
  check(H5Lcreate_hard(file_, existing.c_str(), file_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        ("link " + name + " to " + existing).c_str());
}

void RunFile::set_text_attribute(const std::string& object, const std::string& name, const std::string& value) {
  errno = 0;
  hid_t o = checked(H5Oopen(file_, object.c_str(), H5P_DEFAULT), ("open of " + object).c_str());
  const herr_t status = attr_text(o, name, value);
  H5Oclose(o);
  check(status, ("attribute " + name).c_str());
  check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush");
}

void RunFile::set_number_attribute(const std::string& object, const std::string& name, double value) {
  errno = 0;
  hid_t o = checked(H5Oopen(file_, object.c_str(), H5P_DEFAULT), ("open of " + object).c_str());
  const herr_t status = attr_number(o, name, value);
  H5Oclose(o);
  check(status, ("attribute " + name).c_str());
}

void RunFile::close() {
  for (auto d : series_) H5Dclose(d);
  series_.clear();
  series_mode_ = false;
  if (file_ < 0) return;
  errno = 0;
  const herr_t closed = H5Fclose(file_);
  file_ = -1;
  if (closed < 0) fail("closing the file");
}

}  // namespace kolsky
