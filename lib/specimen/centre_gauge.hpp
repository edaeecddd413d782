#pragma once
// A strain gauge across a split disc's centre (disc_split.hpp), as labs glue one there for the
// tensile strain rate of a Brazilian test: gauge length R/2 across the load, each end the mean
// displacement of the spheres within a mean diameter (at least R/10) of its point, through the whole
// length of a cylinder. Tension positive. Its rate over the rise of the splitting stress (from 20 %
// to 80 % of its peak) is the tensile strain rate a Brazilian test's DIF is read at, whatever loads it.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "disc_split.hpp"
#include "gauge_point.hpp"

namespace kolsky {

template <int D>
class CentreGauge {
 public:
  CentreGauge() = default;
  CentreGauge(const DiscGeometry& disc, const ParticleStore<D>& P) : across_(disc.across_axis) {
    double d_mean = 0.0;
    for (double r : P.radius) d_mean += 2.0 * r / static_cast<double>(P.size());
    const double reach = std::max(d_mean, 0.1 * disc.radius_m);
    length_m_ = 0.5 * disc.radius_m;
    const int u = disc.across_axis, v = disc.load_axis;
    for (int side : {-1, 1}) {
      std::vector<std::int32_t> slots;
      for (std::size_t i = 0; i < P.size(); ++i) {
        const double du = P.position[i][u] - (disc.centre_m[u] + 0.5 * side * length_m_);
        const double dv = P.position[i][v] - disc.centre_m[v];
        if (du * du + dv * dv < reach * reach) slots.push_back(static_cast<std::int32_t>(i));
      }
      (side < 0 ? left_ : right_) = GaugePoint<D>::of(P, std::move(slots));
    }
  }
  double strain(const ParticleStore<D>& P) const {
    return length_m_ > 0.0 ? (right_.displacement(P)[across_] - left_.displacement(P)[across_]) / length_m_ : 0.0;
  }
  double length_m() const { return length_m_; }
  // The spheres it reads: both ends' (none before it is built).
  std::vector<std::int32_t> slots() const { return slots_of(left_, right_); }

 private:
  int across_ = 0;
  double length_m_ = 0.0;
  GaugePoint<D> left_, right_;
};

// The rise of a splitting stress curve from 20 % to 80 % of its peak (the first crossings before
// the peak), with the loading rate and the strain rate of a gauge sampled with it over that rise.
struct SplittingRise {
  double seconds = 0.0, stress_rate_Pa_s = 0.0, strain_rate_per_s = 0.0;
};
inline SplittingRise splitting_rise(const std::vector<double>& time_s, const std::vector<double>& stress_Pa,
                                    const std::vector<double>& gauge_strain) {
  SplittingRise r;
  if (stress_Pa.empty()) return r;
  const auto peak = static_cast<std::size_t>(std::max_element(stress_Pa.begin(), stress_Pa.end()) - stress_Pa.begin());
  const double top = stress_Pa[peak];
  std::size_t k20 = 0;
  while (k20 < peak && stress_Pa[k20] < 0.2 * top) ++k20;
  std::size_t k80 = k20;
  while (k80 < peak && stress_Pa[k80] < 0.8 * top) ++k80;
  r.seconds = time_s[k80] - time_s[k20];
  if (r.seconds > 0.0) {
    r.stress_rate_Pa_s = (stress_Pa[k80] - stress_Pa[k20]) / r.seconds;
    r.strain_rate_per_s = (gauge_strain[k80] - gauge_strain[k20]) / r.seconds;
  }
  return r;
}

}  // namespace kolsky
