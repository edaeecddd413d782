#pragma once
// Metrics of a compressive stress-strain curve (strain and stress positive in compression):
// f_c = the largest stress (searched from sample `peak_from`, e.g. after a platen's impact transient),
// the strain at f_c, and the elastic modulus E as the secant of the rising branch that leads to the
// peak, between 10 % and 40 % of f_c (the last upward crossings of those levels before the peak,
// interpolated between samples): the usual definition for concrete that keeps the seating at the
// start and the pre-peak cracking out, and an impact transient before the branch too.
#include <optional>
#include <vector>

namespace kolsky {

struct StressStrainMetrics {
  double f_c_Pa = 0.0;
  double strain_at_f_c = 0.0;
  std::optional<double> E_Pa;  // absent if the curve never reached 40 % of f_c from below 10 %
  double lower_fraction = 0.1, upper_fraction = 0.4;
  // After the peak: the energy per unit volume the specimen took from the peak to the end of the
  // curve (integral of stress over strain, trapezoidal), and the softening slope, the secant from the
  // peak to the first fall below 70 % of f_c (interpolated; absent if the curve never fell that far).
  double post_peak_energy_J_m3 = 0.0;
  std::optional<double> softening_slope_Pa;
};

StressStrainMetrics stress_strain_metrics(const std::vector<double>& strain, const std::vector<double>& stress_Pa,
                                          double lower_fraction = 0.1, double upper_fraction = 0.4,
                                          std::size_t peak_from = 0);

}  // namespace kolsky
