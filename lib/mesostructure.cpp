#include "mesostructure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>


namespace kolsky {

namespace {

// Occupancy raster over the box. A cell is taken when its centre lies in a placed inclusion grown by
// half the gap plus half a cell diagonal; a candidate is refused when any cell centre in it (grown the
// same way) is taken or lies outside the box. Two inclusions that would come closer than the gap
// always share such a cell, so the gap holds exactly; the price is up to one cell diagonal of extra
// spacing.
template <int D>
class OccupancyRaster {
 public:
  using Vec = typename Dim<D>::Vec;

  OccupancyRaster(const std::vector<double>& box, double cell) {
    std::size_t total = 1;
    for (int k = 0; k < D; ++k) {
      box_[k] = box[k];
      dims_[k] = std::max(1, static_cast<int>(std::ceil(box[k] / cell)));
      total *= static_cast<std::size_t>(dims_[k]);
    }
    h_ = cell;
    taken_.assign(total, 0);
  }
  double slack() const { return 0.5 * h_ * std::sqrt(static_cast<double>(D)); }

  bool fits(const Inclusion<D>& inc, double grow) const {
    grow += slack();
    // Quick refusal: the centre cell.
    if (inside_box(inc.centre) && taken_[index(cell_of(inc.centre))]) return false;
    return !visit(inc, grow, [&](bool in_box, std::size_t idx) { return !in_box || taken_[idx]; });
  }
  void mark(const Inclusion<D>& inc, double grow) {
    grow += slack();
    visit(inc, grow, [&](bool in_box, std::size_t idx) {
      if (in_box) taken_[idx] = 1;
      return false;
    });
  }

 private:
  std::array<int, D> cell_of(const Vec& x) const {
    std::array<int, D> c;
    for (int k = 0; k < D; ++k) c[k] = std::clamp(static_cast<int>(x[k] / h_), 0, dims_[k] - 1);
    return c;
  }
  bool inside_box(const Vec& x) const {
    for (int k = 0; k < D; ++k)
      if (x[k] < 0.0 || x[k] > box_[k]) return false;
    return true;
  }
  std::size_t index(const std::array<int, D>& c) const {
    std::size_t idx = 0, stride = 1;
    for (int k = 0; k < D; ++k) {
      idx += stride * static_cast<std::size_t>(c[k]);
      stride *= static_cast<std::size_t>(dims_[k]);
    }
    return idx;
  }
  // Calls f(in_box, index) for every cell whose centre lies in the grown shape, including cells
  // beyond the box (in_box false); stops and returns true as soon as f returns true.
  template <class F>
  bool visit(const Inclusion<D>& inc, double grow, F&& f) const {
    std::array<int, D> lo, hi;
    const double reach = inc.bounding_radius_m + grow;
    for (int k = 0; k < D; ++k) {
      lo[k] = static_cast<int>(std::floor((inc.centre[k] - reach) / h_));
      hi[k] = static_cast<int>(std::floor((inc.centre[k] + reach) / h_));
    }
    std::array<int, D> c = lo;
    for (;;) {
      Vec x;
      bool in_box = true;
      for (int k = 0; k < D; ++k) {
        x[k] = (c[k] + 0.5) * h_;
        in_box = in_box && c[k] >= 0 && c[k] < dims_[k];
      }
      if (inc.contains(x, grow) && f(in_box, in_box ? index(c) : 0)) return true;
      int k = 0;
      for (; k < D; ++k) {  // next cell, x fastest
        if (++c[k] <= hi[k]) break;
        c[k] = lo[k];
      }
      if (k == D) return false;
    }
  }

