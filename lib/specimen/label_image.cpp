#include "label_image.hpp"

#include <sys/stat.h>

#include <hdf5.h>
#include <png.h>

#include <algorithm>
#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "io/checked_number.hpp"
#include "io/input_error.hpp"
#include "io/input_file.hpp"

namespace kolsky {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw InputError(path + ": " + what); }

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string e = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the image");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Images store the top row first; LabelImage keeps j = 0 at the bottom.
void flip_rows(LabelImage& img) {
  for (int j = 0; j < img.ny / 2; ++j)
    std::swap_ranges(img.labels.begin() + static_cast<long>(img.index(0, j)),
                     img.labels.begin() + static_cast<long>(img.index(0, j) + img.nx),
                     img.labels.begin() + static_cast<long>(img.index(0, img.ny - 1 - j)));
}

// Sizes from a header: each side positive and below 2^24 (an int, and a pixel count that cannot
// wrap), and at most 4 Gi voxels in all, checked before anything is allocated.
void check_size(const std::string& path, long long nx, long long ny, long long nz) {
  const std::string sizes = std::to_string(nx) + " x " + std::to_string(ny) + " x " + std::to_string(nz);
  constexpr long long kMaxSide = 1LL << 24, kMaxVoxels = 4LL << 30;
  if (nx <= 0 || ny <= 0 || nz <= 0) fail(path, "expected positive image sizes, found " + sizes);
  if (nx > kMaxSide || ny > kMaxSide || nz > kMaxSide)
    fail(path, "expected image sizes of at most " + std::to_string(kMaxSide) + " per side, found " + sizes);
  if (nx * ny > kMaxVoxels / nz)  // no overflow: each factor is below 2^24
    fail(path, "expected at most " + std::to_string(kMaxVoxels) + " voxels (4 Gi), found " + sizes);
}

}  // namespace

std::string LabelImage::where(std::size_t idx) const {
  const int i = static_cast<int>(idx % nx), j = static_cast<int>((idx / nx) % ny), k = static_cast<int>(idx / (static_cast<std::size_t>(nx) * ny));
  std::ostringstream o;
  if (nz > 1) o << "voxel (x " << i << ", y " << j << ", z " << k << ")";
  else o << "pixel (column " << i << ", row " << ny - 1 - j << " from the top)";
  return o.str();
}

// ---------------------------------------------------------------------------------------------
// PGM

LabelImage read_label_pgm(const std::string& path) {
  const std::string data = read_all(path);
  std::size_t at = 0;
  // Header tokens: magic, width, height, maxval, separated by whitespace, with # comments.
  auto token = [&]() -> std::string {
    for (;;) {
      while (at < data.size() && std::isspace(static_cast<unsigned char>(data[at]))) ++at;
      if (at < data.size() && data[at] == '#') {
        while (at < data.size() && data[at] != '\n') ++at;
        continue;
      }
      break;
    }
    const std::size_t b = at;
    while (at < data.size() && !std::isspace(static_cast<unsigned char>(data[at])) && data[at] != '#') ++at;
    return data.substr(b, at - b);
  };
  const std::string magic = token();
  if (magic != "P5" && magic != "P2") {
    std::string found = magic;  // appended step by step: GCC 12 warns falsely on "x" + string here
    if (magic == "P6" || magic == "P3") found.append(" (a colour PPM)");
    else if (magic == "P4" || magic == "P1") found.append(" (a bitmap PBM)");
    else found = std::string(1, '"').append(magic.substr(0, 8)).append(1, '"');
    fail(path, "expected a grayscale PGM label image (magic P5 or P2), found " + found);
  }
  auto number = [&](const char* what) {
    const std::string t = token();
    const auto v = parse_integer(t);
    if (!v) fail(path, std::string("PGM header: expected the ") + what + " (an integer), found \"" + t.substr(0, 24) + "\"");
    return static_cast<long long>(*v);
  };
  const long long w = number("width"), h = number("height"), maxval = number("maximum value");
  check_size(path, w, h, 1);
  if (maxval < 1 || maxval > 65535)
    fail(path, "PGM depth: expected a maximum value of 1 to 65535 (8 or 16 bit), found " + std::to_string(maxval));
  LabelImage img;
  img.path = path;
  img.nx = static_cast<int>(w);
  img.ny = static_cast<int>(h);
  const std::size_t n = static_cast<std::size_t>(w * h);
  if (magic == "P5") {
    ++at;  // the single whitespace after maxval
    const std::size_t bytes = maxval < 256 ? 1 : 2;
    if (data.size() < at + n * bytes)
      fail(path, "truncated: expected " + std::to_string(n * bytes) + " bytes of pixel data (" + std::to_string(w) + " x " +
                     std::to_string(h) + " x " + std::to_string(bytes) + "), found " +
                     std::to_string(data.size() > at ? data.size() - at : 0));
    img.labels.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
      const auto* b = reinterpret_cast<const unsigned char*>(data.data() + at + p * bytes);
      img.labels[p] = bytes == 1 ? b[0] : static_cast<std::uint16_t>(b[0] << 8 | b[1]);  // big-endian
    }
  } else {
    // Each value takes a digit and a separator: a header claiming more than the text holds is
    // refused before the pixels are allocated.
    const std::size_t room = data.size() > at ? (data.size() - at + 1) / 2 : 0;
    if (n > room)
      fail(path, "truncated: expected " + std::to_string(n) + " pixel values (" + std::to_string(w) + " x " + std::to_string(h) +
                     "), the file has room for at most " + std::to_string(room));
    img.labels.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
      const std::string t = token();
      if (t.empty())
        fail(path, "truncated: expected " + std::to_string(n) + " pixel values, found " + std::to_string(p));
      char* end = nullptr;
      const long v = std::strtol(t.c_str(), &end, 10);
      if (*end != '\0' || v < 0 || v > maxval)
        fail(path, "pixel " + std::to_string(p) + ": expected an integer 0 to " + std::to_string(maxval) + ", found \"" + t + "\"");
      img.labels[p] = static_cast<std::uint16_t>(v);
    }
  }
  flip_rows(img);
  return img;
}

