#pragma once
// The time series of a run: named columns with units, sampled at the sample stage, written line by
// line to a CSV and in batches to the run's HDF5 file: a batch is flushed every `batch_rows` rows or
// every `flush_interval_s` of wall time, whichever comes first, so a killed run loses at most that
// much of /series (the CSV keeps every row). Space is reserved ahead of both files (disk_space.hpp):
// a full disk stops the run (OutputFull) with the CSV ending in a complete row, and close() still
// writes its abort line.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "run_file.hpp"
#include "state_archive.hpp"

namespace kolsky {

class SeriesRecorder {
 public:
  void add(SeriesColumn c, std::function<double()> value);
  const std::vector<SeriesColumn>& columns() const { return columns_; }

  // Starts writing: the HDF5 file must already be created with columns(); csv_path may be empty.
  void open(RunFile* file, const std::string& csv_path);
  void sample();
  // Writes the rows not yet in the run file. `reserve_first`: keep run_file_reserve_bytes reserved
  // beyond them (off once the disk is full: what was reserved before must then do).
  void flush(bool reserve_first = true);
  // Ends the CSV (with "# run <status>" unless completed) and flushes what is left to the HDF5 file.
  void close(const std::string& status);

  const std::vector<std::vector<double>>& rows() const { return rows_; }
  // The rows recorded so far, for checkpoints. Restored before open(), they are written to both files
  // first, as if just sampled.
  void save_state(StateWriter& out) const;
  void restore_state(StateReader& in);
  int column(const std::string& name) const;
  std::size_t batch_rows = 200;
  double flush_interval_s = 10.0;
  // Bytes the run file must keep reserved beyond its end for what comes after the series (the
  // final state, the snapshots, the loading's results).
  std::uint64_t run_file_reserve_bytes = 0;

 private:
  void write_csv(const std::string& text);
  std::string csv_line(const std::vector<double>& row) const;

  std::vector<SeriesColumn> columns_;
  std::vector<std::function<double()>> values_;
  std::vector<std::vector<double>> rows_;
  std::size_t written_ = 0;
  RunFile* file_ = nullptr;
  std::FILE* csv_ = nullptr;
  std::string csv_path_;
  std::uint64_t csv_bytes_ = 0, csv_reserved_until_ = 0;
  std::chrono::steady_clock::time_point last_flush_;
  bool out_of_space_ = false;  // a reservation failed: the files are closed with what is reserved
};

}  // namespace kolsky
