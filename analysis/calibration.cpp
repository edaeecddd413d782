#include "calibration.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace kolsky {

bool CalibrationStep::converged(const CalibrationTarget& t) const {
  return E_Pa && f_c_Pa && std::abs(*E_Pa / t.E_Pa - 1.0) <= t.tolerance && std::abs(*f_c_Pa / t.f_c_Pa - 1.0) <= t.tolerance;
}

CalibrationStep next_step(const CalibrationStep& done, const CalibrationTarget& target) {
  if (!done.E_Pa || !done.f_c_Pa || *done.E_Pa <= 0.0 || *done.f_c_Pa <= 0.0)
    throw std::runtime_error("the run measured no E or no f_c (it stopped before the peak): nothing to calibrate on");
  CalibrationStep next;
  next.stiffness_factor = done.stiffness_factor * target.E_Pa / *done.E_Pa;
  next.strength_factor = done.strength_factor * target.f_c_Pa / *done.f_c_Pa;
  return next;
}

std::vector<std::string> calibration_overrides(const InterfaceTable& base, bool concrete, const CalibrationStep& s) {
  auto pa = [](double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.9g Pa", v);
    return std::string(b);
  };
  std::vector<std::string> o;
  for (const auto& ip : base.interfaces()) {
    if (concrete && ip.name != "mortar") continue;  // aggregate and ITZ are factors of the mortar
    const std::string k = (concrete ? "concrete." : "interfaces.") + ip.name + ".";
    o.push_back(k + "E_c=" + pa(ip.E_c_Pa * s.stiffness_factor));
    o.push_back(k + "C=" + pa(ip.C_Pa * s.strength_factor));
    o.push_back(k + "T=" + pa(ip.T_Pa * s.strength_factor));
  }
  return o;
}

}  // namespace kolsky
