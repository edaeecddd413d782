#pragma once
// Calibration of the micro-parameters against a quasi-static compression test: the contact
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

#include "engine/interface_table.hpp"

namespace kolsky {

struct CalibrationTarget {
  double E_Pa = 0.0, f_c_Pa = 0.0;
  std::optional<double> f_t_Pa;  // splitting tensile strength, from a Brazilian scene
  double tolerance = 0.02;       // relative, on each
  int max_iterations = 8;
};

// One iteration: the factors it ran with and what it measured. Every E_c x stiffness_factor; every
// C x strength_factor; every T x strength_factor x tension_ratio. The strength factor sets the level
// of both strengths (f_c and f_t follow it by similarity), the ratio T / C sets f_t / f_c.
struct CalibrationStep {
  double stiffness_factor = 1.0, strength_factor = 1.0, tension_ratio = 1.0;
  std::optional<double> E_Pa, f_c_Pa, f_t_Pa;  // measured with these factors
  bool converged(const CalibrationTarget& t) const;
  double worst_error(const CalibrationTarget& t) const;  // largest |measured / target - 1|
};

// The factors of the next run. E and f_c: factor x target / measured. The ratio moves only while f_t
// is outside the tolerance: f_t / f_c proportional to it at first, then the secant through the last
// two steps in log-log where the ratio changed by 10 % or more and the secant's slope is in [0.2, 5]
// (f_t / f_c grows with T / C but not in proportion, since compression breaks bonds in tension too);
// otherwise proportional again. Throws std::runtime_error if a run measured no E, f_c or (with a
// target) f_t.
CalibrationStep next_step(const std::vector<CalibrationStep>& done, const CalibrationTarget& target);

// The --set overrides that apply the factors to the scene's interfaces: with [concrete] its mortar
// (aggregate and ITZ follow by their factors), otherwise every [interfaces.NAME].
std::vector<std::string> calibration_overrides(const InterfaceTable& base, bool concrete, const CalibrationStep& s);

}  // namespace kolsky
