#pragma once
// Cell list for neighbour search: a regular grid over the particles' bounding box with cells no
// smaller than the largest interaction distance, so every neighbour of a particle lies in its own or
// an adjacent cell. Built with a counting sort; the order inside a cell is the particle order, so the
// result does not depend on the thread count.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "dimension.hpp"

namespace kolsky {

template <int D>
class CellList {
 public:
  using Vec = typename Dim<D>::Vec;

  void build(const std::vector<Vec>& pos, double cell_size) { build(pos, cell_size, nullptr); }

  // The same, with the particles inside a cell in the order they appear in `fill_order` (a
  // permutation of 0..n-1) instead of the particle order: a caller that keeps its particles in
  // another layout than its reference order still visits every cell's particles in that order.
  void build(const std::vector<Vec>& pos, double cell_size, const std::vector<std::int32_t>& fill_order) {
    build(pos, cell_size, &fill_order);
  }

  // Every particle, cell after cell (inside a cell in the fill order).
  const std::vector<std::int32_t>& in_cell_order() const { return items_; }

  // Calls f(j) for every particle j in the cells adjacent to (and including) particle i's cell.
  template <class F>
  void for_each_near(std::size_t i, F&& f) const {
    std::array<int, 3> c{0, 0, 0};
    std::int64_t rest = cell_of_[i];
    for (int k = 0; k < D; ++k) {
      c[k] = static_cast<int>(rest % dims_[k]);
      rest /= dims_[k];
    }
    const int z_lo = D == 3 ? std::max(c[2] - 1, 0) : 0;
    const int z_hi = D == 3 ? std::min(c[2] + 1, dims_[2] - 1) : 0;
    for (int z = z_lo; z <= z_hi; ++z)
      for (int y = std::max(c[1] - 1, 0); y <= std::min(c[1] + 1, dims_[1] - 1); ++y) {
        const int x_lo = std::max(c[0] - 1, 0), x_hi = std::min(c[0] + 1, dims_[0] - 1);
        const std::int64_t row = (static_cast<std::int64_t>(z) * dims_[1] + y) * dims_[0];
        // Cells x_lo..x_hi of one row are contiguous in items_.
        for (std::int32_t s = start_[row + x_lo]; s < start_[row + x_hi + 1]; ++s) f(items_[s]);
      }
  }

  // Calls f(j) for every particle j in the cells that overlap the box [lo, hi] (a superset of the
  // particles inside it), cell after cell.
  template <class F>
  void for_each_in_box(const Vec& lo, const Vec& hi, F&& f) const {
    std::array<int, 3> from{0, 0, 0}, to{0, 0, 0};
    for (int k = 0; k < D; ++k) {
      from[k] = axis_cell(lo[k], k);
      to[k] = axis_cell(hi[k], k);
    }
    for (int z = from[2]; z <= to[2]; ++z)
      for (int y = from[1]; y <= to[1]; ++y) {
        const std::int64_t row = (static_cast<std::int64_t>(z) * dims_[1] + y) * dims_[0];
        for (std::int32_t s = start_[row + from[0]]; s < start_[row + to[0] + 1]; ++s) f(items_[s]);
      }
  }

  std::int64_t cell_index(const Vec& p) const {
    std::int64_t idx = 0, stride = 1;
    for (int k = 0; k < D; ++k) {
      idx += stride * axis_cell(p[k], k);
      stride *= dims_[k];
    }
    return idx;
  }

  // The cell along axis k that holds coordinate x, clamped to the grid. Clamped as a double (a NaN
  // or a far-off point would overflow the conversion to int).
  int axis_cell(double x, int k) const {
    const double c = (x - lo_[k]) * inv_h_;
    return c >= 0.0 ? static_cast<int>(std::min(c, static_cast<double>(dims_[k] - 1))) : 0;
  }

  std::size_t memory_bytes() const {
    return start_.capacity() * sizeof(std::int32_t) + items_.capacity() * sizeof(std::int32_t) +
           cell_of_.capacity() * sizeof(std::int64_t);
  }

 private:
  void build(const std::vector<Vec>& pos, double cell_size, const std::vector<std::int32_t>* fill_order) {
    const std::size_t n = pos.size();
    lo_ = Vec::Constant(INFINITY);
    Vec hi = Vec::Constant(-INFINITY);
    for (const auto& p : pos) {
      lo_ = lo_.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    if (n == 0) {
      lo_.setZero();
      hi.setZero();
    }
    // Never more cells than about 2 per particle (sparse scenes stay cheap). Counted in double: a
    // scene spread over a huge box (a far-off sphere) would overflow an int per axis.
    double h = cell_size;
    const bool finite = (hi - lo_).allFinite();
    for (;;) {
      double total = 1.0;
      for (int k = 0; k < D; ++k) total *= finite ? std::floor((hi[k] - lo_[k]) / h) + 1.0 : 1.0;
      if (total <= 2.0 * static_cast<double>(n) + 8.0) break;
      h *= 1.25;
    }
    for (int k = 0; k < D; ++k)
      dims_[k] = finite ? std::max(1, static_cast<int>(std::floor((hi[k] - lo_[k]) / h)) + 1) : 1;
    inv_h_ = 1.0 / h;
    std::size_t total = 1;
    for (int k = 0; k < D; ++k) total *= static_cast<std::size_t>(dims_[k]);
    start_.assign(total + 1, 0);
    cell_of_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      cell_of_[i] = cell_index(pos[i]);
      ++start_[cell_of_[i] + 1];
    }
    for (std::size_t c = 0; c < total; ++c) start_[c + 1] += start_[c];
    items_.resize(n);
    std::vector<std::int32_t> fill(start_.begin(), start_.end() - 1);
    if (fill_order)
      for (const std::int32_t i : *fill_order) items_[fill[cell_of_[i]]++] = i;
    else
      for (std::size_t i = 0; i < n; ++i) items_[fill[cell_of_[i]]++] = static_cast<std::int32_t>(i);
  }

  Vec lo_ = Vec::Zero();
  double inv_h_ = 1.0;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::int32_t> start_, items_;
  std::vector<std::int64_t> cell_of_;
};

}  // namespace kolsky
