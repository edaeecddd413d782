#include "mesostructure_command.hpp"

#include <iostream>

#include "specimen/image_mesostructure.hpp"
#include "scene_run.hpp"

namespace kolsky {

namespace {

template <int D>
LabelImage generate_image(const ParsedScene& scene, double pixel_m) {
  const auto& spec = *scene.engine.mesostructure;
  // Clear of the scene's bars, as build_specimen places it.
  std::vector<RibbedBar<D>> bars;
  for (const auto& b : scene.engine.reinforcement) bars.push_back(make_ribbed_bar<D>(b, scene.engine.particles.box_m));
  TakenRegion<D> taken;
  if (!bars.empty()) taken = [&bars](const typename Dim<D>::Vec& x, double g) { return near_bars<D>(bars, x, g); };
  const auto meso = place_mesostructure<D>(spec, taken);
  if (meso.aggregates.size() > 65533)
    throw InputError(scene.engine.path + ": " + std::to_string(meso.aggregates.size()) +
                     " aggregates do not fit in 16-bit labels (at most 65533)");
  std::cout << "mesostructure: " << meso.aggregates.size() << " aggregates, " << meso.pores.size() << " pores\n";
  return rasterise_mesostructure<D>(meso, spec.box_m, pixel_m);
}

}  // namespace

int mesostructure_command(const MesostructureOptions& o) {
  try {
    const auto scene = parse_scene(o.scene_path);
    const auto& e = scene.engine;
    if (!e.mesostructure)
      throw InputError(o.scene_path + ": the scene has no generated [mesostructure] (with a grading curve) to write");
    double pixel_m = 0.5 * e.particles.r_min_m;
    if (!o.pixel_size.empty()) {
      const auto v = parse_quantity(o.pixel_size, Unit::length);
      if (!v || *v <= 0.0)
        throw InputError("--pixel-size: expected a positive length such as \"0.1 mm\", found \"" + o.pixel_size + "\"");
      pixel_m = *v;
    }
    const bool png = o.output_path.size() > 4 && o.output_path.substr(o.output_path.size() - 4) == ".png";
    const bool nrrd = o.output_path.size() > 5 && o.output_path.substr(o.output_path.size() - 5) == ".nrrd";
    if (!png && !nrrd) throw InputError(o.output_path + ": expected a .png (2D) or .nrrd output file");
    if (png && e.dimension == 3) throw InputError(o.output_path + ": a 3D volume is written as .nrrd, not .png");
    const LabelImage img = e.dimension == 2 ? generate_image<2>(scene, pixel_m) : generate_image<3>(scene, pixel_m);
    try {
      if (png) write_label_png(img, o.output_path);
      else write_label_nrrd(img, o.output_path);
    } catch (const std::exception& err) {
      std::cerr << "kolsky: " << err.what() << "\n";
      return 1;
    }
    std::cout << "wrote " << o.output_path << ": " << img.nx << " x " << img.ny << (img.nz > 1 ? " x " + std::to_string(img.nz) : "")
              << " pixels of " << pixel_m * 1e3 << " mm (labels 0 mortar, 1 pore, 2 + k aggregate k)\n";
    return 0;
  } catch (const InputError& err) {
    std::cerr << "kolsky: " << err.what() << "\n";
    return 2;
  }
}

}  // namespace kolsky
