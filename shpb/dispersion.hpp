#pragma once
// Longitudinal wave dispersion in a solid cylindrical bar (docs/model.md section 8):
// the first-mode Pochhammer-Chree phase velocity c/c_0 as a function of diameter/wavelength for the
// bar's Poisson ratio (Bancroft's 1941 form of the frequency equation, Bessel functions of the
// standard library), and the Fourier-domain phase shift of a signal over a distance along the bar
// (Follansbee & Frantz 1983) with FFTW: `correct` moves a gauge signal to the specimen face, `emulate`
// applies the dispersion a real bar would add between face and gauge (the round trip is exact).
#include <vector>

namespace kolsky {

// First mode: c / c_0 at d / wavelength, the first root below `ratio_above` (1, or the root at a
// smaller d/L: the first mode falls monotonically, and following it keeps the search off the higher
// modes beyond d/L = 1.2). Throws if no root is bracketed.
double pochhammer_chree_velocity_ratio(double d_over_wavelength, double poisson, double ratio_above = 1.0);

// A table of the first mode, d/L from 0 to d_over_wavelength_max, for frequency lookups.
class DispersionTable {
 public:
  DispersionTable(double poisson, double d_over_wavelength_max = 1.2, int points = 241);
  // Phase velocity ratio at a frequency for a bar of diameter d: f a / c_0 = (d/L)(c/c_0) / 2. Above
  // the table (the first mode's useful range) it returns nothing usable: `in_range` is false.
  double velocity_ratio_at(double frequency_hz, double diameter_m, double c0_m_s, bool& in_range) const;
  const std::vector<double>& d_over_wavelength() const { return dl_; }
  const std::vector<double>& velocity_ratio() const { return ratio_; }

 private:
  std::vector<double> dl_, ratio_, fa_c0_;
};

// Shifts every Fourier component of `signal` (equally spaced at dt) by omega dz (1/c(omega) - 1/c_0):
// dz > 0 undoes the dispersion of a wave that travelled dz (gauge -> face for the incident pulse when
// dz is the gauge distance); components above the table are left as they are.
std::vector<double> shift_dispersion(const std::vector<double>& signal, double dt_s, double dz_m, double diameter_m,
                                     double c0_m_s, const DispersionTable& table);

}  // namespace kolsky
