#pragma once
// The time series of a run: named columns with units, sampled at the sample stage, buffered and
// written in batches to the run's HDF5 file and, line by line, to a CSV beside it.
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "run_file.hpp"

namespace kolsky {

class SeriesRecorder {
 public:
  void add(SeriesColumn c, std::function<double()> value);
  const std::vector<SeriesColumn>& columns() const { return columns_; }

  // Starts writing: the HDF5 file must already be created with columns(); csv_path may be empty.
  void open(RunFile* file, const std::string& csv_path);
  void sample();
  void flush();
  void close(const std::string& status);

  const std::vector<std::vector<double>>& rows() const { return rows_; }
  int column(const std::string& name) const;
  std::size_t batch_rows = 200;

 private:
  std::vector<SeriesColumn> columns_;
  std::vector<std::function<double()>> values_;
  std::vector<std::vector<double>> rows_;
  std::size_t written_ = 0;
  RunFile* file_ = nullptr;
  std::FILE* csv_ = nullptr;
};

}  // namespace kolsky
