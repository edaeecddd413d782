#pragma once
// One HDF5 file per run (layout: docs/output.md). What does not change (the specimen, its initial
// state) is written first; then the series while the run goes, in single-writer/multiple-reader
// mode, flushed after every batch, so a run that is killed leaves every flushed row readable (after
// `h5clear -s`, or at once with a SWMR reader). The final state is added at the end, after the file
// is reopened in normal mode. Every write is checked: a failure names the file and the system's
// reason (OutputError), and space reserved beyond the file's end (reserve()) turns a full disk into
// an OutputFull before anything is half-written.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace kolsky {

struct SeriesColumn {
  std::string name, unit, description;
};

class RunFile {
 public:
  RunFile() = default;
  ~RunFile();
  RunFile(const RunFile&) = delete;
  RunFile& operator=(const RunFile&) = delete;

  // Creates the file with /meta (attributes and the scene text) and an empty /series; the writers
  // below may add what does not change before start_series().
  void create(const std::string& path, const std::vector<std::pair<std::string, std::string>>& meta_text,
              const std::vector<std::pair<std::string, double>>& meta_numbers, const std::string& scene_text,
              const std::vector<SeriesColumn>& columns);
  // Series mode: rows are appended and flushed; no new dataset until close_series().
  void start_series();
  // Keeps `bytes` reserved beyond the file's end (disk_space.hpp), for the rows and the final state
  // still to come; throws OutputFull when the file system has no room for them.
  void reserve(std::uint64_t bytes);
  // Creates a file for tables (a DIF table, a sweep): /meta with the given kind, no series.
  void create_tables(const std::string& path, const std::string& kind);
  void append_rows(const std::vector<std::vector<double>>& rows);  // rows of columns.size() values
  // Ends series mode; the writers below may then add the final state.
  void close_series();
  void write_doubles(const std::string& name, const std::vector<double>& data, std::size_t cols = 1,
                     const std::string& unit = "");
  void write_ints(const std::string& name, const std::vector<std::int64_t>& data, std::size_t cols = 1);
  void write_ints(const std::string& name, const std::vector<std::int32_t>& data, std::size_t cols = 1);
  void write_ints(const std::string& name, const std::vector<std::uint8_t>& data);  // small codes, one byte each
  void write_strings(const std::string& name, const std::vector<std::string>& data);
  // Makes sure a group exists (for attributes of a group that holds no dataset).
  void create_group(const std::string& path);
  // A second name for an existing dataset (an HDF5 hard link): one copy in the file, two paths.
  void link(const std::string& existing, const std::string& name);
  void set_text_attribute(const std::string& object, const std::string& name, const std::string& value);
  void set_number_attribute(const std::string& object, const std::string& name, double value);
  void close();
  const std::string& path() const { return path_; }

 private:
  hid_t ensure_group(const std::string& path);
  void create_file(const std::string& path);
  hid_t write_array(const std::string& name, hid_t file_type, hid_t memory_type, const void* data, std::size_t count,
                    std::size_t cols);
  int descriptor() const;
  [[noreturn]] void fail(const std::string& what) const;
  void check(herr_t status, const char* what) const;
  hid_t checked(hid_t id, const char* what) const;
  std::string path_;
  hid_t file_ = -1;
  std::vector<hid_t> series_;
  hsize_t rows_ = 0;
  bool series_mode_ = false;
};

}  // namespace kolsky
