#include "clump_mass.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace kolsky {

namespace {

// Integrals of 1, z and z^2 along z over a set of intervals.
struct ZMoments {
  double m0 = 0.0, m1 = 0.0, m2 = 0.0;
  void add(double a, double b) {
    m0 += b - a;
    m1 += 0.5 * (b * b - a * a);
    m2 += (b * b * b - a * a * a) / 3.0;
  }
};

struct Interval {
  double lo, hi;
};

}  // namespace

ClumpMassProperties union_mass_properties(const std::vector<Eigen::Vector3d>& c, const std::vector<double>& r,
                                          double rho, double column_fraction) {
  const std::size_t n = c.size();
  if (n == 0 || r.size() != n) throw std::invalid_argument("union_mass_properties: no spheres, or radii missing");
  // Moments about the first centre: no cancellation between large coordinates.
  const Eigen::Vector3d p0 = c[0];
  double M = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // integral of rho r r^T
  for (std::size_t i = 0; i < n; ++i) {
    const double m = rho * 4.0 / 3.0 * M_PI * r[i] * r[i] * r[i];
    const Eigen::Vector3d d = c[i] - p0;
    M += m;
    first += m * d;
    second += m * (d * d.transpose() + 0.2 * r[i] * r[i] * Eigen::Matrix3d::Identity());
  }

  // Overlapping pairs (sweep along x: clumps hold up to a few thousand spheres).
  std::vector<std::int32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::int32_t>(i);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return c[a].x() - r[a] < c[b].x() - r[b]; });
  std::vector<std::pair<std::int32_t, std::int32_t>> overlapping;
  for (std::size_t s = 0; s < n; ++s) {
    const auto i = order[s];
    for (std::size_t t = s + 1; t < n; ++t) {
      const auto j = order[t];
      if (c[j].x() - r[j] > c[i].x() + r[i]) break;
      const double rs = r[i] + r[j];
      if ((c[j] - c[i]).squaredNorm() < rs * rs) overlapping.emplace_back(i, j);
    }
  }
  ClumpMassProperties out;
  if (!overlapping.empty()) {
    double r_small = INFINITY;
    for (auto [i, j] : overlapping) r_small = std::min({r_small, r[i], r[j]});
    const double h = column_fraction * r_small, area = h * h;
    // Columns over each pair's common footprint, keyed by (ix, iy); each lists the spheres of the pairs
    // that reach it. A sphere not listed cannot meet a listed one inside this column (their common
    // points would lie in a lens that covers the column), so it adds the same to both sums below.
    struct Entry {
      std::int64_t ix, iy;
      std::int32_t sphere;
    };
    std::vector<Entry> entries;
    auto cell = [&](double v) { return static_cast<std::int64_t>(std::floor(v / h)); };
    for (auto [i, j] : overlapping) {
      const Eigen::Vector3d a = c[i] - p0, b = c[j] - p0;
      const std::int64_t x0 = cell(std::max(a.x() - r[i], b.x() - r[j])), x1 = cell(std::min(a.x() + r[i], b.x() + r[j]));
      const std::int64_t y0 = cell(std::max(a.y() - r[i], b.y() - r[j])), y1 = cell(std::min(a.y() + r[i], b.y() + r[j]));
      for (auto ix = x0; ix <= x1; ++ix)
        for (auto iy = y0; iy <= y1; ++iy) {
          entries.push_back({ix, iy, i});
          entries.push_back({ix, iy, j});
        }
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      return a.ix != b.ix ? a.ix < b.ix : (a.iy != b.iy ? a.iy < b.iy : a.sphere < b.sphere);
    });
    std::vector<Interval> iv;
    double dV = 0.0;
    Eigen::Vector3d d_first = Eigen::Vector3d::Zero();
    Eigen::Matrix3d d_second = Eigen::Matrix3d::Zero();
    for (std::size_t e = 0; e < entries.size();) {
      std::size_t f = e;
      iv.clear();
      const double x = (static_cast<double>(entries[e].ix) + 0.5) * h, y = (static_cast<double>(entries[e].iy) + 0.5) * h;
      ZMoments sum;
      for (; f < entries.size() && entries[f].ix == entries[e].ix && entries[f].iy == entries[e].iy; ++f) {
        if (f > e && entries[f].sphere == entries[f - 1].sphere) continue;
        const auto s = entries[f].sphere;
        const Eigen::Vector3d q = c[s] - p0;
        const double rho2 = (q.x() - x) * (q.x() - x) + (q.y() - y) * (q.y() - y);
        if (rho2 >= r[s] * r[s]) continue;
        const double hz = std::sqrt(r[s] * r[s] - rho2);
        iv.push_back({q.z() - hz, q.z() + hz});
        sum.add(q.z() - hz, q.z() + hz);
      }
      e = f;
      if (iv.size() < 2) continue;
      std::sort(iv.begin(), iv.end(), [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
      ZMoments uni;
      double lo = iv[0].lo, hi = iv[0].hi;
      for (std::size_t k = 1; k < iv.size(); ++k) {
        if (iv[k].lo > hi) {
          uni.add(lo, hi);
          lo = iv[k].lo;
          hi = iv[k].hi;
        } else {
          hi = std::max(hi, iv[k].hi);
        }
      }
      uni.add(lo, hi);
      const double z0 = sum.m0 - uni.m0, z1 = sum.m1 - uni.m1, z2 = sum.m2 - uni.m2;
      if (z0 <= 0.0) continue;
      dV += area * z0;
      d_first += area * Eigen::Vector3d(x * z0, y * z0, z1);
      // x^2 over the column's width is x_c^2 + h^2/12; x y and x z are exact at the column centre.
      d_second(0, 0) += area * (x * x + h * h / 12.0) * z0;
      d_second(1, 1) += area * (y * y + h * h / 12.0) * z0;
      d_second(2, 2) += area * z2;
      d_second(0, 1) += area * x * y * z0;
      d_second(0, 2) += area * x * z1;
      d_second(1, 2) += area * y * z1;
    }
    d_second(1, 0) = d_second(0, 1);
    d_second(2, 0) = d_second(0, 2);
    d_second(2, 1) = d_second(1, 2);
    M -= rho * dV;
    first -= rho * d_first;
    second -= rho * d_second;
    out.overlap_volume_m3 = dV;
  }
  const Eigen::Vector3d centre_rel = first / M;
  const Eigen::Matrix3d S = second - M * centre_rel * centre_rel.transpose();
  out.mass_kg = M;
  out.centre_m = p0 + centre_rel;
  out.inertia_kg_m2 = S.trace() * Eigen::Matrix3d::Identity() - S;
  return out;
}

}  // namespace kolsky
