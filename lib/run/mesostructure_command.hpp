#pragma once
// `kolsky mesostructure`: writes the mesostructure a scene generates as a labelled image (2D PNG) or
// voxel volume (3D NRRD), with the labels an image import reads (0 mortar, 1 pore, 2 + k aggregate
// k), so a generated specimen can be viewed, edited and imported back.
#include <string>

namespace kolsky {

struct MesostructureOptions {
  std::string scene_path;
  std::string output_path;  // .png (2D) or .nrrd
  std::string pixel_size;   // a length ("0.1 mm"); empty: half the smallest sphere radius
};

// Exit status: 0 written, 1 writing failed, 2 bad input.
int mesostructure_command(const MesostructureOptions& options);

}  // namespace kolsky
