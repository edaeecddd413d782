#include "dif_codes.hpp"

#include <cmath>
#include <stdexcept>

namespace kolsky {

namespace {
constexpr double kFcm0_Pa = 10e6;  // f_cm0 of both codes
void check_rate(double rate) {
  if (!(rate > 0.0) || !std::isfinite(rate)) throw std::invalid_argument("DIF: the strain rate must be positive and finite");
}
}  // namespace

double mc1990_compression_dif(double rate, double f_cm) {
  check_rate(rate);
  const double alpha_s = 1.0 / (5.0 + 9.0 * f_cm / kFcm0_Pa);
  const double x = rate / 30e-6;
  if (rate <= 30.0) return std::pow(x, 1.026 * alpha_s);
  const double gamma_s = std::pow(10.0, 6.156 * alpha_s - 2.0);
  return gamma_s * std::cbrt(x);
}

double mc1990_tension_dif(double rate, double f_cm) {
  check_rate(rate);
  const double delta_s = 1.0 / (10.0 + 6.0 * f_cm / kFcm0_Pa);
  const double x = rate / 3e-6;
  if (rate <= 30.0) return std::pow(x, 1.016 * delta_s);
  // 7.11 and 2.33 are the code's rounded constants: the curve jumps by +0.8 % at 30 1/s.
  const double beta_s = std::pow(10.0, 7.11 * delta_s - 2.33);
  return beta_s * std::cbrt(x);
}

double mc2010_compression_dif(double rate) {
  check_rate(rate);
  const double x = rate / 30e-6;
  return rate <= 30.0 ? std::pow(x, 0.014) : 0.012 * std::cbrt(x);
}

double mc2010_tension_dif(double rate) {
  check_rate(rate);
  const double x = rate / 1e-6;
  return rate <= 10.0 ? std::pow(x, 0.018) : 0.0062 * std::cbrt(x);
}

double malvar_ross_tension_dif(double rate, double f_cm) {
  check_rate(rate);
  const double delta = 1.0 / (1.0 + 8.0 * f_cm / kFcm0_Pa);
  const double x = rate / 1e-6;
  if (rate <= 1.0) return std::pow(x, delta);
  return std::pow(10.0, 6.0 * delta - 2.0) * std::cbrt(x);
}

double code_dif(DifCode code, LoadKind kind, double rate, double f_cm) {
  switch (code) {
    case DifCode::mc1990:
      return kind == LoadKind::compression ? mc1990_compression_dif(rate, f_cm) : mc1990_tension_dif(rate, f_cm);
    case DifCode::mc2010:
      return kind == LoadKind::compression ? mc2010_compression_dif(rate) : mc2010_tension_dif(rate);
    case DifCode::malvar_ross:
      if (kind == LoadKind::compression) throw std::invalid_argument("Malvar & Ross is a tensile DIF law only");
      return malvar_ross_tension_dif(rate, f_cm);
  }
  return 0.0;
}

std::string code_name(DifCode code, LoadKind kind) {
  const std::string k = kind == LoadKind::compression ? "compression" : "tension";
  switch (code) {
    case DifCode::mc1990: return "CEB-FIP MC1990 " + k;
    case DifCode::mc2010: return "fib MC2010 " + k;
    case DifCode::malvar_ross: return "Malvar & Ross (1998) " + k;
  }
  return "";
}

}  // namespace kolsky
