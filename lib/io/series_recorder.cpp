#include "series_recorder.hpp"

#include <stdexcept>

namespace kolsky {

void SeriesRecorder::add(SeriesColumn c, std::function<double()> value) {
  columns_.push_back(std::move(c));
  values_.push_back(std::move(value));
}

int SeriesRecorder::column(const std::string& name) const {
  for (std::size_t k = 0; k < columns_.size(); ++k)
    if (columns_[k].name == name) return static_cast<int>(k);
  return -1;
}

void SeriesRecorder::open(RunFile* file, const std::string& csv_path) {
  file_ = file;
  if (!csv_path.empty()) {
    csv_ = std::fopen(csv_path.c_str(), "w");
    if (!csv_) throw std::runtime_error("cannot create " + csv_path);
    for (std::size_t k = 0; k < columns_.size(); ++k)
      std::fprintf(csv_, "%s%s%s%s%s", k ? "," : "", columns_[k].name.c_str(), columns_[k].unit.empty() ? "" : " [",
                   columns_[k].unit.c_str(), columns_[k].unit.empty() ? "" : "]");
    std::fprintf(csv_, "\n");
    std::fflush(csv_);
  }
}

void SeriesRecorder::sample() {
  std::vector<double> row(values_.size());
  for (std::size_t k = 0; k < values_.size(); ++k) row[k] = values_[k]();
  if (csv_) {
    for (std::size_t k = 0; k < row.size(); ++k) std::fprintf(csv_, "%s%.10g", k ? "," : "", row[k]);
    std::fprintf(csv_, "\n");
    std::fflush(csv_);
  }
  rows_.push_back(std::move(row));
  if (rows_.size() - written_ >= batch_rows) flush();
}

void SeriesRecorder::flush() {
  if (file_ && rows_.size() > written_) {
    std::vector<std::vector<double>> batch(rows_.begin() + static_cast<long>(written_), rows_.end());
    file_->append_rows(batch);
    written_ = rows_.size();
  }
}

void SeriesRecorder::close(const std::string& status) {
  flush();
  if (csv_) {
    if (status != "completed") std::fprintf(csv_, "# run %s\n", status.c_str());
    std::fclose(csv_);
    csv_ = nullptr;
  }
}

}  // namespace kolsky
