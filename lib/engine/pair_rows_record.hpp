#pragma once
// Rows of a pair list as bytes, to move them between the ranks of a split run (a rebuild's rows that
// change hands, a checkpoint's rows gathered on rank 0): the first row and the row count, each row's
// pair count, then each field of those pairs in turn. One field's pairs of consecutive rows are
// contiguous, in the record as in the list, so any run of the record's rows copies field by field.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "pair_list.hpp"
#include "rank_exchange.hpp"

namespace kolsky {

// f(field of each list) for each per-pair field of the lists, in the record's order.
template <class F, class... Lists>
void for_each_pair_field(F&& f, Lists&... lists) {
  f(lists.j...);
  f(lists.bond...);
  f(lists.interface_type...);
  f(lists.shear_force_N...);
}

// Appends rows [a, b) of `list` (none when b <= a) to `out`.
template <int D>
void append_pair_rows(std::vector<char>& out, const PairList<D>& list, std::size_t a, std::size_t b) {
  if (b < a) b = a;
  append_record(out, static_cast<std::uint64_t>(a));
  append_record(out, static_cast<std::uint64_t>(b - a));
  for (std::size_t i = a; i < b; ++i) append_record(out, list.row_start[i + 1] - list.row_start[i]);
  const auto p0 = static_cast<std::size_t>(list.row_start[a]), p1 = static_cast<std::size_t>(list.row_start[b]);
  for_each_pair_field([&](const auto& field) {
    const std::size_t at = out.size(), bytes = (p1 - p0) * sizeof(field[0]);
    out.resize(at + bytes);
    std::memcpy(out.data() + at, field.data() + p0, bytes);
  }, list);
}

// A record append_pair_rows wrote, read in place (the bytes must outlive it).
template <int D>
class PairRowsRecord {
 public:
  // The record at `in`; `in` moves past it.
  explicit PairRowsRecord(const char*& in) {
    first_row_ = static_cast<std::size_t>(take_record<std::uint64_t>(in));
    rows_ = static_cast<std::size_t>(take_record<std::uint64_t>(in));
    counts_ = in;
    in += rows_ * sizeof(std::int32_t);
    for (std::size_t k = 0; k < rows_; ++k) pairs_ += static_cast<std::size_t>(count(first_row_ + k));
    fields_ = in;
    PairList<D> none;
    for_each_pair_field([&](const auto& field) { in += pairs_ * sizeof(field[0]); }, none);
  }

  std::size_t first_row() const { return first_row_; }
  std::size_t end_row() const { return first_row_ + rows_; }
  // Pairs in row i (first_row() <= i < end_row()).
  std::int32_t count(std::size_t i) const {
    std::int32_t c;
    std::memcpy(&c, counts_ + (i - first_row_) * sizeof(std::int32_t), sizeof c);
    return c;
  }
  // The pairs of rows [a, b) (within the record) into `list` from pair p on.
  void copy_rows(std::size_t a, std::size_t b, PairList<D>& list, std::size_t p) const {
    std::size_t skip = 0, take = 0;
    for (std::size_t i = first_row_; i < a; ++i) skip += static_cast<std::size_t>(count(i));
    for (std::size_t i = a; i < b; ++i) take += static_cast<std::size_t>(count(i));
    const char* field_at = fields_;
    for_each_pair_field([&](auto& field) {
      const std::size_t size = sizeof(field[0]);
      std::memcpy(static_cast<void*>(field.data() + p), field_at + skip * size, take * size);
      field_at += pairs_ * size;
    }, list);
  }

 private:
  std::size_t first_row_ = 0, rows_ = 0, pairs_ = 0;
  const char* counts_ = nullptr;
  const char* fields_ = nullptr;
};

}  // namespace kolsky
