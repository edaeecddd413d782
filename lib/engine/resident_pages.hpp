#pragma once
// Pages of an array given back to the system while the array keeps its size and its indices: a rank
// of a split run writes the forces of a window of the specimen's spheres (simulation.hpp), indexed
// as on one rank, so that the force stage does the index arithmetic of one rank (shifting every
// index to a window's start cost the 3D lanes 7 %). The pages outside the window are released with
// madvise(MADV_DONTNEED): private anonymous memory then reads back as zeros and is resident again
// only where it is written. The caller's values there must be zeros already.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace kolsky {

// Releases the whole pages inside elements [begin, end) of v; returns the bytes released. A refusal
// by the system leaves them resident (and their values unchanged): nothing to report.
template <class T>
std::size_t release_pages(std::vector<T>& v, std::size_t begin, std::size_t end) {
  if (end <= begin) return 0;
  static const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto first = reinterpret_cast<std::uintptr_t>(v.data() + begin);
  const auto last = reinterpret_cast<std::uintptr_t>(v.data() + end);
  const std::uintptr_t lo = (first + page - 1) / page * page, hi = last / page * page;
  if (hi <= lo || madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_DONTNEED) != 0) return 0;
  return hi - lo;
}

}  // namespace kolsky
