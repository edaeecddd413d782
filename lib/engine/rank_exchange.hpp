#pragma once
// What a run split over ranks exchanges between them (rank_layout.hpp says who owns what). The engine
// calls these a few times a step, never per pair; lib/parallel implements them on MPI. A run on one
// rank has no exchange at all.
#include <chrono>
#include <cstddef>
#include <cstring>
#include <vector>

namespace kolsky {

class RankExchange {
 public:
  virtual ~RankExchange() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // In place: rank r's bytes [offset[r], offset[r + 1]) of `data` go to every rank, so that each
  // ends with the whole array (offset has size() + 1 entries).
  virtual void share_ranges(void* data, const std::vector<std::size_t>& byte_offset) = 0;
  // `send` to rank r + 1 while `receive` takes what rank r - 1 sent; nothing beyond the ends.
  virtual void pass_up(const void* send, std::size_t send_bytes, void* receive, std::size_t receive_bytes) = 0;
  // `send` to rank r - 1 while `receive` takes what rank r + 1 sent.
  virtual void pass_down(const void* send, std::size_t send_bytes, void* receive, std::size_t receive_bytes) = 0;
  // Every rank's bytes, concatenated in rank order, on every rank.
  virtual std::vector<char> gather_all(const std::vector<char>& mine) = 0;
  // Every rank's bytes, concatenated in rank order, on rank 0 (empty on the others).
  virtual std::vector<char> gather_to_first(const std::vector<char>& mine) = 0;
  // The largest of every rank's value (exact, so the same on every rank).
  virtual double max(double value) = 0;
  // Ends every rank of the run with this exit status (one rank cannot go on alone: the others would
  // wait for it at the next exchange).
  [[noreturn]] virtual void abort(int status) = 0;
};

// Records for gather_all: a value's bytes appended to `out`, and read back in the same order.
template <class T>
void append_record(std::vector<char>& out, const T& value) {
  const auto at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(out.data() + at, &value, sizeof(T));
}

template <class T>
T take_record(const char*& in) {
  T value;
  std::memcpy(static_cast<void*>(&value), in, sizeof(T));  // T is plain data (Eigen's fixed vectors too)
  in += sizeof(T);
  return value;
}

// Adds the wall seconds of its scope to `total` (what a run's exchanges cost, waits included).
class ScopedSeconds {
 public:
  explicit ScopedSeconds(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~ScopedSeconds() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  ScopedSeconds(const ScopedSeconds&) = delete;
  ScopedSeconds& operator=(const ScopedSeconds&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace kolsky
