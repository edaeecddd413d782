#pragma once
// The pair list's skin when the scene leaves it to the engine (neighbours.skin = "auto", the
// default). A skin s lists every pair within R_A + R_B + s. The more skin, the more listed pairs
// that do not touch, each tested at every step, and the rarer the rebuilds: the list is rebuilt
// when the rebuild criterion's distance, max(2 d_max, d_max + wall travel) (neighbours.cpp), passes
// s, so every s / g steps for a criterion closing by g per step. Per sphere and step the skin costs
//     c G(s) / N + C g / s,
// c the force stage's cost of a listed pair that does not touch, G(s) the number of such pairs (about
// G_now s / s_now for the list of skin s_now), C a rebuild's cost per sphere. The two terms balance at
//     s = sqrt(K g N s_now / G_now),   K = C / c,
// the least cost of that model. K, what a rebuild costs in tests of listed pairs, is measured on
// this engine (docs/performance.md, "The pair list's skin"). The choice reads the state only (the
// criterion's distance, step counts, pair counts summed over ranks), never a clock, so a run is as
// reproducible with it as with a fixed skin, for any thread or rank count.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace kolsky {

struct SkinRule {
  // 3D only. A 2D list keeps 0.3 mean radii: on the 2D plates no other fixed skin and no choice by
  // this rule ran faster, at 10 or 100 1/s (docs/performance.md): a 2D row's pairs are in j order,
  // bonds and the skin's pairs mixed, so a listed pair costs more, and less predictably, than here.
  template <int D>
  static constexpr bool kChooses = D == 3;
  // A rebuild of the pair list per sphere, in force-stage tests of a listed pair that does not touch:
  // measured on the 3D peers' block (docs/performance.md).
  static constexpr double kRebuildCostInPairTests = 85.0;
  // Bounds, in mean radii: below 0.01 a rebuild comes at nearly every step of a fast run's loose
  // spheres; above 1 the cell list's cells (2 r_max + skin) hold several times the spheres.
  static constexpr double kLeastInRadii = 0.01, kMostInRadii = 1.0;
  // One choice moves the skin by at most this factor (the model's g and G are of the last interval).
  static constexpr double kMostStep = 4.0;
  // Before the criterion is reached, a skin is replaced early only by one this many times smaller.
  static constexpr double kEarlyShrink = 2.0;
  // ... judged every this many steps since the rebuild (the criterion's distance over fewer is noise).
  static constexpr std::int64_t kJudgeEvery = 16;

  double mean_radius_m = 1.0;

  double least_m() const { return kLeastInRadii * mean_radius_m; }
  double most_m() const { return kMostInRadii * mean_radius_m; }

  // The skin for the next list: s_now the current skin, closing_m the criterion's distance after
  // `steps` steps since the last rebuild, `spheres` N, gap_pairs G_now (pairs listed at the last
  // rebuild that did not touch).
  double balanced(double s_now, double closing_m, std::int64_t steps, std::size_t spheres, std::int64_t gap_pairs) const {
    double s;
    if (gap_pairs <= 0) s = s_now * kMostStep;  // no pair the skin costs: nothing against a larger one
    else if (closing_m <= 0.0 || steps <= 0) s = s_now / kMostStep;  // nothing moved: rebuilds cost nothing
    else {
      const double g = closing_m / static_cast<double>(steps);
      s = std::sqrt(kRebuildCostInPairTests * g * static_cast<double>(spheres) * s_now / static_cast<double>(gap_pairs));
    }
    s = std::clamp(s, s_now / kMostStep, s_now * kMostStep);
    return std::clamp(s, least_m(), most_m());
  }
};

}  // namespace kolsky
