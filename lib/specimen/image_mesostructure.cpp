#include "image_mesostructure.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace kolsky {

long long first_unknown_label(const LabelImage& image, const ImageLabels& labels) {
  for (std::size_t p = 0; p < image.labels.size(); ++p)
    if (!labels.known(image.labels[p])) return static_cast<long long>(p);
  return -1;
}

template <int D>
ImageAssignment assign_from_image(const ImageMesostructureSpec& spec, std::uint8_t aggregate_phase, ParticleStore<D>& p) {
  const LabelImage& img = *spec.image;
  const double h = spec.pixel_m;
  ImageAssignment rep;
  // Aggregate labels in order: clump k is the k-th distinct label.
  std::map<std::uint16_t, std::size_t> pixels_of;
  std::size_t pore_pixels = 0;
  for (auto v : img.labels) {
    if (spec.labels.is_aggregate(v)) ++pixels_of[v];
    else if (v == spec.labels.pore) ++pore_pixels;
  }
  std::map<std::uint16_t, std::int32_t> clump_of;
  std::size_t agg_pixels = 0;
  for (const auto& [label, count] : pixels_of) {
    clump_of[label] = static_cast<std::int32_t>(clump_of.size());
    agg_pixels += count;
    const double measure = static_cast<double>(count) * std::pow(h, D);
    rep.aggregate_diameter_m.push_back(D == 2 ? std::sqrt(4.0 * measure / M_PI) : std::cbrt(6.0 * measure / M_PI));
  }
  rep.aggregates = clump_of.size();
  rep.spheres_per_aggregate.assign(rep.aggregates, 0);
  const double total = static_cast<double>(img.labels.size());
  rep.aggregate_fraction = static_cast<double>(agg_pixels) / total;
  rep.pore_fraction = static_cast<double>(pore_pixels) / total;

  const int n_axis[3] = {img.nx, img.ny, img.nz};
  std::vector<std::int32_t> kept;
  for (std::size_t i = 0; i < p.size(); ++i) {
    int c[3] = {0, 0, 0};
    for (int k = 0; k < D; ++k)
      c[k] = std::clamp(static_cast<int>(std::floor(p.position[i][k] / h)), 0, n_axis[k] - 1);
    const std::uint16_t v = img.at(c[0], c[1], c[2]);
    if (v == spec.labels.pore) continue;
    if (spec.labels.is_aggregate(v)) {
      const auto k = clump_of.at(v);
      p.phase[i] = aggregate_phase;
      p.clump[i] = k;
      ++rep.spheres_per_aggregate[k];
      ++rep.aggregate_spheres;
    }
    kept.push_back(static_cast<std::int32_t>(i));
  }
  rep.removed_in_pores = p.size() - kept.size();
  p.take(kept);
  std::iota(p.id.begin(), p.id.end(), 0);
  return rep;
}

template <int D>
LabelImage rasterise_mesostructure(const Mesostructure<D>& meso, const std::vector<double>& box_m, double h) {
  using Vec = typename Dim<D>::Vec;
  LabelImage img;
  img.nx = static_cast<int>(std::ceil(box_m[0] / h - 1e-9));
  img.ny = static_cast<int>(std::ceil(box_m[1] / h - 1e-9));
  img.nz = D == 3 ? static_cast<int>(std::ceil(box_m[2] / h - 1e-9)) : 1;
  img.spacing_m = h;
  img.labels.assign(static_cast<std::size_t>(img.nx) * img.ny * img.nz, 0);
  auto paint = [&](const Inclusion<D>& inc, std::uint16_t label) {
    int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    const int n[3] = {img.nx, img.ny, img.nz};
    for (int k = 0; k < D; ++k) {
      lo[k] = std::max(0, static_cast<int>(std::floor((inc.centre[k] - inc.bounding_radius_m) / h)));
      hi[k] = std::min(n[k] - 1, static_cast<int>(std::floor((inc.centre[k] + inc.bounding_radius_m) / h)));
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          Vec x;
          x[0] = (i + 0.5) * h;
          x[1] = (j + 0.5) * h;
          if constexpr (D == 3) x[2] = (k + 0.5) * h;
          if (inc.contains(x)) img.labels[img.index(i, j, k)] = label;
        }
  };
  for (std::size_t a = 0; a < meso.aggregates.size(); ++a) paint(meso.aggregates[a], static_cast<std::uint16_t>(2 + a));
  for (const auto& pore : meso.pores) paint(pore, 1);
  return img;
}

template ImageAssignment assign_from_image<2>(const ImageMesostructureSpec&, std::uint8_t, ParticleStore<2>&);
template ImageAssignment assign_from_image<3>(const ImageMesostructureSpec&, std::uint8_t, ParticleStore<3>&);
template LabelImage rasterise_mesostructure<2>(const Mesostructure<2>&, const std::vector<double>&, double);
template LabelImage rasterise_mesostructure<3>(const Mesostructure<3>&, const std::vector<double>&, double);

}  // namespace kolsky
