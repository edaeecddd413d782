#include "fragments.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace kolsky {

UnionFind::UnionFind(std::size_t n) : parent_(n), size_(n, 1) { std::iota(parent_.begin(), parent_.end(), 0); }

std::size_t UnionFind::find(std::size_t a) {
  while (parent_[a] != a) {
    parent_[a] = parent_[parent_[a]];  // path halving
    a = parent_[a];
  }
  return a;
}

void UnionFind::unite(std::size_t a, std::size_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return;
  if (size_[a] < size_[b]) std::swap(a, b);
  parent_[b] = a;
  size_[a] += size_[b];
}

namespace {

void check(const FragmentInput& in) {
  const std::size_t n = in.particles();
  if (in.position_m.size() != 3 * n || in.mass_kg.size() != n || in.phase.size() != n || in.clump.size() != n)
    throw std::invalid_argument("fragments: particle arrays of different lengths");
  if (in.bond_i.size() != in.bond_j.size() || in.bond_intact.size() != in.bond_i.size())
    throw std::invalid_argument("fragments: bond arrays of different lengths");
  for (std::size_t b = 0; b < in.bond_i.size(); ++b)
    if (in.bond_i[b] < 0 || in.bond_j[b] < 0 || static_cast<std::size_t>(in.bond_i[b]) >= n ||
        static_cast<std::size_t>(in.bond_j[b]) >= n)
      throw std::invalid_argument("fragments: bond " + std::to_string(b) + " names a particle outside the specimen");
  if (in.dimension != 2 && in.dimension != 3) throw std::invalid_argument("fragments: dimension must be 2 or 3");
}

// A rigid aggregate is one body: each member is joined to the first member of its clump.
void join_rigid_clumps(const FragmentInput& in, UnionFind& uf) {
  std::vector<std::int64_t> first;
  for (std::size_t i = 0; i < in.particles(); ++i) {
    const auto c = static_cast<std::size_t>(in.clump[i]);
    if (in.clump[i] < 0) continue;
    if (c >= first.size()) first.resize(c + 1, -1);
    if (first[c] < 0) first[c] = static_cast<std::int64_t>(i);
    else uf.unite(static_cast<std::size_t>(first[c]), i);
  }
}

// Fragments from the components of `uf` over the particles with include[i].
std::vector<Fragment> collect(const FragmentInput& in, UnionFind& uf, const std::vector<bool>& include) {
  const std::size_t n = in.particles();
  std::int64_t phases = 0;
  for (auto p : in.phase) phases = std::max(phases, p + 1);
  std::vector<std::int32_t> index(n, -1);
  std::vector<Fragment> out;
  for (std::size_t i = 0; i < n; ++i) {  // ascending i: members come out sorted
    if (!include[i]) continue;
    const std::size_t root = uf.find(i);
    if (index[root] < 0) {
      index[root] = static_cast<std::int32_t>(out.size());
      out.emplace_back();
      out.back().phase_mass_kg.assign(static_cast<std::size_t>(phases), 0.0);
    }
    Fragment& f = out[static_cast<std::size_t>(index[root])];
    f.members.push_back(static_cast<std::int32_t>(i));
    f.mass_kg += in.mass_kg[i];
    f.phase_mass_kg[static_cast<std::size_t>(in.phase[i])] += in.mass_kg[i];
    f.holds_aggregate = f.holds_aggregate || in.clump[i] >= 0;
  }
  const bool two_d = in.dimension == 2;
  for (auto& f : out) {
    // Solid measure: disc areas in 2D, sphere volumes in 3D; its first and second moments.
    auto weight = [&](std::int32_t i) {
      const double r = in.radius_m[i];
      return two_d ? M_PI * r * r : 4.0 / 3.0 * M_PI * r * r * r;
    };
    auto centre = [&](std::int32_t i) {
      return Eigen::Vector3d(in.position_m[3 * i], in.position_m[3 * i + 1], in.position_m[3 * i + 2]);
    };
    double total = 0.0;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (auto i : f.members) {
      total += weight(i);
      c += weight(i) * centre(i);
    }
    c /= total;
    f.size_m = two_d ? std::sqrt(4.0 * total / M_PI) : std::cbrt(6.0 * total / M_PI);
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (auto i : f.members) {
      const double r = in.radius_m[i], w = weight(i);
      const Eigen::Vector3d d = centre(i) - c;
      const double own = two_d ? r * r / 4.0 : r * r / 5.0;  // a disc's and a ball's second moment per axis
      S += w * (d * d.transpose() + own * Eigen::Matrix3d::Identity());
    }
    const int k = two_d ? 2 : 3;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S.topLeftCorner(k, k));
    const auto ev = eig.eigenvalues();  // ascending
    f.aspect_ratio = ev(0) > 0.0 ? std::sqrt(ev(k - 1) / ev(0)) : 1.0;
  }
  std::sort(out.begin(), out.end(), [](const Fragment& a, const Fragment& b) {
    return a.mass_kg != b.mass_kg ? a.mass_kg > b.mass_kg : a.members.front() < b.members.front();
  });
  return out;
}

}  // namespace

