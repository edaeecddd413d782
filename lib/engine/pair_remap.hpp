#pragma once
// Rewrites one field of the pair list from its old rows into the new rows of a rebuild, in place,
// so that a rebuild never holds two copies of the pair list. Each new pair either comes from a pair
// of the same row before the rebuild (its `source`, an old pair index) or is fresh (source -1).
//
// The rows are split into segments (one per thread). Within a segment the field is first compacted
// to the left, keeping only the pairs that stay, in their new order (writes never pass the reads of
// the rows after them); the compacted segments are then moved to where the segment's new rows start
// (segments moving left in ascending order, right in descending: neither overwrites one not yet
// moved); last, each segment is expanded from its end, inserting the fresh pairs (writes never fall
// below the compacted values still to be read). Segments run in parallel in the first and last step.
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace kolsky {

struct RowSegment {
  std::size_t row_begin = 0, row_end = 0;  // rows [row_begin, row_end)
  const std::int32_t* source = nullptr;     // per new pair of these rows, in order: old pair or -1
};

// The vector's capacity is grown with this much room (untouched pages are not resident), so that a
// pair list that grows by up to this share after a rebuild grows in place.
inline constexpr double kPairListGrowthRoom = 0.25;

// Makes room for n elements; a vector that must grow gets the growth room beside them.
template <class T>
void reserve_with_growth_room(std::vector<T>& v, std::size_t n) {
  if (n > v.capacity()) v.reserve(n + static_cast<std::size_t>(kPairListGrowthRoom * n));
}

// `fresh(i, p)` is the value of a new pair p of row i. `old_start` and `new_start` are the row starts
// (n + 1 each). On return `field` has new_start.back() elements.
template <class T, class Fresh>
void remap_rows_in_place(std::vector<T>& field, std::span<const std::int32_t> old_start,
                         std::span<const std::int32_t> new_start, std::span<const RowSegment> segments,
                         Fresh fresh) {
  const std::size_t old_total = old_start.empty() ? 0 : old_start.back();
  const std::size_t new_total = new_start.back();
  const std::size_t room = std::max(old_total, new_total);
  reserve_with_growth_room(field, room);
  field.resize(room);
  const auto old_begin = [&](std::size_t i) -> std::size_t { return old_start.empty() ? 0 : old_start[i]; };
  const int ns = static_cast<int>(segments.size());
  std::vector<std::size_t> kept(ns);

  // 1. Compact each segment within its own old rows.
#pragma omp parallel num_threads(ns) if (ns > 1)
  {
    std::vector<T> row;
#pragma omp for schedule(static, 1)
    for (int s = 0; s < ns; ++s) {
      const RowSegment& S = segments[s];
      std::size_t w = old_begin(S.row_begin);
      const std::int32_t* src = S.source;
      for (std::size_t i = S.row_begin; i < S.row_end; ++i) {
        row.clear();
        for (auto p = new_start[i]; p < new_start[i + 1]; ++p, ++src)
          if (*src >= 0) row.push_back(field[*src]);
        std::copy(row.begin(), row.end(), field.begin() + w);  // w <= this row's old start
        w += row.size();
      }
      kept[s] = w - old_begin(S.row_begin);
    }
  }
  // 2. Move each compacted segment to its new start.
  auto move_segment = [&](int s) {
    const auto from = field.begin() + old_begin(segments[s].row_begin);
    const auto to = field.begin() + new_start[segments[s].row_begin];
    if (to < from) std::copy(from, from + kept[s], to);
    else if (to > from) std::copy_backward(from, from + kept[s], to + kept[s]);
  };
  for (int s = 0; s < ns; ++s)
    if (new_start[segments[s].row_begin] < static_cast<std::int32_t>(old_begin(segments[s].row_begin))) move_segment(s);
  for (int s = ns - 1; s >= 0; --s)
    if (new_start[segments[s].row_begin] > static_cast<std::int32_t>(old_begin(segments[s].row_begin))) move_segment(s);
  // 3. Expand each segment from its end, the fresh pairs between the kept ones.
#pragma omp parallel for num_threads(ns) schedule(static, 1) if (ns > 1)
  for (int s = 0; s < ns; ++s) {
    const RowSegment& S = segments[s];
    const std::size_t first = new_start[S.row_begin];
    std::size_t read = first + kept[s];
    for (std::size_t i = S.row_end; i-- > S.row_begin;)
      for (auto p = new_start[i + 1]; p-- > new_start[i];)
        field[p] = S.source[p - first] >= 0 ? field[--read] : fresh(i, p);
  }
  field.resize(new_total);
}

}  // namespace kolsky
