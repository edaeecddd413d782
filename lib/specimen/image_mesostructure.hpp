#pragma once
// A mesostructure from a labelled image or voxel volume (micro-CT imports). The packing
// fills the image's extent; each sphere takes the label under its centre: mortar stays mortar, pore
// removes the sphere, an aggregate label makes it an aggregate sphere of that label's clump (one
// clump per distinct label, numbered in label order; a label is one aggregate even if its pixels
// are not connected, as a segmentation names them). The other way, a generated mesostructure can
// be written as such an image (kolsky mesostructure), so the two sources can be compared.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "label_image.hpp"
#include "mesostructure.hpp"
#include "engine/particles.hpp"

namespace kolsky {

struct ImageLabels {
  std::uint16_t mortar = 0, pore = 1;
  std::uint16_t aggregate_min = 2, aggregate_max = 65535;
  bool is_aggregate(std::uint16_t v) const { return v >= aggregate_min && v <= aggregate_max && v != mortar && v != pore; }
  bool known(std::uint16_t v) const { return v == mortar || v == pore || is_aggregate(v); }
};

struct ImageMesostructureSpec {
  std::shared_ptr<const LabelImage> image;
  double pixel_m = 0.0;
  ImageLabels labels;
};

// The first label that the mapping does not know, as an index into image.labels, or -1.
long long first_unknown_label(const LabelImage& image, const ImageLabels& labels);

struct ImageAssignment {
  std::size_t aggregates = 0;                  // distinct aggregate labels in the image
  double aggregate_fraction = 0.0, pore_fraction = 0.0;  // of the pixels / voxels
  std::vector<double> aggregate_diameter_m;    // equivalent diameter of each aggregate's pixels
  std::vector<std::size_t> spheres_per_aggregate;
  std::size_t aggregate_spheres = 0, removed_in_pores = 0;
};

// The packing's box starts at the origin and spans the image (pixel_m per pixel).
template <int D>
ImageAssignment assign_from_image(const ImageMesostructureSpec& spec, std::uint8_t aggregate_phase, ParticleStore<D>& p);

// Labels 0 mortar, 1 pore, 2 + k aggregate k, sampled at pixel centres.
template <int D>
LabelImage rasterise_mesostructure(const Mesostructure<D>& meso, const std::vector<double>& box_m, double pixel_m);

}  // namespace kolsky
