#include "grading.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kolsky {

double equivalent_measure(int dimension, double d_m) {
  return dimension == 2 ? M_PI * d_m * d_m / 4.0 : M_PI * d_m * d_m * d_m / 6.0;
}

GradingCurve GradingCurve::sieve(std::vector<double> sizes_m, std::vector<double> passing) {
  if (sizes_m.size() < 2 || sizes_m.size() != passing.size())
    throw std::invalid_argument("a sieve table needs at least two sieves, each with a passing fraction");
  for (std::size_t k = 0; k < sizes_m.size(); ++k) {
    if (!(sizes_m[k] > 0.0)) throw std::invalid_argument("sieve sizes must be positive");
    if (!(passing[k] >= 0.0 && passing[k] <= 1.0)) throw std::invalid_argument("passing fractions must lie in [0, 1]");
    if (k > 0 && !(sizes_m[k] > sizes_m[k - 1])) throw std::invalid_argument("sieve sizes must ascend");
    if (k > 0 && passing[k] < passing[k - 1]) throw std::invalid_argument("passing fractions must not decrease");
  }
  const double lo = passing.front(), hi = passing.back();
  if (!(hi > lo)) throw std::invalid_argument("the passing fraction must rise between the smallest and largest sieve");
  GradingCurve g;
  g.sizes_ = std::move(sizes_m);
  for (double p : passing) g.passing_.push_back((p - lo) / (hi - lo));
  return g;
}

GradingCurve GradingCurve::fuller(double d_min_m, double d_max_m, double exponent) {
  if (!(d_min_m > 0.0 && d_max_m > d_min_m)) throw std::invalid_argument("Fuller curve needs 0 < d_min < d_max");
  if (!(exponent > 0.0)) throw std::invalid_argument("Fuller exponent must be positive");
  std::vector<double> sizes, passing;
  for (double d = d_min_m; d < d_max_m * (1.0 - 1e-9); d *= std::sqrt(2.0)) sizes.push_back(d);
  sizes.push_back(d_max_m);
  for (double d : sizes) passing.push_back(std::pow(d / d_max_m, exponent));
  return sieve(sizes, passing);
}

double GradingCurve::passing(double d_m) const {
  if (d_m <= sizes_.front()) return 0.0;
  if (d_m >= sizes_.back()) return 1.0;
  const auto it = std::upper_bound(sizes_.begin(), sizes_.end(), d_m);
  const std::size_t k = static_cast<std::size_t>(it - sizes_.begin());
  const double t = (d_m - sizes_[k - 1]) / (sizes_[k] - sizes_[k - 1]);
  return passing_[k - 1] + t * (passing_[k] - passing_[k - 1]);
}

std::vector<double> GradingCurve::sample_diameters(int dimension, double target_measure, std::mt19937_64& rng) const {
  std::vector<double> out;
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  double carry = 0.0;  // measure the previous (larger) fraction left unfilled (+) or overfilled (-)
  for (std::size_t k = sizes_.size() - 1; k >= 1; --k) {
    const double lo = sizes_[k - 1], hi = sizes_[k];
    double want = target_measure * (passing_[k] - passing_[k - 1]) + carry;
    // Draw until the next draw would overfill by more than it underfills: the sum stays within half
    // an aggregate of the share, and the rest is carried.
    while (want > 0.0) {
      const double d = lo + (hi - lo) * uni(rng);
      const double m = equivalent_measure(dimension, d);
      if (m > 2.0 * want) {
        // Too large for what is left: leave it to the smaller fractions.
        break;
      }
      out.push_back(d);
      want -= m;
    }
    carry = want;
  }
  std::sort(out.begin(), out.end(), [](double a, double b) { return a > b; });
  return out;
}

}  // namespace kolsky
