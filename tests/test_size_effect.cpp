// Bazant's size-effect law (analysis/size_effect.hpp) against a synthetic series: nominal strengths
// of geometrically similar SENB beams (S/W = 4, a/W = 0.3) computed from the LEFM form of the law,
// sigma_N = c_n sqrt(E' G_f / (g'(a_0) c_f + g(a_0) D)) (Bazant and Planas, Fracture and Size Effect,
// eq. 6.1.6), with g from ASTM E399's geometry function; the fit must give back G_f and c_f. And
// the beam's own LEFM factors (bending/fracture_mechanics.hpp) against that same function.
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "fracture_mechanics.hpp"
#include "size_effect.hpp"
#include "dif_table.hpp"
#include "size_effect_table.hpp"

using namespace kolsky;

namespace {

constexpr double kE = 30e9, kG_f = 50.0, kc_f = 0.015, kAlpha = 0.3;
// sigma_N = 6 M / (b D^2) = c_n P / (b D), M = P S / 4, S = 4 D: c_n = 6. K = P S / (b D^1.5) f(alpha)
// = P sqrt(g) / (b sqrt(D)): g = (4 f)^2.
constexpr double kc_n = 6.0;
double g_of(double alpha) { return std::pow(4.0 * srawley_f(alpha), 2); }
double dg_of(double alpha) {
  const double h = 1e-6;  // the function is smooth; the central difference's error is ~h^2
  return (g_of(alpha + h) - g_of(alpha - h)) / (2.0 * h);
}
double sigma_N(double D) {
  return kc_n * std::sqrt(kE * kG_f / (dg_of(kAlpha) * kc_f + g_of(kAlpha) * D));
}
LefmFactors factors() { return {g_of(kAlpha) / (kE * kc_n * kc_n), g_of(kAlpha) / dg_of(kAlpha)}; }

}  // namespace

TEST_CASE("the size-effect fit gives back G_f and c_f of a series computed from LEFM", "[size_effect]") {
  std::vector<SizeEffectPoint> points;
  for (double D : {0.04, 0.08, 0.16, 0.32}) points.push_back({D, sigma_N(D)});
  const auto fit = fit_size_effect(points, factors());
  // Exact data on the law's line: recovered to rounding (1e-9).
  REQUIRE(fit.G_f_J_m2);
  CHECK(*fit.G_f_J_m2 == Approx(kG_f).epsilon(1e-9));
  CHECK(*fit.c_f_m == Approx(kc_f).epsilon(1e-9));
  CHECK(fit.D0_m == Approx(kc_f * dg_of(kAlpha) / g_of(kAlpha)).epsilon(1e-9));
  CHECK(fit.B_ft_Pa == Approx(kc_n * std::sqrt(kE * kG_f / (dg_of(kAlpha) * kc_f))).epsilon(1e-9));
  CHECK(fit.rms_relative_residual < 1e-12);
  for (std::size_t k = 0; k < points.size(); ++k) CHECK(fit.brittleness[k] == Approx(points[k].size_m / fit.D0_m));
}

TEST_CASE("the size-effect fit of a scattered series stays within what the scatter allows", "[size_effect]") {
  // +-3 % on alternate sizes (a DEM series of one seed per size scatters so): the line's intercept
  // carries the small sizes' scatter into B f_t and D_0, the slope the large ones' into G_f.
  std::vector<SizeEffectPoint> points;
  int sign = 1;
  for (double D : {0.02, 0.04, 0.08, 0.16, 0.32}) {
    points.push_back({D, sigma_N(D) * (1.0 + 0.03 * sign)});
    sign = -sign;
  }
  const auto fit = fit_size_effect(points, factors());
  INFO("G_f " << *fit.G_f_J_m2 << " J/m^2, c_f " << *fit.c_f_m * 1e3 << " mm, residual " << fit.rms_relative_residual);
  // The residual is the scatter put in, 3 % (measured 3.2 %: the least squares act on 1 / sigma_N^2,
  // not on sigma_N); G_f within 10 % (measured 6.4 %) and c_f within 30 % (measured 12.5 %): a 3 %
  // error on sigma_N is 6 % on 1 / sigma_N^2, and c_f comes from the intercept over the slope, both
  // of them moved.
  CHECK(fit.rms_relative_residual == Approx(0.03).epsilon(0.2));
  CHECK(*fit.G_f_J_m2 == Approx(kG_f).epsilon(0.10));
  CHECK(*fit.c_f_m == Approx(kc_f).epsilon(0.30));
}

