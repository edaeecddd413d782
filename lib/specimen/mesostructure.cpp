#include "mesostructure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "engine/cell_list.hpp"


namespace kolsky {

namespace {

// Occupancy raster over the box. A cell is taken when its centre lies in a placed inclusion grown by
// half the gap plus half a cell diagonal; a candidate is refused when any cell centre in it (grown the
// same way) is taken or lies outside the box. Two inclusions that would come closer than the gap
// always share such a cell, so the gap holds exactly; the price is up to one cell diagonal of extra
// spacing. Candidates are centred on cell centres, so an inclusion's grown shape is one mask of cell
// offsets, made once and then tested at every position tried: an attempt costs a few lookups.
template <int D>
class OccupancyRaster {
 public:
  using Vec = typename Dim<D>::Vec;
  using Cell = std::array<int, D>;

  OccupancyRaster(const std::vector<double>& box, double cell) {
    std::size_t total = 1;
    for (int k = 0; k < D; ++k) {
      dims_[k] = std::max(1, static_cast<int>(std::ceil(box[k] / cell)));
      total *= static_cast<std::size_t>(dims_[k]);
    }
    h_ = cell;
    taken_.assign(total, 0);
  }
  double slack() const { return 0.5 * h_ * std::sqrt(static_cast<double>(D)); }
  double cell_size() const { return h_; }
  const Cell& dims() const { return dims_; }
  Vec centre_of(const Cell& c) const {
    Vec x;
    for (int k = 0; k < D; ++k) x[k] = (c[k] + 0.5) * h_;
    return x;
  }

  // Offsets of the cells whose centres lie in `inc` (centred at the origin) grown by grow + slack,
  // the centre cell first (most refusals happen there, once the raster fills).
  std::vector<Cell> mask(const Inclusion<D>& inc, double grow) const {
    grow += slack();
    const int reach = static_cast<int>(std::ceil((inc.bounding_radius_m + grow) / h_));
    std::vector<Cell> out;
    Cell c;
    c.fill(-reach);
    out.push_back(Cell{});
    for (;;) {
      Vec x;
      bool centre = true;
      for (int k = 0; k < D; ++k) {
        x[k] = c[k] * h_;
        centre = centre && c[k] == 0;
      }
      if (!centre && inc.contains(x, grow)) out.push_back(c);
      int k = 0;
      for (; k < D; ++k) {  // next offset, x fastest
        if (++c[k] <= reach) break;
        c[k] = -reach;
      }
      if (k == D) break;
    }
    return out;
  }
  bool fits(const std::vector<Cell>& mask, const Cell& at) const {
    for (const auto& o : mask) {
      Cell c;
      for (int k = 0; k < D; ++k) {
        c[k] = at[k] + o[k];
        if (c[k] < 0 || c[k] >= dims_[k]) return false;  // beyond the box counts as taken
      }
      if (taken_[index(c)]) return false;
    }
    return true;
  }
  // Cells whose centres lie outside the specimen's outline are taken, as those beyond the box.
  void mark_outside(const SpecimenShape& outline) {
    if (outline.kind == SpecimenShape::Kind::box) return;
    mark_where([&](const Vec& x) { return !outline.contains(x); });
  }
  // Cells whose centres lie in a region taken before (grown by `grow` and the cell's slack).
  void mark_taken(const TakenRegion<D>& taken, double grow) {
    mark_where([&](const Vec& x) { return taken(x, grow + slack()); });
  }
  void mark(const std::vector<Cell>& mask, const Cell& at) {
    for (const auto& o : mask) {
      Cell c;
      for (int k = 0; k < D; ++k) c[k] = at[k] + o[k];
      taken_[index(c)] = 1;  // fits() checked that every cell is in the box
    }
  }

 private:
  // Every cell whose centre `inside` holds is taken.
  template <class Inside>
  void mark_where(const Inside& inside) {
    Cell c{};
    for (std::size_t idx = 0; idx < taken_.size(); ++idx) {
      std::size_t rest = idx;
      for (int k = 0; k < D; ++k) {
        c[k] = static_cast<int>(rest % static_cast<std::size_t>(dims_[k]));
        rest /= static_cast<std::size_t>(dims_[k]);
      }
      if (!taken_[idx] && inside(centre_of(c))) taken_[idx] = 1;
    }
  }
  std::size_t index(const Cell& c) const {
    std::size_t idx = 0, stride = 1;
    for (int k = 0; k < D; ++k) {
      idx += stride * static_cast<std::size_t>(c[k]);
      stride *= static_cast<std::size_t>(dims_[k]);
    }
    return idx;
  }

