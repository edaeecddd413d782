#include "stress_strain.hpp"

#include <algorithm>
#include <stdexcept>

namespace kolsky {

StressStrainMetrics stress_strain_metrics(const std::vector<double>& strain, const std::vector<double>& stress,
                                          double lower, double upper, std::size_t peak_from) {
  if (strain.size() != stress.size()) throw std::invalid_argument("strain and stress series differ in length");
  if (!(lower >= 0.0 && upper > lower && upper <= 1.0)) throw std::invalid_argument("need 0 <= lower < upper <= 1");
  StressStrainMetrics m;
  m.lower_fraction = lower;
  m.upper_fraction = upper;
  if (peak_from >= stress.size()) peak_from = 0;
  if (stress.empty()) return m;
  const auto peak =
      static_cast<std::size_t>(std::max_element(stress.begin() + static_cast<long>(peak_from), stress.end()) - stress.begin());
  m.f_c_Pa = stress[peak];
  m.strain_at_f_c = strain[peak];
  if (m.f_c_Pa <= 0.0) return m;
  // Last upward crossing of a level before the peak, interpolated.
  auto crossing = [&](double level) -> std::optional<double> {
    for (std::size_t k = peak; k >= 1; --k)
      if (stress[k - 1] < level && stress[k] >= level) {
        const double t = (level - stress[k - 1]) / (stress[k] - stress[k - 1]);
        return strain[k - 1] + t * (strain[k] - strain[k - 1]);
      }
    return std::nullopt;
  };
  const auto e_lo = crossing(lower * m.f_c_Pa), e_hi = crossing(upper * m.f_c_Pa);
  if (e_lo && e_hi && *e_hi > *e_lo) m.E_Pa = (upper - lower) * m.f_c_Pa / (*e_hi - *e_lo);
  for (std::size_t k = peak + 1; k < stress.size(); ++k)
    m.post_peak_energy_J_m3 += 0.5 * (stress[k] + stress[k - 1]) * (strain[k] - strain[k - 1]);
  // 70 %: a platen run that stops at half the peak has its last sample a little above 50 %.
  const double level = 0.7 * m.f_c_Pa;
  for (std::size_t k = peak + 1; k < stress.size(); ++k)
    if (stress[k] < level) {
      const double t = (stress[k - 1] - level) / (stress[k - 1] - stress[k]);
      const double e_at = strain[k - 1] + t * (strain[k] - strain[k - 1]);
      if (e_at > m.strain_at_f_c) m.softening_slope_Pa = (level - m.f_c_Pa) / (e_at - m.strain_at_f_c);
      break;
    }
  return m;
}

}  // namespace kolsky