TEST_CASE("the size-effect fit refuses series it cannot fit, saying why", "[size_effect]") {
  CHECK_THROWS_WITH(fit_size_effect({{0.1, 3e6}, {0.2, 2.5e6}}, std::nullopt), Catch::Contains("three sizes"));
  CHECK_THROWS_WITH(fit_size_effect({{0.1, 3e6}, {0.12, 2.9e6}, {0.15, 2.8e6}}, std::nullopt), Catch::Contains("factor of 2"));
  CHECK_THROWS_WITH(fit_size_effect({{0.1, 3e6}, {0.2, 3e6}, {0.4, 3.1e6}}, std::nullopt), Catch::Contains("plastic limit"));
  // sigma_N ~ D^-1/2 exactly, and a little steeper: the LEFM limit, no intercept.
  CHECK_THROWS_WITH(fit_size_effect({{0.1, 3e6}, {0.2, 3e6 / std::sqrt(2.0) * 0.98}, {0.4, 1.5e6 * 0.97}}, std::nullopt),
                    Catch::Contains("LEFM limit"));
}

TEST_CASE("a notched beam's g / g' follows from its geometry function", "[size_effect]") {
  // The beam's factor by its own difference over 1e-4 W, against the one above over 1e-6: 1e-6.
  BeamGeometry g;
  g.span_m = 0.08;
  g.height_m = 0.02;
  g.breadth_m = 0.01;
  for (double alpha : {0.2, 0.3, 0.5})
    CHECK(g_over_dg(g, alpha * g.height_m) == Approx(g_of(alpha) / dg_of(alpha)).epsilon(1e-6));
}

TEST_CASE("a sweep's size-effect table takes the quasi-static notched runs of several sizes", "[size_effect]") {
  const auto run = [](double D, bool apparent, bool notched) {
    RunSummary r;
    r.status = "completed";
    r.strength_Pa = sigma_N(D);
    r.rate_per_s = 0.2;
    r.size_m = D;
    r.apparent = apparent;
    if (notched) {
      r.lefm_g_over_dg = factors().g_over_dg;
      r.lefm_G_per_sigma2_D_per_Pa = factors().G_per_sigma2_D_per_Pa;
    }
    return r;
  };
  // A dynamic run (its sigma_N is apparent) is left out: halved here, it would move the fit.
  auto dynamic = run(0.64, true, true);
  dynamic.strength_Pa = 0.5 * *dynamic.strength_Pa;
  const auto t = make_size_effect_table({run(0.32, false, true), run(0.04, false, true), dynamic, run(0.16, false, true),
                                         run(0.08, false, true)});
  REQUIRE(t);
  REQUIRE(t->fit);
  CHECK(t->runs.size() == 4);
  CHECK(*t->runs.front().size_m == Approx(0.04));  // by size
  CHECK(*t->fit->G_f_J_m2 == Approx(kG_f).epsilon(1e-9));
  // One size only, or unnotched runs: not a size series of notched specimens.
  CHECK_FALSE(make_size_effect_table({run(0.1, false, true), run(0.1, false, true)}));
  CHECK_FALSE(make_size_effect_table({run(0.1, false, false), run(0.2, false, false), run(0.4, false, false)}));
  // Two sizes: a table that says why it has no fit.
  const auto two = make_size_effect_table({run(0.1, false, true), run(0.2, false, true)});
  REQUIRE(two);
  CHECK_FALSE(two->fit);
  CHECK_THAT(two->problem, Catch::Contains("three sizes"));
}

TEST_CASE("runs of several sizes have no DIF table of their own, runs of one size do", "[size_effect][dif]") {
  const auto run = [](std::optional<double> D) {
    RunSummary r;
    r.status = "completed";
    r.strength_Pa = 2e6;
    r.rate_per_s = 0.2;
    r.size_m = D;
    return r;
  };
  const auto why = several_sizes({run(0.02), run(0.08), run(0.04)});
  REQUIRE(why);
  CHECK_THAT(*why, Catch::Contains("20 to 80 mm"));
  CHECK_FALSE(several_sizes({run(0.04), run(0.04)}));
  CHECK_FALSE(several_sizes({run(std::nullopt), run(std::nullopt)}));  // platen runs say no size
}
