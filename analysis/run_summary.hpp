#pragma once
// What a DIF table, a sweep or a report needs of one run, read back from its run.h5: the loading, the
// achieved strain rate (platen: v / H0; SHPB: the plateau of the 3-wave rate), the strength (platen:
// f_c after the load reached the bottom platen; SHPB: the 1-wave peak), and the indicators that say
// whether that strength is a material property or partly inertia (platen: wave transits before the
// peak and rho c v / f_c; SHPB: R(t) at the peak).
#include <optional>
#include <string>

namespace kolsky {

struct RunSummary {
  std::string path, label;  // label: the scene's name and its --set overrides
  std::string loading;      // "platen" or "shpb"
  std::string test = "compression";  // platen: "compression" or "brazilian" (strength_Pa is then f_t)
  std::string status;       // "completed" or "aborted: ..."
  double rate_per_s = 0.0, strength_Pa = 0.0;
  std::optional<double> strain_at_peak, E_Pa;
  std::optional<double> transits_before_peak, wave_stress_ratio;  // platen
  std::optional<double> R_at_peak;                                // SHPB
  std::optional<bool> split_through_centre;                       // Brazilian
  double wall_seconds = 0.0;
  bool completed() const { return status == "completed"; }
  // Wave dominated (platen: N_tr < 2 or rho c v / f_c > 0.5, REFERENCES.md 6.2), out of
  // equilibrium (SHPB: R > 0.05), or a Brazilian disc that did not split through its centre: the
  // strength is apparent, not a material property.
  bool apparent() const;
  // Platen: fewer than 2 wave transits before the peak or rho c v / f_c > 0.5 (the E secant is then the
  // impact, not a modulus).
  bool wave_dominated() const;
  std::string indicators() const;  // in words, for tables
};

// Throws InputError naming the file and the missing item if it is not a finished platen or SHPB run.
RunSummary read_run_summary(const std::string& run_h5_path);

}  // namespace kolsky
