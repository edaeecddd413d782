#pragma once
// Reading a run's HDF5 file back (the layout of run_file.hpp): attributes of /meta and datasets,
// with errors that name the file and what is missing (InputError: bad input, exit status 2).
#include <hdf5.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace kolsky {

class RunFileReader {
 public:
  explicit RunFileReader(const std::string& path);  // throws InputError if it is not an HDF5 file
  ~RunFileReader();
  RunFileReader(const RunFileReader&) = delete;
  RunFileReader& operator=(const RunFileReader&) = delete;

  const std::string& path() const { return path_; }
  bool has_attribute(const std::string& object, const std::string& name) const;
  bool has_dataset(const std::string& name) const;
  double number(const std::string& object, const std::string& name) const;  // throws if missing
  std::optional<double> number_if(const std::string& object, const std::string& name) const;
  std::string text(const std::string& object, const std::string& name) const;  // throws if missing
  std::string text_or(const std::string& object, const std::string& name, const std::string& fallback) const;
  std::vector<double> doubles(const std::string& dataset, std::size_t* cols = nullptr) const;
  std::vector<std::int64_t> ints(const std::string& dataset) const;
  std::vector<std::string> strings(const std::string& dataset) const;
  std::vector<std::string> children(const std::string& group) const;  // names of its members, sorted; none if absent

 private:
  std::string path_;
  hid_t file_ = -1;
};

}  // namespace kolsky
