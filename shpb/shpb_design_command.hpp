#pragma once
// `kolsky shpb-design`: the striker (and pulse shaper) that 1D wave theory suggests for a target
// strain rate, for the bars and specimen of an SHPB scene (shpb/shpb_design.hpp).
#include <string>
#include <vector>

namespace kolsky {

struct DesignOptions {
  std::string scene_path;
  std::vector<std::string> overrides;
  double rate_per_s = 0.0;
  std::string strength;        // a pressure, e.g. "20 MPa"
  double failure_strain = 0.0;
  std::string wave_speed;      // of the specimen, e.g. "2000 m/s"
};

// Exit status: 0, or 2 for bad input.
int design_command(const DesignOptions& options);

}  // namespace kolsky
