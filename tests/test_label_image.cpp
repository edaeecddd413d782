// Labelled images and voxel volumes (micro-CT imports): every format reads back what was
// written, in the right orientation; the shipped image reproduces the generated mesostructure it was
// made from; bad images stop with a message naming the file and the problem, exit status 2.
#include <hdf5.h>
#include <png.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "specimen/image_mesostructure.hpp"
#include "io/scene_reader.hpp"
#include "run/scene_run.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

std::string temp_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "kolsky-tests";
  std::filesystem::create_directories(dir);
  return (dir / (std::to_string(::getpid()) + "-" + name)).string();
}

void write_bytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// 3 x 2 image as a viewer shows it: top row 0 1 2, bottom row 3 4 5.
void check_three_by_two(const LabelImage& img) {
  REQUIRE(img.nx == 3);
  REQUIRE(img.ny == 2);
  CHECK(img.at(0, 1) == 0);  // top-left: j = ny - 1 (y up)
  CHECK(img.at(2, 1) == 2);
  CHECK(img.at(0, 0) == 3);  // bottom-left
  CHECK(img.at(2, 0) == 5);
}

std::string image_scene(const std::string& image, const std::string& extra_image_keys = "",
                        const std::string& size = "") {
  return "dimension = 2\nseed = 11\n[concrete]\naggregate_factor = 2\n[particles]\nsource = \"generate\"\n"
         "coordination = 4.6\n[particles.generate]\n" + size + "r_min = \"0.3 mm\"\nr_max = \"0.6 mm\"\nphase = \"mortar\"\n"
         "[mesostructure.image]\nfile = \"" + image + "\"\npixel_size = \"0.2 mm\"\n" + extra_image_keys +
         "[platen]\nstrain_rate = \"10 1/s\"\n[stop]\nstrain = 0.001\n";
}

std::string shipped_image() { return std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d-labels.png"; }

}  // namespace

