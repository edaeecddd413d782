#include "calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace kolsky {

double CalibrationStep::worst_error(const CalibrationTarget& t) const {
  if (!E_Pa || !f_c_Pa || (t.f_t_Pa && !f_t_Pa)) return INFINITY;
  double w = std::max(std::abs(*E_Pa / t.E_Pa - 1.0), std::abs(*f_c_Pa / t.f_c_Pa - 1.0));
  if (t.f_t_Pa) w = std::max(w, std::abs(*f_t_Pa / *t.f_t_Pa - 1.0));
  return w;
}

bool CalibrationStep::converged(const CalibrationTarget& t) const { return worst_error(t) <= t.tolerance; }

CalibrationStep next_step(const std::vector<CalibrationStep>& done, const CalibrationTarget& target) {
  const CalibrationStep& last = done.back();
  if (!last.E_Pa || !last.f_c_Pa || *last.E_Pa <= 0.0 || *last.f_c_Pa <= 0.0)
    throw std::runtime_error("the run measured no E or no f_c (it stopped before the peak): nothing to calibrate on");
  if (target.f_t_Pa && (!last.f_t_Pa || *last.f_t_Pa <= 0.0))
    throw std::runtime_error("the tension run measured no f_t: nothing to calibrate on");
  CalibrationStep next;
  next.stiffness_factor = last.stiffness_factor * target.E_Pa / *last.E_Pa;
  next.strength_factor = last.strength_factor * target.f_c_Pa / *last.f_c_Pa;
  next.tension_ratio = last.tension_ratio;
  if (target.f_t_Pa && std::abs(*last.f_t_Pa / *target.f_t_Pa - 1.0) > target.tolerance) {
    const double want = std::log(*target.f_t_Pa / target.f_c_Pa), have = std::log(*last.f_t_Pa / *last.f_c_Pa);
    double slope = 1.0;  // d ln(f_t / f_c) / d ln(ratio)
    if (done.size() >= 2) {
      // The secant only across a step of the ratio larger than the noise of a peak (10 %): across a
      // small one the change of f_t / f_c is the specimen's round-off, not the ratio's effect.
      const CalibrationStep& prev = done[done.size() - 2];
      const double dr = std::log(last.tension_ratio / prev.tension_ratio);
      if (prev.f_t_Pa && prev.f_c_Pa && std::abs(dr) >= 0.1) {
        const double secant = (have - std::log(*prev.f_t_Pa / *prev.f_c_Pa)) / dr;
        if (secant >= 0.2 && secant <= 5.0) slope = secant;
      }
    }
    next.tension_ratio = last.tension_ratio * std::exp((want - have) / slope);
  }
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
    o.push_back(k + "T=" + pa(ip.T_Pa * s.strength_factor * s.tension_ratio));
  }
  return o;
}

}  // namespace kolsky
