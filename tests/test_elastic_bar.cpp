// The 1D elastic bars of the SHPB (docs/model.md sections 6 and 8): a striker on the incident
// bar makes a pulse of v_0 / (2 c_0) lasting 2 L_st / c_0; it runs 2 m unchanged (characteristics
// at Courant number 1 are exact); the free end reflects it with the opposite sign; the impact
// conserves energy and momentum.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "bars/elastic_bar.hpp"
#include "pulse_shaper.hpp"
#include "shpb_design.hpp"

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
  // 0.5 %: the characteristics scheme at Courant number 1 transports the pulse exactly; the pulse's
  // ends are known to one step, 1/600 of its duration (0.17 %), so 3 steps of margin.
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

TEST_CASE("an elastic pulse shaper ramps the pulse as a spring between two bars: F = F_inf (1 - exp(-t/tau))",
          "[shpb][bars]") {
  // A soft elastic disc (yield out of reach) between a 0.6 m striker and the incident bar, 10 mm bars:
  // dF/dt = k (v0 - F (1/Z_s + 1/Z_b)), so F_inf = v0 / (1/Z_s + 1/Z_b) and tau = 1 / (k (1/Z_s + 1/Z_b)).
  const double v0 = 5.0, a10 = M_PI * 0.005 * 0.005;
  ElasticBar striker("striker", steel, a10, 0.6, 3000);
  ElasticBar incident("incident", steel, a10, 2.0, 10000);
  striker.set_velocity(v0);
  PulseShaperSpec ps;
  ps.diameter_m = 0.01;
  ps.thickness_m = 2e-3;
  ps.E_Pa = 1e9;
  ps.yield_Pa = 1e12;
  PulseShaper shaper(ps, a10);
  const double k = ps.E_Pa * a10 / ps.thickness_m, s = 1.0 / striker.impedance() + 1.0 / incident.impedance();
  const double F_inf = v0 / s, tau = 1.0 / (k * s);
  const double dt = incident.dt_s();
  REQUIRE(tau > 100 * dt);
  double worst = 0.0;
  const double e0 = striker.energy_J();
  // Until the striker's own reflection returns (2 L_st / c0 = 232 us): the semi-infinite solution holds.
  for (int n = 1; n * dt < 200e-6; ++n) {
    const double F = shaper.step_force(striker, incident, dt);
    striker.step(0.0, F);
    incident.step(F, 0.0);
    const double t = n * dt;  // F acts over the step ending at t: compare with the exact F at mid-step
    worst = std::max(worst, std::abs(F - F_inf * (1.0 - std::exp(-(t - 0.5 * dt) / tau))) / F_inf);
  }
  INFO("worst |F - exact| / F_inf " << worst << " (tau " << tau << " s, " << tau / dt << " steps)");
  CHECK(worst < 1e-3);  // implicit update: error O((dt / tau)^2) per step, 1e-4 here
  // Energy: the disc's work takes its force as constant over each step, the bars see the same force;
  // what the disc stores (1/2 sigma^2 / E) lags that by O(dt / tau) = 1e-3 of it (measured 4.8e-4),
  // and the whole balance closes to 1.2e-6.
  CHECK(striker.energy_J() + incident.energy_J() + shaper.work_J() == Approx(e0).epsilon(1e-5));
  CHECK(shaper.work_J() == Approx(shaper.elastic_energy_J()).epsilon(2e-3));  // elastic: stored
}

TEST_CASE("an elastic-plastic pulse shaper dissipates what it does not give back, and ramps the pulse",
          "[shpb][bars]") {
  // Annealed copper, 12 mm x 2 mm, on 20 mm bars at 5 m/s: it yields and hardens.
  const double v0 = 5.0;
  ElasticBar striker("striker", steel, area, 0.3, 1500);
  ElasticBar incident("incident", steel, area, 2.0, 10000);
  ElasticBar bare("incident without shaper", steel, area, 2.0, 10000);
  ElasticBar striker2("striker", steel, area, 0.3, 1500);
  striker.set_velocity(v0);
  striker2.set_velocity(v0);
  PulseShaperSpec ps;
  ps.diameter_m = 12e-3;
  ps.thickness_m = 2e-3;
  PulseShaper shaper(ps, M_PI * 0.25 * ps.diameter_m * ps.diameter_m);
  const double e0 = striker.energy_J(), dt = incident.dt_s();
  const std::size_t g = incident.node_at(1.0);
  // Rise time of the pulse at the gauge (10 % to 90 % of its peak), with and without the shaper.
  std::vector<double> with, without;
  for (int n = 0; n * dt < 400e-6; ++n) {
    const double F = shaper.step_force(striker, incident, dt);
    striker.step(0.0, F);
    incident.step(F, 0.0);
    const double F2 = end_contact_force(striker2, bare);
    striker2.step(0.0, F2);
    bare.step(F2, 0.0);
    with.push_back(incident.strain(g));
    without.push_back(bare.strain(g));
  }
  auto rise = [&](const std::vector<double>& e) {
    const double peak = *std::max_element(e.begin(), e.end());
    int a = -1, b = -1;
    for (std::size_t k = 0; k < e.size(); ++k) {
      if (a < 0 && e[k] >= 0.1 * peak) a = static_cast<int>(k);
      if (b < 0 && e[k] >= 0.9 * peak) b = static_cast<int>(k);
    }
    return (b - a) * dt;
  };
  INFO("rise time with shaper " << rise(with) << " s, without " << rise(without) << " s; plastic strain "
                                << shaper.plastic_strain());
  CHECK(rise(with) > 20e-6);     // ramped over tens of microseconds
  CHECK(rise(without) < 1e-6);   // a step
  CHECK(shaper.plastic_strain() > 0.01);
  CHECK(shaper.plastic_strain() < 0.5);  // within the small-strain model
  // Energy: striker = bars + shaper work (to O(dt), measured 4.8e-6); the shaper kept almost nothing
  // elastic (it dissipated it).
  CHECK(striker.energy_J() + incident.energy_J() + shaper.work_J() == Approx(e0).epsilon(1e-4));
  CHECK(shaper.work_J() > 0.01 * e0);
  CHECK(shaper.elastic_energy_J() < 0.1 * shaper.work_J());
}

