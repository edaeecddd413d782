#include "series_recorder.hpp"

#include <cerrno>
#include <cstdio>

#include <unistd.h>

#include "disk_space.hpp"
#include "output_error.hpp"

namespace kolsky {

namespace {

// The CSV keeps this much reserved beyond its end, and never less than an abort line's room.
constexpr std::uint64_t kCsvReserve = 64 * 1024, kCsvMargin = 4096;

}  // namespace

void SeriesRecorder::add(SeriesColumn c, std::function<double()> value) {
  columns_.push_back(std::move(c));
  values_.push_back(std::move(value));
}

int SeriesRecorder::column(const std::string& name) const {
  for (std::size_t k = 0; k < columns_.size(); ++k)
    if (columns_[k].name == name) return static_cast<int>(k);
  return -1;
}

void SeriesRecorder::write_csv(const std::string& text) {
  if (!csv_) return;
  // Room for this text and an abort line after it, reserved before anything is written: a full disk
  // is found here, with the file ending in a complete row.
  if (csv_bytes_ + text.size() + kCsvMargin > csv_reserved_until_) {
    try {
      reserve_beyond_end(fileno(csv_), csv_path_, kCsvReserve + text.size());
    } catch (const OutputFull&) {
      out_of_space_ = true;
      throw;
    }
    csv_reserved_until_ = csv_bytes_ + kCsvReserve + text.size();
  }
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), csv_) != text.size() || std::fflush(csv_) != 0) {
    const int e = errno;
    // Whatever of the row got out is cut off again: the file ends with the last complete row.
    std::clearerr(csv_);
    if (ftruncate(fileno(csv_), static_cast<off_t>(csv_bytes_)) == 0) std::fseek(csv_, static_cast<long>(csv_bytes_), SEEK_SET);
    if (out_of_space(e)) {
      out_of_space_ = true;
      throw OutputFull(output_failure(csv_path_, "writing", e));
    }
    throw OutputError(output_failure(csv_path_, "writing", e));
  }
  csv_bytes_ += text.size();
}

void SeriesRecorder::open(RunFile* file, const std::string& csv_path) {
  file_ = file;
  last_flush_ = std::chrono::steady_clock::now();
  if (file_ && run_file_reserve_bytes > 0) file_->reserve(run_file_reserve_bytes);
  if (!csv_path.empty()) {
    csv_path_ = csv_path;
    errno = 0;
    csv_ = std::fopen(csv_path.c_str(), "w");
    if (!csv_) throw OutputError(output_failure(csv_path, "creating the file", errno));
    std::string head;
    for (std::size_t k = 0; k < columns_.size(); ++k)
      head += (k ? "," : "") + columns_[k].name + (columns_[k].unit.empty() ? "" : " [" + columns_[k].unit + "]");
    write_csv(head + "\n");
    for (const auto& row : rows_) write_csv(csv_line(row));  // restored from a checkpoint
  }
  if (!rows_.empty()) flush();
}

std::string SeriesRecorder::csv_line(const std::vector<double>& row) const {
  std::string line;
  char number[32];
  for (std::size_t k = 0; k < row.size(); ++k) {
    std::snprintf(number, sizeof number, "%s%.10g", k ? "," : "", row[k]);
    line += number;
  }
  return line + "\n";
}

void SeriesRecorder::save_state(StateWriter& out) const {
  StateWriter::Scope scope(out, "series");
  std::vector<double> flat;
  flat.reserve(rows_.size() * columns_.size());
  for (const auto& row : rows_) flat.insert(flat.end(), row.begin(), row.end());
  out.put("columns", static_cast<std::uint64_t>(columns_.size()));
  out.put("rows", flat);
}

void SeriesRecorder::restore_state(StateReader& in) {
  StateReader::Scope scope(in, "series");
  const auto columns = in.value<std::uint64_t>("columns");
  if (columns != columns_.size())
    throw StateMismatch("the checkpoint's series has " + std::to_string(columns) + " columns where the run has " +
                        std::to_string(columns_.size()));
  std::vector<double> flat;
  in.get("rows", flat);
  if (columns == 0 || flat.size() % columns != 0) throw StateMismatch("the checkpoint's series is not whole rows");
  rows_.clear();
  for (std::size_t at = 0; at < flat.size(); at += columns)
    rows_.emplace_back(flat.begin() + static_cast<long>(at), flat.begin() + static_cast<long>(at + columns));
  written_ = 0;
}

void SeriesRecorder::sample() {
  std::vector<double> row(values_.size());
  for (std::size_t k = 0; k < values_.size(); ++k) row[k] = values_[k]();
  if (csv_) write_csv(csv_line(row));
  rows_.push_back(std::move(row));
  const auto now = std::chrono::steady_clock::now();
  if (rows_.size() - written_ >= batch_rows || std::chrono::duration<double>(now - last_flush_).count() >= flush_interval_s)
    flush();
}

void SeriesRecorder::flush(bool reserve_first) {
  last_flush_ = std::chrono::steady_clock::now();
  if (file_ && rows_.size() > written_) {
    const std::size_t n = rows_.size() - written_;
    // The batch, twice over (chunks, metadata), and what must still fit after the series.
    if (reserve_first && !out_of_space_) {
      try {
        file_->reserve(run_file_reserve_bytes + 2 * 8 * n * columns_.size() + 65536);
      } catch (const OutputFull&) {
        out_of_space_ = true;
        throw;
      }
    }
    std::vector<std::vector<double>> batch(rows_.begin() + static_cast<long>(written_), rows_.end());
    file_->append_rows(batch);
    written_ = rows_.size();
  }
}

void SeriesRecorder::close(const std::string& status) {
  std::FILE* csv = csv_;
  if (csv) {
    if (status != "completed") {
      const std::string line = "# run " + status.substr(0, kCsvMargin - 16) + "\n";
      // Into the space reserved for it: no new reservation that a full disk could refuse. Where even
      // that fails (a file-size limit), the file keeps ending with its last complete row.
      if (std::fwrite(line.data(), 1, line.size(), csv) != line.size() || std::fflush(csv) != 0) {
        std::clearerr(csv);
        const bool cut = ftruncate(fileno(csv), static_cast<off_t>(csv_bytes_)) == 0;
        (void)cut;  // nothing more to do if even that fails
      }
    }
    csv_ = nullptr;
    errno = 0;
    const bool ok = std::fclose(csv) == 0;
    if (!ok) throw OutputError(output_failure(csv_path_, "closing", errno));
  }
  flush(!out_of_space_);
}

}  // namespace kolsky
