#pragma once
// `kolsky fragments RUN.h5`: fragments and aggregate pieces at a snapshot (analysis/fragments.hpp),
// their size distributions on a sieve series, the Rosin-Rammler fit and Grady's estimate.
#include <string>

namespace kolsky {

struct FragmentsOptions {
  std::string run;
  std::string snapshot = "end";
  double toughness_MPa_sqrt_m = 1.0;  // K_IC for Grady's estimate (concrete: about 0.5-1.5)
  std::string output;                 // prefix; default: <run dir>/fragments-<snapshot>
};

// Exit status: 0, or 2 for bad input.
int fragments_command(const FragmentsOptions& options);

}  // namespace kolsky