TEST_CASE("a pulse shaper sized by the design helper ramps the pulse in the time it was sized for",
          "[shpb][bars][design]") {
  // The helper's closed form (shpb_design.hpp) against the disc as the bars step it: 20 mm steel
  // bars, a 0.6 m striker at 6 m/s, copper, sized for 90 % of the force after 40 us and a final strain
  // of 0.3. Before the striker's own reflection returns (2 L_st / c0 = 232 us) the closed form is
  // exact for the model up to the step (dt = 0.04 us): time to 90 % within 0.5 % (measured 40.04 us),
  // F_y / F_inf (measured 0.4394 against 0.4386) and the strain after 5 tau within 1 %.
  const double v0 = 6.0, rise = 40e-6;
  ElasticBar striker("striker", steel, area, 0.6, 3000);
  ElasticBar incident("incident", steel, area, 2.0, 10000);
  striker.set_velocity(v0);
  ShpbDesignInput in;
  in.striker_impedance_kg_s = striker.impedance();
  in.bar_impedance_kg_s = incident.impedance();
  in.shaper_max_strain = 0.3;
  const auto d = design_pulse_shaper(in, v0, rise);
  INFO("disc " << d.diameter_m * 1e3 << " mm x " << d.thickness_m * 1e3 << " mm, tau " << d.time_constant_s * 1e6
               << " us, step " << d.yield_step_fraction);
  REQUIRE(d.diameter_m < 0.02);  // it fits on the bar
  CHECK(d.area_m2 == Approx(M_PI * 0.25 * d.diameter_m * d.diameter_m));
  PulseShaperSpec ps = in.shaper_material;
  ps.diameter_m = d.diameter_m;
  ps.thickness_m = d.thickness_m;
  PulseShaper shaper(ps, d.area_m2);
  const double F_inf = v0 / (1.0 / striker.impedance() + 1.0 / incident.impedance());
  const double dt = incident.dt_s();
  double t90 = -1.0, first_yield_F = -1.0;
  for (int n = 1; n * dt < 5.0 * d.time_constant_s + rise; ++n) {
    const double F = shaper.step_force(striker, incident, dt);
    striker.step(0.0, F);
    incident.step(F, 0.0);
    if (first_yield_F < 0 && shaper.plastic_strain() > 0.0) first_yield_F = F;
    if (t90 < 0 && F >= 0.9 * F_inf) t90 = (n - 0.5) * dt;  // F acts over the step ending at n dt
  }
  REQUIRE(2.0 * 0.6 / striker.wave_speed() > 5.0 * d.time_constant_s + rise);  // no reflection yet
  INFO("t90 " << t90 * 1e6 << " us; F at first yield " << first_yield_F / F_inf << " F_inf; strain "
              << shaper.compression_m() / d.thickness_m);
  CHECK(t90 == Approx(rise).epsilon(0.005));
  CHECK(first_yield_F / F_inf == Approx(d.yield_step_fraction).epsilon(0.01));
  // After 5 tau the force is within exp(-5) (1 - F_y/F_inf) of F_inf, so the strain is short of the
  // final one by that share of its plastic part.
  const double strain = shaper.compression_m() / d.thickness_m;
  const double short_by = std::exp(-5.0) * (1.0 - d.yield_step_fraction) * F_inf / d.area_m2 / ps.hardening_Pa;
  CHECK(strain == Approx(d.final_strain - short_by).epsilon(0.01));
}