std::vector<Fragment> find_fragments(const FragmentInput& in) {
  check(in);
  const std::size_t n = in.particles();
  UnionFind uf(n);
  for (std::size_t b = 0; b < in.bond_i.size(); ++b)
    if (in.bond_intact[b]) uf.unite(static_cast<std::size_t>(in.bond_i[b]), static_cast<std::size_t>(in.bond_j[b]));
  if (in.rigid_clumps) join_rigid_clumps(in, uf);
  return collect(in, uf, std::vector<bool>(n, true));
}

std::vector<Fragment> find_aggregate_pieces(const FragmentInput& in) {
  check(in);
  const std::size_t n = in.particles();
  UnionFind uf(n);
  std::vector<bool> in_aggregate(n);
  for (std::size_t i = 0; i < n; ++i) in_aggregate[i] = in.clump[i] >= 0;
  if (in.rigid_clumps) {
    join_rigid_clumps(in, uf);
  } else {
    for (std::size_t b = 0; b < in.bond_i.size(); ++b) {
      const auto i = static_cast<std::size_t>(in.bond_i[b]), j = static_cast<std::size_t>(in.bond_j[b]);
      if (in.bond_intact[b] && in.clump[i] >= 0 && in.clump[i] == in.clump[j]) uf.unite(i, j);
    }
  }
  return collect(in, uf, in_aggregate);
}

std::vector<double> sieve_series(double smallest, double largest) {
  if (!(smallest > 0.0) || !(largest >= smallest)) throw std::invalid_argument("sieve series: sizes must be positive");
  std::vector<double> s;
  for (double d = smallest; s.empty() || s.back() <= largest; d *= std::sqrt(2.0)) s.push_back(d);
  return s;
}

PassingCurve passing_curve(const std::vector<Fragment>& fragments, const std::vector<double>& sieve) {
  PassingCurve c;
  c.sieve_m = sieve;
  double total_mass = 0.0;
  for (const auto& f : fragments) total_mass += f.mass_kg;
  const double count = static_cast<double>(fragments.size());
  for (double d : sieve) {
    double m = 0.0, k = 0.0;
    for (const auto& f : fragments)
      if (f.size_m < d) {
        m += f.mass_kg;
        k += 1.0;
      }
    c.by_mass.push_back(total_mass > 0.0 ? m / total_mass : 0.0);
    c.by_number.push_back(count > 0.0 ? k / count : 0.0);
  }
  return c;
}

RosinRammlerFit fit_rosin_rammler(const PassingCurve& c) {
  // y = ln(-ln(1 - P)) = n ln d - n ln x_63, linear in x = ln d.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  RosinRammlerFit fit;
  for (std::size_t k = 0; k < c.sieve_m.size(); ++k) {
    const double P = c.by_mass[k];
    if (!(P > 0.01 && P < 0.99)) continue;
    const double x = std::log(c.sieve_m[k]), y = std::log(-std::log(1.0 - P));
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++fit.points;
  }
  if (fit.points < 2) return fit;
  const double m = static_cast<double>(fit.points);
  const double denom = m * sxx - sx * sx;
  if (!(denom > 0.0)) {
    fit.points = 0;
    return fit;
  }
  fit.n = (m * sxy - sx * sy) / denom;
  const double intercept = (sy - fit.n * sx) / m;  // = -n ln x_63
  double ss_res = 0.0, ss_tot = 0.0;
  for (std::size_t k = 0; k < c.sieve_m.size(); ++k) {
    const double P = c.by_mass[k];
    if (!(P > 0.01 && P < 0.99)) continue;
    const double y = std::log(-std::log(1.0 - P)), pred = fit.n * std::log(c.sieve_m[k]) + intercept;
    ss_res += (y - pred) * (y - pred);
    ss_tot += (y - sy / m) * (y - sy / m);
  }
  fit.r_squared = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 1.0;
  const double x63 = std::exp(-intercept / fit.n);
  fit.x50_m = x63 * std::pow(std::log(2.0), 1.0 / fit.n);
  return fit;
}

double grady_fragment_size_m(double K_IC, double rho, double c, double rate) {
  if (!(K_IC > 0.0 && rho > 0.0 && c > 0.0 && rate > 0.0)) throw std::invalid_argument("Grady: inputs must be positive");
  return std::pow(std::sqrt(24.0) * K_IC / (rho * c * rate), 2.0 / 3.0);
}

}  // namespace kolsky
