#pragma once
// Aggregate grading: the cumulative fraction passing (by volume, i.e. mass at one density) against
// sieve size, from a sieve table or a Fuller curve P(d) = (d / d_max)^n, restricted to
// [d_min, d_max] and renormalised so that P(d_min) = 0 and P(d_max) = 1. Sizes are equivalent
// diameters: the aggregate has the area (2D) or volume (3D) of a circle or sphere of that diameter.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace kolsky {

class GradingCurve {
 public:
  // Sieve table: sizes ascending, passing fractions in [0, 1] not decreasing.
  static GradingCurve sieve(std::vector<double> sizes_m, std::vector<double> passing);
  // Fuller-Thompson curve with exponent n (0.5 is the classical maximum-density grading), tabulated
  // on the sqrt(2) sieve series from d_min to d_max.
  static GradingCurve fuller(double d_min_m, double d_max_m, double exponent = 0.5);

  double d_min_m() const { return sizes_.front(); }
  double d_max_m() const { return sizes_.back(); }
  // Fraction passing sieve d, linear between the tabulated sieves, 0 below d_min and 1 above d_max.
  double passing(double d_m) const;
  const std::vector<double>& sizes_m() const { return sizes_; }
  const std::vector<double>& passing_fractions() const { return passing_; }

  // Equivalent diameters, largest first, whose measures (area in 2D, volume in 3D) fill
  // `target_measure` with the curve's split between sieve fractions: each fraction gets its share,
  // diameters drawn uniformly inside it, and what one fraction over- or under-fills is carried to the
  // next smaller one.
  std::vector<double> sample_diameters(int dimension, double target_measure, std::mt19937_64& rng) const;

 private:
  std::vector<double> sizes_, passing_;
};

// Area (2D) or volume (3D) of a circle or sphere of diameter d.
double equivalent_measure(int dimension, double d_m);

}  // namespace kolsky