// ---------------------------------------------------------------------------------------------
// PNG (libpng; errors come back through setjmp, as libpng documents)

namespace {

struct PngError {
  char message[256] = "unknown libpng error";
};

void png_error_to_jump(png_structp png, png_const_charp msg) {
  auto* e = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(e->message, sizeof e->message, "%s", msg);
  png_longjmp(png, 1);
}
void png_warning_ignored(png_structp, png_const_charp) {}

}  // namespace

namespace {

// What the setjmp functions below fill in. It lives in the caller's frame, so what they write
// through the pointer survives a longjmp (only their own locals would not); no object with a
// destructor is created between setjmp and a possible longjmp.
struct PngContext {
  PngError err;
  png_uint_32 width = 0, height = 0;
  int depth = 0, colour = 0;
  bool labels_type = false;  // grayscale or palette
  char refusal[256] = "";    // a header refused before any pixel is allocated
  std::vector<unsigned char> buffer;
  std::vector<png_bytep> rows;
};

bool png_read_labels(png_structp png, png_infop info, FILE* f, PngContext* c) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_sig_bytes(png, 8);
  png_init_io(png, f);
  png_read_info(png, info);
  c->width = png_get_image_width(png, info);
  c->height = png_get_image_height(png, info);
  c->depth = png_get_bit_depth(png, info);
  c->colour = png_get_color_type(png, info);
  c->labels_type = c->colour == PNG_COLOR_TYPE_GRAY || c->colour == PNG_COLOR_TYPE_PALETTE;
  if (!c->labels_type) return true;
  if (c->depth < 8) png_set_packing(png);  // one byte per pixel, values unchanged (not scaled)
  if (c->depth == 16) png_set_swap(png);   // host (little-endian) order
  png_read_update_info(png, info);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  // Deflate packs at most 1032 bytes into one: a header whose pixels could not fit in this file is
  // refused before a buffer for them is allocated (a few bytes must not claim gigabytes).
  struct stat st {};
  const double raw = (static_cast<double>(row_bytes) + 1.0) * c->height;
  if (fstat(fileno(f), &st) == 0 && raw > 1032.0 * static_cast<double>(st.st_size) + 4096.0) {
    std::snprintf(c->refusal, sizeof c->refusal,
                  "truncated: a %u x %u image needs at least %.0f bytes of compressed pixel data, the file has %lld bytes",
                  static_cast<unsigned>(c->width), static_cast<unsigned>(c->height), raw / 1032.0, static_cast<long long>(st.st_size));
    return false;
  }
  c->buffer.resize(row_bytes * c->height);
  c->rows.resize(c->height);
  for (png_uint_32 y = 0; y < c->height; ++y) c->rows[y] = c->buffer.data() + y * row_bytes;
  png_read_image(png, c->rows.data());
  png_read_end(png, nullptr);
  return true;
}

