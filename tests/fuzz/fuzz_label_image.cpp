// Labelled images: any bytes read as a PNG, a PGM, a NRRD and an HDF5 label volume (the reader
// chooses by extension, as `[mesostructure.image] file` does).
#include "fuzz_input.hpp"
#include "io/input_error.hpp"
#include "specimen/label_image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The first byte picks the format, so that one corpus grows inputs for all four.
  if (size == 0) return 0;
  static const char* const kinds[] = {"png", "pgm", "nrrd", "h5"};
  const std::string ext = kinds[data[0] % 4];
  const std::string path = kolsky::fuzz::as_file(data + 1, size - 1, "labels." + ext);
  try {
    (void)kolsky::read_label_image(path, ext == "h5" ? "labels" : "");
  } catch (const kolsky::InputError&) {
  }
  return 0;
}
