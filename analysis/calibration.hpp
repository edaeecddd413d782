#pragma once
// Calibration of the micro-parameters against a quasi-static compression test (issue 6): the contact
// moduli E_c and the bond strengths C, T of every interface are scaled by two factors, keeping the
// phase ratios, until the specimen's E and f_c hit their targets. The bonded model is similar under
// scaling: multiplying every E_c and every C, T by k multiplies every force by k at the same
// displacements (eqs. 1-6, the friction term F_n tan mu with them), so E and f_c grow by k. Apart,
// f_c follows the strengths and E the moduli nearly in proportion (E is the secant 10-40 % of f_c,
// so it feels the damage below 40 %: measured 3-4 % off on a mortar plate). The multiplicative update
// factor <- factor x target / measured is Newton's step for proportional relations; the rest, and
// inertia and round-off, make it an iteration of a few steps.
#include <optional>
#include <string>
#include <vector>

#include "interface_table.hpp"

namespace kolsky {

struct CalibrationTarget {
  double E_Pa = 0.0, f_c_Pa = 0.0;
  double tolerance = 0.02;  // relative, on both
  int max_iterations = 8;
};

struct CalibrationStep {
  double stiffness_factor = 1.0, strength_factor = 1.0;  // on every E_c; on every C and T
  std::optional<double> E_Pa, f_c_Pa;                    // measured with these factors
  bool converged(const CalibrationTarget& t) const;
};

// The factors of the next run (throws std::runtime_error if the run measured no E or f_c).
CalibrationStep next_step(const CalibrationStep& done, const CalibrationTarget& target);

// The --set overrides that apply the factors to the scene's interfaces: with [concrete] its mortar
// (aggregate and ITZ follow by their factors), otherwise every [interfaces.NAME].
std::vector<std::string> calibration_overrides(const InterfaceTable& base, bool concrete, const CalibrationStep& s);

}  // namespace kolsky
