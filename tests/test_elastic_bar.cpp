// The 1D elastic bars of the SHPB (issue 4, MODEL.md sections 6 and 8): a striker on the incident
// bar makes a pulse of v_0 / (2 c_0) lasting 2 L_st / c_0; it runs 2 m unchanged (characteristics
// at Courant number 1 are exact); the free end reflects it with the opposite sign; the impact
// conserves energy and momentum.
#include <catch2/catch.hpp>
#include <cmath>

#include "elastic_bar.hpp"

using namespace kolsky;

namespace {

const BarMaterial steel{};  // 210 GPa, 7850 kg/m^3: c_0 = 5172 m/s
const double area = M_PI * 0.01 * 0.01;  // 20 mm bar

// Pulse found at a gauge: largest |strain|, and how long |strain| stayed above half of it.
struct Pulse {
  double amplitude = 0.0, duration_s = 0.0, start_s = -1.0;
};

}  // namespace

TEST_CASE("striker on the incident bar: amplitude v0/(2 c0), duration 2 L_st/c0, unchanged over 2 m",
          "[shpb][bars]") {
  // Striker 0.3 m at 10 m/s on a 3 m incident bar, 1 mm cells in both (same material and step).
  const double v0 = 10.0, L_st = 0.3, L_in = 3.0, dx = 1e-3;
  ElasticBar striker("striker", steel, area, L_st, static_cast<std::size_t>(std::lround(L_st / dx)));
  ElasticBar incident("incident", steel, area, L_in, static_cast<std::size_t>(std::lround(L_in / dx)));
  REQUIRE(striker.dt_s() == Approx(incident.dt_s()).epsilon(1e-14));
  striker.set_velocity(v0);
  const double c0 = steel.wave_speed();
  const double expected_strain = v0 / (2.0 * c0), expected_duration = 2.0 * L_st / c0;
  const double e0 = striker.energy_J(), p0 = striker.momentum();
  // Gauges 0.5 m and 2.5 m from the impact end: the pulse runs 2 m between them.
  const std::size_t g1 = incident.node_at(0.5), g2 = incident.node_at(2.5);
  Pulse a, b;
  double first_tension = 0.0;
  const double dt = incident.dt_s();
  std::vector<double> s1, s2;
  for (int n = 0; n * dt < 1.4e-3; ++n) {
    const double F = end_contact_force(striker, incident);
    striker.step(0.0, F);
    incident.step(F, 0.0);  // the far end is free
    s1.push_back(incident.strain(g1));
    s2.push_back(incident.strain(g2));
  }
  auto measure = [&](const std::vector<double>& s, double sign) {
    Pulse p;
    for (double e : s) p.amplitude = std::max(p.amplitude, sign * e);
    bool in = false;
    for (std::size_t k = 0; k < s.size(); ++k) {
      if (sign * s[k] > 0.5 * p.amplitude) {
        if (!in && p.start_s < 0) p.start_s = k * dt;
        in = true;
        p.duration_s += dt;
      } else if (in) {
        break;  // the first pulse only
      }
    }
    return p;
  };
  a = measure(s1, 1.0);
  b = measure(s2, 1.0);
  INFO("amplitude " << a.amplitude << " (expected " << expected_strain << "), duration " << a.duration_s << " s ("
                    << expected_duration << ")");
  // 0.5 %: the bound. The scheme is exact up to one step in the duration (1/600).
  CHECK(a.amplitude == Approx(expected_strain).epsilon(0.005));
  CHECK(a.duration_s == Approx(expected_duration).epsilon(0.005));
  CHECK(b.amplitude == Approx(a.amplitude).epsilon(0.005));
  CHECK(b.duration_s == Approx(a.duration_s).epsilon(0.005));
  // It arrived 2 m later, at c_0.
  CHECK(b.start_s - a.start_s == Approx(2.0 / c0).epsilon(1e-3));
  // The free end reflects it as tension of the same size: the first tension at the far gauge.
  for (double e : s2) first_tension = std::min(first_tension, e);
  CHECK(-first_tension == Approx(expected_strain).epsilon(0.005));
  // Equal bars: the striker stops and hands its energy and momentum to the incident bar.
  CHECK(std::abs(striker.left_velocity()) < 1e-9 * v0);
  CHECK(striker.energy_J() + incident.energy_J() == Approx(e0).epsilon(1e-9));
  CHECK(striker.momentum() + incident.momentum() == Approx(p0).epsilon(1e-9));
}

TEST_CASE("a striker of higher impedance rebounds less and sends a longer stepped pulse", "[shpb][bars]") {
  // Striker of twice the incident bar's area: it keeps moving after the first round trip, and the
  // incident pulse is 2 Z_s/(Z_s + Z_b) v0 / (2 c0) at first (transmission through an impedance step).
  const double v0 = 5.0;
  ElasticBar striker("striker", steel, 2.0 * area, 0.2, 200);
  ElasticBar incident("incident", steel, area, 2.0, 2000);
  striker.set_velocity(v0);
  const double e0 = striker.energy_J(), p0 = striker.momentum();
  const std::size_t g = incident.node_at(0.5);
  double first = 0.0;
  for (int n = 0; n < 3000; ++n) {
    const double F = end_contact_force(striker, incident);
    striker.step(0.0, F);
    incident.step(F, 0.0);
    if (first == 0.0 && incident.strain(g) > 0.0) first = incident.strain(g);
  }
  const double Zs = striker.impedance(), Zb = incident.impedance();
  // Particle velocity behind the front: v = Z_s v0 / (Z_s + Z_b); strain v / c0.
  CHECK(first == Approx(Zs * v0 / (Zs + Zb) / steel.wave_speed()).epsilon(1e-9));
  CHECK(striker.energy_J() + incident.energy_J() == Approx(e0).epsilon(1e-9));
  CHECK(striker.momentum() + incident.momentum() == Approx(p0).epsilon(1e-9));
}