  std::array<double, D> box_{};
  std::array<int, D> dims_{};
  double h_ = 1.0;
  std::vector<std::uint8_t> taken_;
};

}  // namespace

template <int D>
Mesostructure<D> place_mesostructure(const MesostructureSpec& spec) {
  using Vec = typename Dim<D>::Vec;
  if (static_cast<int>(spec.box_m.size()) != D) throw std::invalid_argument("mesostructure box needs one size per axis");
  Mesostructure<D> out;
  std::mt19937_64 rng(spec.seed * 0x9E3779B97F4A7C15ull + 17);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  double box_measure = 1.0;
  for (double s : spec.box_m) box_measure *= s;

  // Raster fine against the smallest inclusion (1/6 of its diameter in 2D, 1/4 in 3D), coarsened if
  // it would exceed 5e7 cells.
  double d_small = INFINITY;
  if (spec.grading && spec.aggregate_fraction > 0.0) d_small = spec.grading->d_min_m();
  if (spec.pore_fraction > 0.0) d_small = std::min(d_small, spec.pore_d_min_m);
  if (!std::isfinite(d_small)) return out;
  double h = d_small / (D == 2 ? 6.0 : 4.0);
  auto cells = [&](double hh) {
    double c = 1.0;
    for (double s : spec.box_m) c *= std::ceil(s / hh);
    return c;
  };
  while (cells(h) > 5e7) h *= 1.2;
  OccupancyRaster<D> raster(spec.box_m, h);
  const double half_gap = 0.5 * spec.min_gap_m;

  auto place = [&](double d, const InclusionShapeSpec& shape, std::vector<Inclusion<D>>& into) {
    for (int a = 0; a < spec.attempts; ++a) {
      Vec c;
      for (int k = 0; k < D; ++k) c[k] = uni(rng) * spec.box_m[k];
      Inclusion<D> inc = make_inclusion<D>(shape, d, c, rng);
      if (raster.fits(inc, half_gap)) {
        raster.mark(inc, half_gap);
        into.push_back(std::move(inc));
        return true;
      }
    }
    return false;
  };

  if (spec.grading && spec.aggregate_fraction > 0.0) {
    out.aggregate_measure_requested = spec.aggregate_fraction * box_measure;
    for (double d : spec.grading->sample_diameters(D, out.aggregate_measure_requested, rng)) {
      if (place(d, spec.aggregate_shape, out.aggregates)) out.aggregate_measure_placed += equivalent_measure(D, d);
      else ++out.aggregates_given_up;
    }
  }
  if (spec.pore_fraction > 0.0) {
    out.pore_measure_requested = spec.pore_fraction * box_measure;
    std::vector<double> diameters;
    double sum = 0.0;
    while (sum < out.pore_measure_requested) {
      const double d = spec.pore_d_min_m + (spec.pore_d_max_m - spec.pore_d_min_m) * uni(rng);
      const double m = equivalent_measure(D, d);
      if (sum + m > out.pore_measure_requested + 0.5 * m) break;
      diameters.push_back(d);
      sum += m;
    }
    std::sort(diameters.begin(), diameters.end(), [](double a, double b) { return a > b; });
    const InclusionShapeSpec round{};  // circles / spheres
    for (double d : diameters) {
      if (place(d, round, out.pores)) out.pore_measure_placed += equivalent_measure(D, d);
      else ++out.pores_given_up;
    }
  }
  return out;
}

template <int D>
PhaseAssignment assign_mesostructure(const Mesostructure<D>& meso, std::uint8_t aggregate_phase, ParticleStore<D>& p) {
  const std::size_t n = p.size();
  PhaseAssignment rep;
  rep.spheres_per_aggregate.assign(meso.aggregates.size(), 0);
  if (n == 0) return rep;
  std::vector<std::uint8_t> in_pore(n, 0);
  // Candidates from an index sorted by x: only the spheres of the inclusion's slab are tested.
  std::vector<std::int32_t> by_x(n);
  for (std::size_t i = 0; i < n; ++i) by_x[i] = static_cast<std::int32_t>(i);
  std::sort(by_x.begin(), by_x.end(), [&](int a, int b) { return p.position[a][0] < p.position[b][0]; });
  auto for_candidates = [&](const Inclusion<D>& inc, auto&& f) {
    const double lo = inc.centre[0] - inc.bounding_radius_m, hi = inc.centre[0] + inc.bounding_radius_m;
    auto it = std::lower_bound(by_x.begin(), by_x.end(), lo, [&](int a, double v) { return p.position[a][0] < v; });
    for (; it != by_x.end() && p.position[*it][0] <= hi; ++it) {
      const auto i = static_cast<std::size_t>(*it);
      if ((p.position[i] - inc.centre).squaredNorm() <= inc.bounding_radius_m * inc.bounding_radius_m &&
          inc.contains(p.position[i]))
        f(i);
    }
  };
  for (std::size_t k = 0; k < meso.aggregates.size(); ++k)
    for_candidates(meso.aggregates[k], [&](std::size_t i) {
      p.phase[i] = aggregate_phase;
      p.clump[i] = static_cast<std::int32_t>(k);
      ++rep.spheres_per_aggregate[k];
      ++rep.aggregate_spheres;
    });
  for (const auto& pore : meso.pores) for_candidates(pore, [&](std::size_t i) { in_pore[i] = 1; });

  // Drop the spheres in pores, keeping the order; ids are renumbered 0..n-1.
  std::vector<std::int32_t> kept;
  for (std::size_t i = 0; i < n; ++i)
    if (!in_pore[i]) kept.push_back(static_cast<std::int32_t>(i));
  rep.removed_in_pores = n - kept.size();
  p = p.select(kept);
  std::iota(p.id.begin(), p.id.end(), 0);
  return rep;
}

template Mesostructure<2> place_mesostructure<2>(const MesostructureSpec&);
template Mesostructure<3> place_mesostructure<3>(const MesostructureSpec&);
template PhaseAssignment assign_mesostructure<2>(const Mesostructure<2>&, std::uint8_t, ParticleStore<2>&);
template PhaseAssignment assign_mesostructure<3>(const Mesostructure<3>&, std::uint8_t, ParticleStore<3>&);

}  // namespace kolsky