  Cell dims_{};
  double h_ = 1.0;
  std::vector<std::uint8_t> taken_;
};

}  // namespace

template <int D>
Mesostructure<D> place_mesostructure(const MesostructureSpec& spec, const TakenRegion<D>& taken) {
  using Vec = typename Dim<D>::Vec;
  if (static_cast<int>(spec.box_m.size()) != D) throw std::invalid_argument("mesostructure box needs one size per axis");
  Mesostructure<D> out;
  std::mt19937_64 rng(spec.seed * 0x9E3779B97F4A7C15ull + 17);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  double box_measure = 1.0;
  for (double s : spec.box_m) box_measure *= s;
  if (!spec.outline.box_m.empty()) box_measure = spec.outline.measure();

  // Raster fine against the smallest inclusion (1/12 of its diameter in 2D, 1/8 in 3D), coarsened if
  // it would exceed 5e7 cells.
  double d_small = INFINITY;
  if (spec.grading && spec.aggregate_fraction > 0.0) d_small = spec.grading->d_min_m();
  if (spec.pore_fraction > 0.0) d_small = std::min(d_small, spec.pore_d_min_m);
  if (!std::isfinite(d_small)) return out;
  double h = d_small / (D == 2 ? 12.0 : 8.0);
  auto cells = [&](double hh) {
    double c = 1.0;
    for (double s : spec.box_m) c *= std::ceil(s / hh);
    return c;
  };
  while (cells(h) > 5e7) h *= 1.2;
  OccupancyRaster<D> raster(spec.box_m, h);
  if (!spec.outline.box_m.empty()) raster.mark_outside(spec.outline);
  const double half_gap = 0.5 * spec.min_gap_m;
  if (taken) raster.mark_taken(taken, half_gap);

  // One shape and orientation per inclusion, tried at `attempts` random cell centres.
  auto place = [&](double d, const InclusionShapeSpec& shape, std::vector<Inclusion<D>>& into) {
    Inclusion<D> inc = make_inclusion<D>(shape, d, Vec::Zero(), rng);
    const auto mask = raster.mask(inc, half_gap);
    for (int a = 0; a < spec.attempts; ++a) {
      typename OccupancyRaster<D>::Cell at;
      for (int k = 0; k < D; ++k)
        at[k] = std::min(raster.dims()[k] - 1, static_cast<int>(uni(rng) * raster.dims()[k]));
      if (raster.fits(mask, at)) {
        raster.mark(mask, at);
        inc.centre = raster.centre_of(at);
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
  using Vec = typename Dim<D>::Vec;
  const std::size_t n = p.size();
  PhaseAssignment rep;
  rep.spheres_per_aggregate.assign(meso.aggregates.size(), 0);
  if (n == 0) return rep;
  std::vector<std::uint8_t> in_pore(n, 0);
  // Candidates from a cell grid: only the spheres of the cells overlapping an inclusion's bounding
  // cube are tested, so the cost follows the inclusions' volume, not their count times the specimen's.
  double r_max = 0.0;
  for (const double r : p.radius) r_max = std::max(r_max, r);
  CellList<D> cells;
  cells.build(p.position, 2.0 * r_max);
  auto for_candidates = [&](const Inclusion<D>& inc, auto&& f) {
    const Vec reach = Vec::Constant(inc.bounding_radius_m);
    cells.for_each_in_box(Vec(inc.centre - reach), Vec(inc.centre + reach), [&](std::int32_t j) {
      const auto i = static_cast<std::size_t>(j);
      if ((p.position[i] - inc.centre).squaredNorm() <= inc.bounding_radius_m * inc.bounding_radius_m &&
          inc.contains(p.position[i]))
        f(i);
    });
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
  p.take(kept);
  std::iota(p.id.begin(), p.id.end(), 0);
  return rep;
}

template Mesostructure<2> place_mesostructure<2>(const MesostructureSpec&, const TakenRegion<2>&);
template Mesostructure<3> place_mesostructure<3>(const MesostructureSpec&, const TakenRegion<3>&);
template PhaseAssignment assign_mesostructure<2>(const Mesostructure<2>&, std::uint8_t, ParticleStore<2>&);
template PhaseAssignment assign_mesostructure<3>(const Mesostructure<3>&, std::uint8_t, ParticleStore<3>&);

}  // namespace kolsky
