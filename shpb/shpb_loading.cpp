// Registers the [shpb] section: its scene (stop condition, the bars' study knob) and the loading of
// shpb_loading.hpp.
#include "shpb_loading.hpp"

#include <cmath>

#include "run/loading_registry.hpp"

#ifndef KOLSKY_SHPB_FIGURES
#error "KOLSKY_SHPB_FIGURES must name shpb/shpb_figures.py"
#endif

namespace kolsky {

template class ShpbLoading<2>;
template class ShpbLoading<3>;

namespace {

class ShpbScene final : public LoadingScene {
 public:
  ShpbScene(SceneReader& r, const EngineScene& e) : spec_(read_shpb_scene(r, e.dimension)) {}

  Measurement measures() const override { return ShpbLoading<2>::measures(); }
  std::unique_ptr<Loading<2>> build_2d(const LoadingContext& c) const override {
    return std::make_unique<ShpbLoading<2>>(spec_, c);
  }
  std::unique_ptr<Loading<3>> build_3d(const LoadingContext& c) const override {
    return std::make_unique<ShpbLoading<3>>(spec_, c);
  }
  bool has_stop_condition() const override { return spec_.stop_strain.has_value(); }
  std::string rate_hint() const override { return "its rate is the striker's (vary shpb.striker.velocity)"; }

  std::vector<Knob> study_knobs(const StudyBase& base) const override {
    // The bars step n times per DEM step with cells c_0 dt / n. At n = 1 (Courant number 1) the
    // leapfrog bar is the exact solution of the 1D wave equation; more steps per DEM step only add
    // numerical dispersion, so n = 1 is the reference and the ladder measures what finer costs.
    Knob b{"bars", "bar steps per DEM step n (cells c_0 dt / n; n = 1 is exact)", {}, ""};
    const double courant_cell = spec_.bar.wave_speed() * base.stable_dt_s;
    if (courant_cell <= 0.0) {
      b.note = "bar wave speed or step unknown";
      return {b};
    }
    const int base_n = static_cast<int>(std::max(1.0, std::ceil(courant_cell / spec_.max_cell_m)));
    std::vector<int> ns = {4, 2, 1};
    if (std::find(ns.begin(), ns.end(), base_n) == ns.end()) ns.push_back(base_n);
    std::sort(ns.rbegin(), ns.rend());
    for (int n : ns)
      b.values.push_back({std::to_string(n),
                          n == base_n ? std::vector<std::string>{}
                                      : std::vector<std::string>{"shpb.max_cell=" + num(courant_cell / n * (1.0 + 1e-6)) + " m"},
                          n == 1});
    return {b};
  }

  // The largest cell steps the bars at Courant number 1, exactly: the finest end of a ladder.
  std::vector<VaryKey> vary_keys() const override { return {{"shpb.max_cell", Unit::length, false, {}}}; }

 private:
  ShpbSpec spec_;
};

const RegisterLoading kShpb{{"shpb", "the specimen between the striker, incident and transmitted bars of a split Hopkinson bar",
                             [](SceneReader& r, const EngineScene& e) -> std::unique_ptr<LoadingScene> {
                               return std::make_unique<ShpbScene>(r, e);
                             },
                             KOLSKY_SHPB_FIGURES}};

}  // namespace

}  // namespace kolsky
