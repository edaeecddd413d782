#pragma once
// Fragments (docs/model.md section 10): connected sets of particles joined by intact bonds,
// found with a union-find in linear time (path halving, union by size). A rigid aggregate is one body
// and never breaks: its members are joined whatever the bond list says. Each fragment's mass, its
// equivalent diameter (of the disc area in 2D, the sphere volume in 3D, from the summed sphere areas or
// volumes), its aspect ratio (square root of the largest over the smallest principal second moment of
// its members' areas or volumes about its centre, each sphere counted with its own moment), its mass
// per phase and whether it holds aggregate. Aggregate pieces (the paper's Fig. 15): the same over the
// bonds inside one aggregate only, so each aggregate splits into the pieces its cracks made.
#include <cstdint>
#include <string>
#include <vector>

namespace kolsky {

struct FragmentInput {
  int dimension = 2;
  std::vector<double> position_m;  // 3 per particle (z = 0 in 2D)
  std::vector<double> radius_m, mass_kg;
  std::vector<std::int64_t> phase, clump;  // clump -1: not in an aggregate
  std::vector<std::int64_t> bond_i, bond_j;
  std::vector<bool> bond_intact;
  bool rigid_clumps = false;
  std::size_t particles() const { return radius_m.size(); }
};

struct Fragment {
  std::vector<std::int32_t> members;  // particle numbers, ascending
  double mass_kg = 0.0, size_m = 0.0, aspect_ratio = 1.0;
  std::vector<double> phase_mass_kg;  // by phase number
  bool holds_aggregate = false;
};

class UnionFind {
 public:
  explicit UnionFind(std::size_t n);
  std::size_t find(std::size_t a);
  void unite(std::size_t a, std::size_t b);
  std::size_t size_of(std::size_t a) { return size_[find(a)]; }

 private:
  std::vector<std::size_t> parent_, size_;
};

// Fragments sorted by mass, largest first (ties by first member), so the output is reproducible.
std::vector<Fragment> find_fragments(const FragmentInput& in);
// Pieces of the aggregates: components of the aggregate spheres over intact bonds inside one aggregate.
std::vector<Fragment> find_aggregate_pieces(const FragmentInput& in);

// A cumulative passing curve on a sieve series: passing[k] = share (by mass or by number) of the
// fragments whose size is below sieve_m[k].
struct PassingCurve {
  std::vector<double> sieve_m, by_mass, by_number;
};
// Sieves from `smallest_m` up by a factor of sqrt(2) until every fragment passes.
std::vector<double> sieve_series(double smallest_m, double largest_m);
PassingCurve passing_curve(const std::vector<Fragment>& fragments, const std::vector<double>& sieve_m);

// Rosin-Rammler (Weibull) mass distribution P(d) = 1 - exp(-ln 2 (d / x_50)^n), fitted by least squares
// on ln(-ln(1 - P)) against ln d over the sieves with 0.01 < P < 0.99.
struct RosinRammlerFit {
  double x50_m = 0.0, n = 0.0;
  std::size_t points = 0;  // sieves used; a fit needs at least 2
  double r_squared = 0.0;  // of the linearised fit: a two-population curve (one block and dust) fits badly
  bool valid() const { return points >= 2; }
};
RosinRammlerFit fit_rosin_rammler(const PassingCurve& curve);

// Grady (1982) energy-balance fragment size s = (sqrt(24) K_IC / (rho c rate))^(2/3).
double grady_fragment_size_m(double fracture_toughness_Pa_sqrt_m, double density_kg_m3, double wave_speed_m_s,
                             double strain_rate_per_s);

}  // namespace kolsky
