#pragma once
// One HDF5 file per run (layout: docs/output.md). The series is written while the run
// goes: the file is opened in single-writer/multiple-reader mode and flushed after every batch, so a
// run that stops for any reason leaves every recorded row readable. The final state is added at the
// end, after the file is reopened in normal mode.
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

  // Creates the file with /meta (attributes and the scene text) and an empty /series.
  void create(const std::string& path, const std::vector<std::pair<std::string, std::string>>& meta_text,
              const std::vector<std::pair<std::string, double>>& meta_numbers, const std::string& scene_text,
              const std::vector<SeriesColumn>& columns);
  // Creates a file for tables (a DIF table, a sweep): /meta with the given kind, no series.
  void create_tables(const std::string& path, const std::string& kind);
  void append_rows(const std::vector<std::vector<double>>& rows);  // rows of columns.size() values
  // Ends series mode; the writers below may then add the final state.
  void close_series();
  void write_doubles(const std::string& name, const std::vector<double>& data, std::size_t cols = 1,
                     const std::string& unit = "");
  void write_ints(const std::string& name, const std::vector<std::int64_t>& data, std::size_t cols = 1);
  void write_strings(const std::string& name, const std::vector<std::string>& data);
  // Makes sure a group exists (for attributes of a group that holds no dataset).
  void create_group(const std::string& path);
  void set_text_attribute(const std::string& object, const std::string& name, const std::string& value);
  void set_number_attribute(const std::string& object, const std::string& name, double value);
  void close();
  const std::string& path() const { return path_; }

 private:
  hid_t ensure_group(const std::string& path);
  void create_file(const std::string& path);
  hid_t write_array(const std::string& name, hid_t type, const void* data, std::size_t count, std::size_t cols);
  std::string path_;
  hid_t file_ = -1;
  std::vector<hid_t> series_;
  hsize_t rows_ = 0;
  bool series_mode_ = false;
};

}  // namespace kolsky