bool png_write_labels(png_structp png, png_infop info, FILE* f, const LabelImage* image, std::uint16_t* row) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_set_IHDR(png, info, image->nx, image->ny, 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_swap(png);
  for (int y = 0; y < image->ny; ++y) {
    const int j = image->ny - 1 - y;  // top row first
    for (int i = 0; i < image->nx; ++i) row[i] = image->at(i, j);
    png_write_row(png, reinterpret_cast<png_const_bytep>(row));
  }
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

LabelImage read_label_png(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) fail(path, "cannot open the image");
  unsigned char sig[8] = {};
  if (std::fread(sig, 1, 8, f) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
    std::fclose(f);
    fail(path, "not a PNG file (the signature is missing)");
  }
  PngContext c;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &c.err, png_error_to_jump, png_warning_ignored);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  const bool started = png && info;
  const bool ok = started && png_read_labels(png, info, f, &c);
  png_destroy_read_struct(png ? &png : nullptr, info ? &info : nullptr, nullptr);  // sets them to null
  std::fclose(f);
  if (!started) fail(path, "libpng could not start");
  if (c.refusal[0]) fail(path, c.refusal);
  if (!ok) fail(path, std::string("truncated or corrupt PNG (libpng: ") + c.err.message + ")");
  if (!c.labels_type) {
    const char* name = c.colour == PNG_COLOR_TYPE_RGB          ? "RGB colour"
                       : c.colour == PNG_COLOR_TYPE_RGB_ALPHA  ? "RGBA colour"
                       : c.colour == PNG_COLOR_TYPE_GRAY_ALPHA ? "grayscale with alpha"
                                                               : "an unknown colour type";
    fail(path, std::string("wrong colour type: expected a grayscale or indexed (palette) label image, found ") + name +
                   " (" + std::to_string(c.depth) + " bit)");
  }
  check_size(path, c.width, c.height, 1);
  LabelImage img;
  img.path = path;
  img.nx = static_cast<int>(c.width);
  img.ny = static_cast<int>(c.height);
  img.labels.resize(static_cast<std::size_t>(c.width) * c.height);
  for (png_uint_32 y = 0; y < c.height; ++y)
    for (png_uint_32 x = 0; x < c.width; ++x)
      img.labels[static_cast<std::size_t>(y) * c.width + x] =
          c.depth == 16 ? reinterpret_cast<const std::uint16_t*>(c.rows[y])[x] : c.rows[y][x];
  flip_rows(img);
  return img;
}

void write_label_png(const LabelImage& image, const std::string& path) {
  if (image.nz != 1) throw std::invalid_argument("write_label_png: a 2D image only");
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot write");
  PngError err;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, png_error_to_jump, png_warning_ignored);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  std::vector<std::uint16_t> row(static_cast<std::size_t>(image.nx));
  const bool ok = png && info && png_write_labels(png, info, f, &image, row.data());
  png_destroy_write_struct(png ? &png : nullptr, info ? &info : nullptr);
  std::fclose(f);
  if (!ok) throw std::runtime_error(path + ": writing the PNG failed (libpng: " + err.message + ")");
}

// ---------------------------------------------------------------------------------------------
// HDF5

