// The design codes' DIF curves against the worked values of docs/model.md section 9 (f_cm = 45 MPa,
// computed there from the formulas of sections 1.1-1.4, given to 4 decimals: tolerance 6e-5, half a
// unit of the last digit plus round-off), and the curves' documented behaviour at their branch points.
#include <catch2/catch.hpp>
#include <cmath>

#include "dif_codes.hpp"

using namespace kolsky;

TEST_CASE("code DIF curves reproduce the worked values for f_cm = 45 MPa", "[dif]") {
  struct Row {
    double rate, mc90c, mc10c, mc90t, mc10t, mr;
  };
  const Row rows[] = {{1, 1.2647, 1.1570, 1.4179, 1.2823, 1.4527},     {10, 1.3321, 1.1949, 1.5105, 1.3366, 3.1296},
                      {50, 1.6190, 1.4228, 1.8597, 2.2841, 5.3516},    {100, 2.0398, 1.7926, 2.3431, 2.8778, 6.7426},
                      {300, 2.9419, 2.5853, 3.3793, 4.1505, 9.7245},   {1000, 4.3946, 3.8620, 5.0480, 6.2000, 14.5265}};
  const double f_cm = 45e6, tol = 6e-5;
  for (const auto& r : rows) {
    INFO("rate " << r.rate << " 1/s");
    CHECK(std::abs(code_dif(DifCode::mc1990, LoadKind::compression, r.rate, f_cm) - r.mc90c) < tol);
    CHECK(std::abs(code_dif(DifCode::mc2010, LoadKind::compression, r.rate, f_cm) - r.mc10c) < tol);
    CHECK(std::abs(code_dif(DifCode::mc1990, LoadKind::tension, r.rate, f_cm) - r.mc90t) < tol);
    CHECK(std::abs(code_dif(DifCode::mc2010, LoadKind::tension, r.rate, f_cm) - r.mc10t) < tol);
    CHECK(std::abs(code_dif(DifCode::malvar_ross, LoadKind::tension, r.rate, f_cm) - r.mr) < tol);
  }
  CHECK(code_extrapolated(1000.0));
  CHECK_FALSE(code_extrapolated(300.0));
}

TEST_CASE("code DIF curves: continuity and jumps at their branch points as documented", "[dif]") {
  const double f_cm = 45e6, below = 1.0 - 1e-12, above = 1.0 + 1e-12;
  // MC1990 compression: 6.156 = 6 x 1.026 makes it continuous at 30 1/s.
  CHECK(mc1990_compression_dif(30.0 * below, f_cm) == Approx(mc1990_compression_dif(30.0 * above, f_cm)).epsilon(1e-9));
  // MC1990 tension: rounded constants, +0.76 % at 30 1/s (1.55674 -> 1.56854).
  CHECK(mc1990_tension_dif(30.0, f_cm) == Approx(1.55674).epsilon(1e-5));
  CHECK(mc1990_tension_dif(30.0 * above, f_cm) == Approx(1.56854).epsilon(1e-5));
  // MC2010 compression drops 1.1 % at 30 1/s (1.21339 -> 1.20000); tension 1.33660 -> 1.33575 at 10.
  CHECK(mc2010_compression_dif(30.0) == Approx(1.21339).epsilon(1e-5));
  CHECK(mc2010_compression_dif(30.0 * above) == Approx(1.2).epsilon(1e-9));
  CHECK(mc2010_tension_dif(10.0) == Approx(1.33660).epsilon(1e-5));
  CHECK(mc2010_tension_dif(10.0 * above) == Approx(1.33575).epsilon(1e-5));
  // Malvar & Ross: exactly continuous at 1 1/s.
  CHECK(malvar_ross_tension_dif(below, f_cm) == Approx(malvar_ross_tension_dif(above, f_cm)).epsilon(1e-9));
  // At the codes' reference rates the DIF is 1.
  CHECK(mc2010_compression_dif(30e-6) == Approx(1.0));
  CHECK(mc1990_compression_dif(30e-6, f_cm) == Approx(1.0));
  CHECK_THROWS(code_dif(DifCode::malvar_ross, LoadKind::compression, 1.0, f_cm));
  CHECK_THROWS(mc2010_compression_dif(0.0));
}
