#include "dispersion.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace kolsky {

namespace {

// phi(y) = y J0(y) / J1(y) as numerator and denominator, for y real (arg2 >= 0, y = sqrt(arg2) s)
// or imaginary (arg2 < 0, y = i q: phi = q I0(q) / I1(q)); y -> 0 gives 2 / 1.
void phi_parts(double scale, double arg2, double& num, double& den) {
  const double y = scale * std::sqrt(std::abs(arg2));
  if (y < 1e-8) {
    num = 2.0;
    den = 1.0;
  } else if (arg2 >= 0.0) {
    num = y * std::cyl_bessel_j(0.0, y);
    den = std::cyl_bessel_j(1.0, y);
  } else {
    num = y * std::cyl_bessel_i(0.0, y);
    den = std::cyl_bessel_i(1.0, y);
  }
}

// Bancroft's equation (x - 1)^2 phi(ha) - (beta x - 1)(x - phi(ka)) = 0, multiplied through by the
// denominators of both phi so that it has no poles: x = (1 + nu)(c / c0)^2.
double bancroft(double x, double dl, double nu) {
  const double beta = (1.0 - 2.0 * nu) / (1.0 - nu);
  double nh, dh, nk, dk;
  phi_parts(M_PI * dl, beta * x - 1.0, nh, dh);
  phi_parts(M_PI * dl, 2.0 * x - 1.0, nk, dk);
  return (x - 1.0) * (x - 1.0) * nh * dk - (beta * x - 1.0) * (x * dk - nk) * dh;
}

}  // namespace

double pochhammer_chree_velocity_ratio(double dl, double nu, double ratio_above) {
  if (dl < 0.0 || nu <= 0.0 || nu >= 0.5) throw std::invalid_argument("Pochhammer-Chree: need d/L >= 0, 0 < nu < 0.5");
  if (dl < 1e-6) return 1.0;
  // Scan down from c = c0 for the first sign change, then bisect.
  const double x_top = 1.0 + nu;
  double hi = x_top * std::min(1.0, ratio_above * ratio_above) * (1.0 - 1e-12), g_hi = bancroft(hi, dl, nu);
  const double step = 2e-4 * x_top;
  for (double lo = hi - step; lo > 0.05 * x_top; lo -= step) {
    const double g_lo = bancroft(lo, dl, nu);
    if ((g_lo < 0.0) != (g_hi < 0.0)) {
      double a = lo, b = hi, ga = g_lo;
      for (int it = 0; it < 200 && b - a > 1e-15 * x_top; ++it) {
        const double m = 0.5 * (a + b), gm = bancroft(m, dl, nu);
        if ((gm < 0.0) == (ga < 0.0)) {
          a = m;
          ga = gm;
        } else {
          b = m;
        }
      }
      return std::sqrt(0.5 * (a + b) / x_top);
    }
    hi = lo;
    g_hi = g_lo;
  }
  throw std::runtime_error("Pochhammer-Chree: no first-mode root found at d/L = " + std::to_string(dl));
}

DispersionTable::DispersionTable(double nu, double dl_max, int points) {
  for (int k = 0; k < points; ++k) {
    const double dl = dl_max * k / (points - 1);
    const double r = pochhammer_chree_velocity_ratio(dl, nu, ratio_.empty() ? 1.0 : ratio_.back());
    dl_.push_back(dl);
    ratio_.push_back(r);
    fa_c0_.push_back(0.5 * dl * r);
  }
}

double DispersionTable::velocity_ratio_at(double f, double d, double c0, bool& in_range) const {
  const double fa = std::abs(f) * 0.5 * d / c0;
  in_range = fa <= fa_c0_.back();
  if (!in_range) return ratio_.back();
  const auto it = std::lower_bound(fa_c0_.begin(), fa_c0_.end(), fa);
  if (it == fa_c0_.begin()) return ratio_.front();
  const auto k = static_cast<std::size_t>(it - fa_c0_.begin());
  const double w = (fa - fa_c0_[k - 1]) / (fa_c0_[k] - fa_c0_[k - 1]);
  return ratio_[k - 1] + w * (ratio_[k] - ratio_[k - 1]);
}

std::vector<double> shift_dispersion(const std::vector<double>& signal, double dt, double dz, double d, double c0,
                                     const DispersionTable& table) {
  const int n = static_cast<int>(signal.size());
  if (n < 2) return signal;
  std::vector<double> in(signal), out(static_cast<std::size_t>(n));
  std::vector<std::complex<double>> spec(static_cast<std::size_t>(n / 2 + 1));
  auto* cs = reinterpret_cast<fftw_complex*>(spec.data());
  fftw_plan fwd = fftw_plan_dft_r2c_1d(n, in.data(), cs, FFTW_ESTIMATE);
  fftw_plan back = fftw_plan_dft_c2r_1d(n, cs, out.data(), FFTW_ESTIMATE);
  fftw_execute(fwd);
  for (int k = 1; k <= n / 2; ++k) {
    const double f = k / (n * dt), omega = 2.0 * M_PI * f;
    bool ok = false;
    const double ratio = table.velocity_ratio_at(f, d, c0, ok);
    if (!ok) continue;
    // A component that travelled dz at c(omega) lags omega dz (1/c - 1/c0) behind one at c0: add it
    // back (FFTW's forward transform has exp(-i omega t), so a delay tau multiplies by exp(-i omega tau)).
    const double phase = omega * dz * (1.0 / (ratio * c0) - 1.0 / c0);
    spec[static_cast<std::size_t>(k)] *= std::polar(1.0, phase);
  }
  fftw_execute(back);
  fftw_destroy_plan(fwd);
  fftw_destroy_plan(back);
  for (auto& v : out) v /= n;
  return out;
}

}  // namespace kolsky