TEST_CASE("label images read back in every format, top row first in the file, y up inside", "[image]") {
  SECTION("PGM, text (P2) and binary 8 and 16 bit (P5)") {
    const auto p2 = temp_file("a.pgm");
    write_bytes(p2, "P2\n# a comment\n3 2\n255\n0 1 2\n3 4 5\n");
    check_three_by_two(read_label_image(p2));
    const auto p5 = temp_file("b.pgm");
    write_bytes(p5, std::string("P5 3 2 255\n") + std::string("\x00\x01\x02\x03\x04\x05", 6));
    check_three_by_two(read_label_image(p5));
    const auto p16 = temp_file("c.pgm");  // 16 bit big-endian; label 258 = 0x0102
    write_bytes(p16, std::string("P5\n3 2\n65535\n") + std::string("\x00\x00\x00\x01\x01\x02\x00\x03\x00\x04\x00\x05", 12));
    const auto img = read_label_image(p16);
    CHECK(img.at(2, 1) == 258);
  }
  SECTION("PNG and NRRD round trips, 16 bit") {
    LabelImage img;
    img.nx = 3;
    img.ny = 2;
    img.labels = {3, 4, 5, 0, 1, 2};  // j = 0 (bottom) first
    img.labels[5] = 4000;
    const auto png = temp_file("r.png");
    write_label_png(img, png);
    const auto back = read_label_image(png);
    CHECK(back.labels == img.labels);
    LabelImage vol;
    vol.nx = 4;
    vol.ny = 3;
    vol.nz = 2;
    vol.spacing_m = 0.25e-3;
    for (int k = 0; k < 24; ++k) vol.labels.push_back(static_cast<std::uint16_t>(k * 1000));
    const auto nrrd = temp_file("v.nrrd");
    write_label_nrrd(vol, nrrd);
    const auto vb = read_label_image(nrrd);
    CHECK(vb.nz == 2);
    CHECK(vb.labels == vol.labels);
    REQUIRE(vb.spacing_m);
    CHECK(*vb.spacing_m == Approx(0.25e-3));
  }
  SECTION("HDF5, an integer dataset [nz][ny][nx]") {
    const auto h5 = temp_file("v.h5");
    hid_t f = H5Fcreate(h5.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t dims[3] = {2, 3, 4};
    hid_t space = H5Screate_simple(3, dims, nullptr);
    hid_t d = H5Dcreate2(f, "/labels", H5T_STD_U8LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    std::vector<unsigned char> v(24);
    for (int k = 0; k < 24; ++k) v[k] = static_cast<unsigned char>(k);
    H5Dwrite(d, H5T_NATIVE_UCHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Dclose(d);
    H5Sclose(space);
    H5Fclose(f);
    const auto img = read_label_image(h5, "/labels");
    CHECK(img.nx == 4);
    CHECK(img.ny == 3);
    CHECK(img.nz == 2);
    CHECK(img.at(1, 2, 1) == 1 + 4 * (2 + 3 * 1));  // x fastest
  }
}

TEST_CASE("bad images: truncated, wrong depth or colour, unknown label, size mismatch", "[image][input]") {
  auto expect_error = [](const std::string& path, const std::vector<std::string>& words, const std::string& dataset = "") {
    INFO(path);
    try {
      read_label_image(path, dataset);
      FAIL("no error for a bad image");
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK_THAT(e.what(), Catch::StartsWith(path + ":"));
      for (const auto& w : words) CHECK_THAT(e.what(), Catch::Contains(w));
    }
  };
  const auto pgm = temp_file("t.pgm");
  write_bytes(pgm, std::string("P5 3 2 255\n") + std::string("\x00\x01\x02", 3));
  expect_error(pgm, {"truncated", "6 bytes", "found 3"});
  write_bytes(pgm, "P2\n3 2\n70000\n0 1 2 3 4 5\n");
  expect_error(pgm, {"depth", "65535", "70000"});
  write_bytes(pgm, "P6\n3 2\n255\n");
  expect_error(pgm, {"grayscale", "P6 (a colour PPM)"});
  // Too short to hold 6 values at all (refused before the pixels are allocated), and long enough
  // but with 4 of them.
  write_bytes(pgm, "P2\n3 2\n255\n0 1 2 3\n");
  expect_error(pgm, {"truncated", "6 pixel values", "room for at most 5"});
  write_bytes(pgm, "P2\n3 2\n255\n0 1 2 3          \n");
  expect_error(pgm, {"truncated", "6 pixel values", "found 4"});

  const auto png = temp_file("t.png");
  const std::string full = read_bytes(shipped_image());
  write_bytes(png, full.substr(0, full.size() / 2));
  expect_error(png, {"truncated or corrupt PNG"});
  // An RGB picture is not a label image.
  {
    FILE* f = std::fopen(png.c_str(), "wb");
    png_structp w = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(w);
    REQUIRE(setjmp(png_jmpbuf(w)) == 0);
    png_init_io(w, f);
    png_set_IHDR(w, info, 2, 1, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(w, info);
    unsigned char row[6] = {255, 0, 0, 0, 255, 0};
    png_write_row(w, row);
    png_write_end(w, nullptr);
    png_destroy_write_struct(&w, &info);
    std::fclose(f);
  }
  expect_error(png, {"wrong colour type", "RGB colour"});

  const auto nrrd = temp_file("t.nrrd");
  write_bytes(nrrd, "NRRD0004\ntype: uint16\ndimension: 3\nsizes: 2 2 2\nendian: little\nencoding: raw\n\n" + std::string(10, '\0'));
  expect_error(nrrd, {"truncated", "16 bytes", "found 10"});
  write_bytes(nrrd, "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n");
  expect_error(nrrd, {"uint8 or uint16", "float"});
  write_bytes(nrrd, "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: gzip\n\n");
  expect_error(nrrd, {"encoding", "gzip"});
  const auto h5 = temp_file("t.h5");
  H5Fclose(H5Fcreate(h5.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  expect_error(h5, {"no dataset \"/labels\""}, "/labels");
  {
    // A chunked 1000^3 dataset that was created and never written: a few KB that claim a gigabyte
    // of labels, refused before they are allocated.
    hid_t f = H5Fcreate(h5.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t dims[3] = {1000, 1000, 1000}, chunk[3] = {100, 100, 100};
    hid_t space = H5Screate_simple(3, dims, nullptr);
    hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(plist, 3, chunk);
    H5Dclose(H5Dcreate2(f, "/labels", H5T_STD_U8LE, space, H5P_DEFAULT, plist, H5P_DEFAULT));
    H5Pclose(plist);
    H5Sclose(space);
    H5Fclose(f);
  }
  expect_error(h5, {"1000 x 1000 x 1000 labels, but only 0 bytes stored"}, "/labels");

  // Through a scene: exit status 2, the message names the image and the pixel or the key, no output.
  auto expect_scene_error = [](const std::string& text, const std::vector<std::string>& words) {
    const auto out = test::temp_dir("badimage");
    const auto r = test::run_kolsky(test::write_scene(text, "badimage"), out);
    INFO(r.err);
    CHECK(r.status == 2);
    for (const auto& w : words) CHECK_THAT(r.err, Catch::Contains(w));
    CHECK_FALSE(std::filesystem::exists(out));
  };
  write_bytes(pgm, "P2\n3 2\n255\n0 1 2\n3 0 7\n");
  expect_scene_error(image_scene(pgm, "labels.aggregate = [2, 5]\n"),
                     {pgm, "pixel (column 2, row 1 from the top) has label 7", "aggregate 2 to 5", "mesostructure.image.labels"});
  expect_scene_error(image_scene(shipped_image(), "", "size = [\"40 mm\", \"50 mm\"]\n"),
                     {"'particles.generate.size'", "image size mismatch", "50 x 50 mm (250 x 250 pixels of 0.2 mm)"});
  std::string three_d = image_scene(shipped_image());
  three_d.replace(0, 13, "dimension = 3");
  expect_scene_error(three_d, {"'mesostructure.image.file'", "a 3D voxel volume", "found a 2D image"});
}

TEST_CASE("the shipped labelled image reproduces the generated mesostructure it was written from", "[image][concrete]") {
  // small-2d-labels.png is small-2d.toml's mesostructure at 0.2 mm pixels (kolsky mesostructure);
  // image-2d.toml imports it into the same packing. A sphere can differ only where the boundary
  // passes through its pixel's neighbourhood; the share expected to differ is about perimeter x h/4 /
  // area = 90 aggregates x 14 mm x 0.05 mm / 2500 mm^2 = 2.5 %.
  const auto gen = parse_scene(std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml");
  const auto imp = parse_scene(std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/image-2d.toml");
  SceneRun<2> a(gen), b(imp);
  CHECK(b.specimen.aggregates == a.specimen.aggregates);
  CHECK(b.specimen.aggregate_fraction_placed == Approx(a.specimen.aggregate_fraction_placed).margin(0.005));
  // The same packing in both: match the spheres by position (the slots may differ where a sphere
  // near a pore's edge was removed in one and not the other).
  struct Sphere {
    double x, y;
    int phase, clump;
  };
  auto spheres = [](const ParticleStore<2>& P) {
    std::vector<Sphere> v;
    for (std::size_t i = 0; i < P.size(); ++i) v.push_back({P.position[i].x(), P.position[i].y(), P.phase[i], P.clump[i]});
    std::sort(v.begin(), v.end(), [](const Sphere& p, const Sphere& q) { return p.x != q.x ? p.x < q.x : p.y < q.y; });
    return v;
  };
  const auto A = spheres(a.sim.particles), B = spheres(b.sim.particles);
  const auto img = read_label_image(shipped_image());
  const double h = 0.2e-3;
  // A sphere that differs must have the label it has in the generated specimen next to its pixel.
  auto near_label = [&](double x, double y, std::uint16_t want) {
    const int ci = static_cast<int>(x / h), cj = static_cast<int>(y / h);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if (img.at(std::clamp(ci + di, 0, img.nx - 1), std::clamp(cj + dj, 0, img.ny - 1)) == want) return true;
    return false;
  };
  std::size_t same = 0, differ = 0;
  for (std::size_t i = 0, j = 0; i < A.size() || j < B.size();) {
    const bool both = i < A.size() && j < B.size() && A[i].x == B[j].x && A[i].y == B[j].y;
    if (both) {
      if (A[i].phase == B[j].phase && A[i].clump == B[j].clump) {
        ++same;
      } else {
        ++differ;
        CHECK(near_label(A[i].x, A[i].y, A[i].clump >= 0 ? static_cast<std::uint16_t>(2 + A[i].clump) : 0));
      }
      ++i;
      ++j;
    } else if (j >= B.size() || (i < A.size() && (A[i].x < B[j].x || (A[i].x == B[j].x && A[i].y < B[j].y)))) {
      ++differ;  // kept in the generated specimen, removed by a pore pixel of the image
      CHECK(near_label(A[i].x, A[i].y, 1));
      ++i;
    } else {
      ++differ;  // removed by a generated pore, kept by the image: a non-pore pixel next to a pore
      CHECK(near_label(B[j].x, B[j].y, 1));
      ++j;
    }
  }
  const double share = static_cast<double>(differ) / static_cast<double>(same + differ);
  INFO("spheres with another phase, aggregate or presence: " << differ << " of " << same + differ << " (measured 62 of 2,970)");
  CHECK(share < 0.035);
}

TEST_CASE("a 3D voxel volume becomes the aggregates of a 3D specimen", "[image][concrete]") {
  // Two aggregate labels in halves of a 4 x 4 x 4 mm cube, a pore slab: the spheres take the label
  // under their centres.
  LabelImage vol;
  vol.nx = vol.ny = vol.nz = 8;
  vol.spacing_m = 0.5e-3;
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) vol.labels.push_back(k == 7 ? 1 : i < 3 ? 0 : j < 4 ? 10 : 20);
  const auto nrrd = temp_file("cube.nrrd");
  write_label_nrrd(vol, nrrd);
  const std::string text = "dimension = 3\nseed = 2\n[concrete]\naggregate_factor = 5\n[particles]\nsource = \"generate\"\n"
                           "coordination = 5\n[particles.generate]\nr_min = \"0.2 mm\"\nr_max = \"0.3 mm\"\nphase = \"mortar\"\n"
                           "[mesostructure.image]\nfile = \"" + nrrd + "\"\n[stop]\nsteps = 1\n";
  const auto scene = parse_scene(test::write_scene(text, "cube"));
  SceneRun<3> run(scene);
  const auto& P = run.sim.particles;
  CHECK(run.specimen.aggregates == 2);
  REQUIRE(P.size() > 100);
  const int agg = run.sim.interfaces.phase_index("aggregate");
  for (std::size_t s = 0; s < P.size(); ++s) {
    const auto& x = P.position[s];
    CHECK(x.z() < 3.5e-3);  // none left in the pore slab
    const int expected_clump = x.x() < 1.5e-3 ? -1 : x.y() < 2e-3 ? 0 : 1;
    CHECK(P.clump[s] == expected_clump);
    CHECK((P.phase[s] == agg) == (expected_clump >= 0));
  }
}
