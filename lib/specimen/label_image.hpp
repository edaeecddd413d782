#pragma once
// Labelled images and voxel volumes, as micro-CT segmentations come (imports). One unsigned
// label per pixel or voxel; the meaning of the labels (mortar, pore, aggregate ids) is set by the
// scene (image_mesostructure.hpp). Index (k ny + j) nx + i, with i along x, j along y and k along z;
// for 2D images j = 0 is the bottom row (y up), so the first row of the file is the top.
//
// Formats: PGM (P5 binary or P2 text, 8 or 16 bit), PNG (grayscale 1-16 bit or indexed: the palette
// index is the label; through libpng), HDF5 (an integer dataset of rank 2 [ny][nx] or 3
// [nz][ny][nx]), and NRRD with an attached header and raw encoding (the small-header raw format
// that 3D Slicer, ITK and Fiji write). Every error names the file and what is wrong with it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace kolsky {

struct LabelImage {
  std::string path;
  int nx = 0, ny = 0, nz = 1;
  std::vector<std::uint16_t> labels;
  std::optional<double> spacing_m;  // voxel size when the file states one (NRRD spacings, in mm)

  int dimension() const { return nz > 1 ? 3 : 2; }
  std::size_t index(int i, int j, int k = 0) const {
    return (static_cast<std::size_t>(k) * ny + j) * nx + i;
  }
  std::uint16_t at(int i, int j, int k = 0) const { return labels[index(i, j, k)]; }
  // Row and column as an image viewer shows them (row 0 at the top), for messages.
  std::string where(std::size_t index) const;
};

// By extension: .pgm, .png, .h5 / .hdf5 (dataset required), .nrrd. Throws InputError.
LabelImage read_label_image(const std::string& path, const std::string& hdf5_dataset = "");

LabelImage read_label_pgm(const std::string& path);
LabelImage read_label_png(const std::string& path);
LabelImage read_label_hdf5(const std::string& path, const std::string& dataset);
LabelImage read_label_nrrd(const std::string& path);

// 16-bit grayscale PNG (2D) and raw little-endian uint16 NRRD with the spacing (3D).
void write_label_png(const LabelImage& image, const std::string& path);
void write_label_nrrd(const LabelImage& image, const std::string& path);

}  // namespace kolsky