LabelImage read_label_hdf5(const std::string& path, const std::string& dataset) {
  if (dataset.empty()) fail(path, "an HDF5 label volume needs the dataset name (mesostructure.image.dataset)");
  H5E_auto2_t old_func;
  void* old_data;
  H5Eget_auto2(H5E_DEFAULT, &old_func, &old_data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // our messages, not the library's stack dump
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  std::string problem;
  LabelImage img;
  img.path = path;
  if (file < 0) {
    problem = "cannot open as HDF5";
  } else {
    hid_t d = H5Dopen2(file, dataset.c_str(), H5P_DEFAULT);
    if (d < 0) {
      problem = "no dataset \"" + dataset + "\"";
    } else {
      hid_t type = H5Dget_type(d), space = H5Dget_space(d);
      const int rank = H5Sget_simple_extent_ndims(space);
      hsize_t dims[3] = {1, 1, 1};
      if (H5Tget_class(type) != H5T_INTEGER) {
        problem = "dataset \"" + dataset + "\": expected integer labels, found a non-integer type";
      } else if (rank != 2 && rank != 3) {
        problem = "dataset \"" + dataset + "\": expected rank 2 [ny][nx] or 3 [nz][ny][nx], found rank " + std::to_string(rank);
      } else {
        H5Sget_simple_extent_dims(space, dims, nullptr);
        const long long nz = rank == 3 ? static_cast<long long>(dims[0]) : 1;
        const long long ny = static_cast<long long>(dims[rank - 2]), nx = static_cast<long long>(dims[rank - 1]);
        check_size(path, nx, ny, nz);
        // Deflate packs at most 1032 bytes into one: a dataset that stores less than its voxels
        // could hold (never written, or truncated) is refused before they are allocated.
        const double raw = static_cast<double>(nx) * static_cast<double>(ny) * static_cast<double>(nz) *
                           static_cast<double>(H5Tget_size(type));
        const hsize_t stored = H5Dget_storage_size(d);
        std::vector<long long> v;
        if (stored == 0 || raw > 1032.0 * static_cast<double>(stored) + 4096.0)
          problem = "dataset \"" + dataset + "\": " + std::to_string(nx) + " x " + std::to_string(ny) + " x " + std::to_string(nz) +
                    " labels, but only " + std::to_string(stored) + " bytes stored (never written, or truncated)";
        else
          v.resize(static_cast<std::size_t>(nx * ny * nz));
        if (!problem.empty()) {
        } else if (H5Dread(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
          problem = "dataset \"" + dataset + "\": reading failed (truncated file?)";
        } else {
          img.nx = static_cast<int>(nx);
          img.ny = static_cast<int>(ny);
          img.nz = static_cast<int>(nz);
          img.labels.resize(v.size());
          for (std::size_t p = 0; p < v.size(); ++p) {
            if (v[p] < 0 || v[p] > 65535) {
              problem = "dataset \"" + dataset + "\": labels must be 0 to 65535, found " + std::to_string(v[p]) + " at " +
                        img.where(p);
              break;
            }
            img.labels[p] = static_cast<std::uint16_t>(v[p]);
          }
          // Rank 2 is an image stored top row first, as the PNG and PGM readers assume.
          if (problem.empty() && rank == 2) flip_rows(img);
        }
      }
      H5Tclose(type);
      H5Sclose(space);
      H5Dclose(d);
    }
    H5Fclose(file);
  }
  H5Eset_auto2(H5E_DEFAULT, old_func, old_data);
  if (!problem.empty()) fail(path, problem);
  return img;
}

// ---------------------------------------------------------------------------------------------
// NRRD, attached header, raw encoding

LabelImage read_label_nrrd(const std::string& path) {
  const std::string data = read_all(path);
  if (data.compare(0, 4, "NRRD") != 0) fail(path, "not a NRRD file (expected the magic NRRD000x on line 1)");
  std::map<std::string, std::string> field;
  std::size_t at = data.find('\n');
  int line = 1;
  for (;;) {
    if (at == std::string::npos) fail(path, "truncated: the header has no blank line before the data");
    const std::size_t b = at + 1, e = data.find('\n', b);
    ++line;
    if (e == std::string::npos) fail(path, "truncated: the header has no blank line before the data");
    std::string l = data.substr(b, e - b);
    if (!l.empty() && l.back() == '\r') l.pop_back();
    at = e;
    if (l.empty()) break;
    if (l[0] == '#') continue;
    const auto colon = l.find(": ");
    if (colon == std::string::npos) {
      if (l.find(":=") != std::string::npos) continue;  // key/value comments
      fail(path, "line " + std::to_string(line) + ": expected \"field: value\", found \"" + l + "\"");
    }
    field[l.substr(0, colon)] = l.substr(colon + 2);
  }
  auto need = [&](const std::string& k) -> const std::string& {
    auto it = field.find(k);
    if (it == field.end()) fail(path, "NRRD header: the field \"" + k + "\" is missing");
    return it->second;
  };
  if (field.count("data file") || field.count("datafile"))
    fail(path, "NRRD header: a detached data file is not supported; save with the data attached (.nrrd, not .nhdr)");
  const std::string enc = need("encoding");
  if (enc != "raw") fail(path, "NRRD encoding: expected raw, found " + enc + " (save uncompressed)");
  const std::string type = need("type");
  std::size_t bytes = 0;
  if (type == "uchar" || type == "uint8" || type == "unsigned char" || type == "uint8_t") bytes = 1;
  else if (type == "ushort" || type == "uint16" || type == "unsigned short" || type == "uint16_t") bytes = 2;
  else fail(path, "NRRD type (depth): expected uint8 or uint16 labels, found " + type);
  const auto dim_value = parse_integer(need("dimension"));
  if (!dim_value || (*dim_value != 2 && *dim_value != 3))
    fail(path, "NRRD dimension: expected 2 or 3, found " + field["dimension"]);
  const int dim = static_cast<int>(*dim_value);
  std::istringstream sizes(need("sizes"));
  long long n[3] = {1, 1, 1};
  for (int k = 0; k < dim; ++k) {
    std::string t;
    const auto v = (sizes >> t) ? parse_integer(t) : std::nullopt;
    if (!v) fail(path, "NRRD sizes: expected " + std::to_string(dim) + " integer sizes, found \"" + field["sizes"] + "\"");
    n[k] = *v;
  }
  check_size(path, n[0], n[1], n[2]);
  bool big_endian = false;
  if (bytes == 2) {
    const std::string endian = need("endian");
    if (endian != "little" && endian != "big") fail(path, "NRRD endian: expected little or big, found " + endian);
    big_endian = endian == "big";
  }
  LabelImage img;
  img.path = path;
  img.nx = static_cast<int>(n[0]);
  img.ny = static_cast<int>(n[1]);
  img.nz = static_cast<int>(n[2]);
  if (field.count("spacings")) {
    std::istringstream sp(field["spacings"]);
    double s[3] = {0, 0, 0};
    for (int k = 0; k < dim; ++k) sp >> s[k];
    if (s[0] > 0 && s[0] == s[1] && (dim == 2 || s[1] == s[2])) img.spacing_m = s[0] * 1e-3;  // NRRD spacings in mm by convention
  }
  const std::size_t count = static_cast<std::size_t>(n[0] * n[1] * n[2]);
  const std::size_t start = at + 1;
  if (data.size() < start + count * bytes)
    fail(path, "truncated: expected " + std::to_string(count * bytes) + " bytes of voxel data (" + field["sizes"] + " x " +
                   std::to_string(bytes) + "), found " + std::to_string(data.size() - start));
  img.labels.resize(count);
  for (std::size_t p = 0; p < count; ++p) {
    const auto* b = reinterpret_cast<const unsigned char*>(data.data() + start + p * bytes);
    img.labels[p] = bytes == 1 ? b[0] : big_endian ? static_cast<std::uint16_t>(b[0] << 8 | b[1]) : static_cast<std::uint16_t>(b[1] << 8 | b[0]);
  }
  return img;
}

void write_label_nrrd(const LabelImage& image, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot write");
  const int dim = image.dimension();
  out << "NRRD0004\n# labels written by kolsky: 0 mortar, 1 pore, 2 + k aggregate k\ntype: uint16\ndimension: " << dim
      << "\nsizes: " << image.nx << " " << image.ny;
  if (dim == 3) out << " " << image.nz;
  out << "\nendian: little\nencoding: raw\n";
  if (image.spacing_m) {
    out << "spacings:";
    for (int k = 0; k < dim; ++k) out << " " << *image.spacing_m * 1e3;
    out << "\n";
  }
  out << "\n";
  for (std::uint16_t v : image.labels) {
    const char b[2] = {static_cast<char>(v & 0xff), static_cast<char>(v >> 8)};
    out.write(b, 2);
  }
  if (!out) throw std::runtime_error(path + ": writing the NRRD failed");
}

// ---------------------------------------------------------------------------------------------

LabelImage read_label_image(const std::string& path, const std::string& hdf5_dataset) {
  require_input_file(path, "a labelled image or voxel volume");
  const std::string e = lower_extension(path);
  if (e == "pgm") return read_label_pgm(path);
  if (e == "png") return read_label_png(path);
  if (e == "h5" || e == "hdf5") return read_label_hdf5(path, hdf5_dataset);
  if (e == "nrrd") return read_label_nrrd(path);
  fail(path, "unknown image format \"." + e + "\": expected .pgm, .png, .h5/.hdf5 or .nrrd");
}

}  // namespace kolsky
