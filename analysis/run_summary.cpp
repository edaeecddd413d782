#include "run_summary.hpp"

#include <filesystem>
#include <sstream>

#include "io/run_file_reader.hpp"
#include "io/scene_reader.hpp"

namespace kolsky {

bool RunSummary::apparent() const {
  if (loading == "shpb") return !R_at_peak || *R_at_peak > 0.05;
  if (test == "brazilian" && !split_through_centre.value_or(false)) return true;
  return wave_dominated();
}

bool RunSummary::wave_dominated() const {
  if (loading != "platen") return false;
  return !transits_before_peak || *transits_before_peak < 2.0 || !wave_stress_ratio || *wave_stress_ratio > 0.5;
}

std::string RunSummary::indicators() const {
  std::ostringstream o;
  o.precision(3);
  if (loading == "shpb") {
    o << "R at peak " << (R_at_peak ? *R_at_peak : -1.0);
  } else {
    o << "N_tr " << transits_before_peak.value_or(0.0) << ", rho c v/f_c " << wave_stress_ratio.value_or(0.0);
    if (test == "brazilian") o << (split_through_centre.value_or(false) ? ", split through the centre" : ", NOT split through the centre");
  }
  // A Brazilian non-split is apparent too, but says so above: the label names only the wave question.
  if (loading == "shpb" ? apparent() : wave_dominated()) o << (loading == "shpb" ? " (not in equilibrium)" : " (wave dominated)");
  return o.str();
}

RunSummary read_run_summary(const std::string& path) {
  const RunFileReader f(path);
  RunSummary s;
  s.path = path;
  s.status = f.text("/meta", "status");
  s.loading = f.text_or("/meta", "loading", "");
  const std::string scene = std::filesystem::path(f.text_or("/meta", "scene_path", path)).stem().string();
  const std::string overrides = f.text_or("/meta", "overrides", "");
  s.label = overrides.empty() ? scene : scene + " [" + overrides + "]";
  s.wall_seconds = f.number_if("/meta", "wall_seconds").value_or(0.0);
  if (s.loading == "platen") {
    s.rate_per_s = f.number("/meta", "platen_strain_rate_per_s");
    s.strength_Pa = f.number("/meta", "peak_stress_Pa");
    s.test = f.text_or("/meta", "test", "compression");
    if (s.test == "brazilian") {
      s.strength_Pa = f.number("/meta", "splitting_tensile_strength_Pa");  // f_t = k 2 P / (pi D t)
      s.label += " (Brazilian)";
      if (const auto v = f.number_if("/meta", "brazilian_split_through_centre")) s.split_through_centre = *v > 0.0;
    }
    s.strain_at_peak = f.number_if("/meta", "strain_at_peak");
    s.E_Pa = f.number_if("/meta", "E_secant_10_40_Pa");
    s.transits_before_peak = f.number_if("/meta", "transits_before_peak");
    s.wave_stress_ratio = f.number_if("/meta", "wave_stress_ratio");
  } else if (s.loading == "shpb") {
    if (!f.has_attribute("/meta", "shpb_plateau_rate_per_s"))
      throw InputError(path + ": the SHPB run has no reduction (/meta shpb_plateau_rate_per_s): see its log");
    s.rate_per_s = f.number("/meta", "shpb_plateau_rate_per_s");
    s.strength_Pa = f.number("/meta", "shpb_peak_stress_Pa");
    s.R_at_peak = f.number_if("/meta", "shpb_R_at_peak");
  } else {
    throw InputError(path + ": /meta loading is \"" + s.loading + "\"; expected a platen or SHPB run (written by kolsky " +
                     "run of this version or later)");
  }
  return s;
}

}  // namespace kolsky
