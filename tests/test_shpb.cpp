// The SHPB coupling (issue 4): the striker's energy ends up in the bars and the specimen (work of the
// faces) with nothing created or lost; face forces reconstructed from the gauge signals, shifted by
// the known travel times, agree with the true face forces (bars without dispersion).
#include <catch2/catch.hpp>
#include <cmath>

#include "scene_run.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

// A 10 x 10 mm bonded mortar plate between 10 mm steel bars; a 0.1 m striker (pulse 38.7 us) at the
// given speed, gauges 0.3 m from the faces (58 us away: the incident and reflected pulses do not
// overlap there), sampled at every bar step (1 GHz here): the incident face of so small a specimen
// carries contact-scale jitter above 5 MHz, which a 10 MHz oscilloscope cannot follow (measured RMS
// difference 13 % of the peak at 10 MHz against 0.8 % at full rate; the transmitted face, smoothed by
// the specimen, 0.26 % at either rate).
std::string shpb_scene(double striker_m_s, double stop_us) {
  std::string t = test::platen_scene(2, 10.0, "", 24, 48, 10.0, 0.01);
  // Replace the platen by the bars.
  t.replace(t.find("[platen]"), t.find("[stop]") - t.find("[platen]"),
            "[shpb]\nbar_diameter = \"10 mm\"\nincident_length = \"2 m\"\ntransmitted_length = \"2 m\"\n"
            "incident_gauge = \"0.3 m\"\ntransmitted_gauge = \"0.3 m\"\nsample_rate = 1e9\n[shpb.striker]\nlength = \"0.1 m\"\nvelocity = " +
                std::to_string(striker_m_s) + "\n[damping]\nalpha = 0.05\n");
  t.replace(t.find("[stop]\nstrain"), std::string::npos, "[stop]\ntime = \"" + std::to_string(stop_us) + " us\"\n");
  return t;
}

double interpolate(const std::vector<double>& t, const std::vector<double>& y, double at) {
  if (at <= t.front() || at >= t.back()) return 0.0;
  const auto k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), at) - t.begin());
  const double w = (at - t[k - 1]) / (t[k] - t[k - 1]);
  return y[k - 1] + w * (y[k] - y[k - 1]);
}

}  // namespace

TEST_CASE("SHPB coupling: striker energy = bar waves + work on the specimen; gauges give the face forces",
          "[shpb]") {
  const auto parsed = parse_scene(test::write_scene(shpb_scene(5.0, 200.0), "shpb"));
  SceneRun<2> run(parsed);
  run.runner.progress = false;
  const auto res = run.runner.run();
  INFO(res.status);
  REQUIRE_FALSE(res.aborted());
  const auto& b = *run.shpb;
  const auto& L = run.sim.ledger;
  // Energy: what the striker had is in the bars or went into the specimen through the faces (the
  // issue's bound 1 %; measured 1e-5: the faces' work and the bars' end flux use the same forces and
  // displacements). And the specimen's own ledger closes on that work.
  const double e0 = b.striker_energy_J();
  INFO("striker " << e0 << " J, bars " << b.bar_energy_J() << " J, faces' work " << L.work_walls_J << " J");
  CHECK(L.work_walls_J > 0.01 * e0);  // the specimen took a real share
  CHECK(std::abs(e0 - b.bar_energy_J() - L.work_walls_J) < 1e-3 * e0);
  CHECK(std::abs(L.residual_J()) < 0.01 * L.work_walls_J);

  // Face forces from the gauges: F_in(t) = E A (eps_I(t - d/c0) + eps_R(t + d/c0)), F_tr(t) = E A
  // eps_T(t + d/c0), each pulse taken in its window at the gauge.
  const auto& g = b.gauges();
  const double c0 = b.incident().wave_speed(), EA = b.incident().material().E_Pa * b.bar_area_m2();
  const double d_in = b.incident_gauge_m(), d_tr = b.transmitted_gauge_m();
  // The incident pulse reaches the incident gauge at (L_in - d_in)/c0; reflected pulses arrive 2 d_in/c0 later.
  const double t_arrive = (b.incident().length_m() - d_in) / c0, t_reflect = t_arrive + 2.0 * d_in / c0;
  auto eps_I = [&](double tau) { return tau < t_reflect ? interpolate(g.time_s, g.incident_strain, tau) : 0.0; };
  auto eps_R = [&](double tau) { return tau >= t_reflect ? interpolate(g.time_s, g.incident_strain, tau) : 0.0; };
  const auto& rows = run.recorder.rows();
  const int c_t = run.recorder.column("shpb_time"), c_in = run.recorder.column("shpb_incident_face_force"),
            c_tr = run.recorder.column("shpb_transmitted_face_force");
  double peak_in = 0.0, peak_tr = 0.0, err2_in = 0.0, err2_tr = 0.0;
  std::size_t n = 0;
  for (const auto& r : rows) {
    const double t = r[c_t];
    if (t + d_in / c0 >= g.time_s.back() || t + d_tr / c0 >= g.time_s.back()) continue;
    const double F_in = EA * (eps_I(t - d_in / c0) + eps_R(t + d_in / c0));
    const double F_tr = EA * interpolate(g.time_s, g.transmitted_strain, t + d_tr / c0);
    peak_in = std::max(peak_in, std::abs(r[c_in]));
    peak_tr = std::max(peak_tr, std::abs(r[c_tr]));
    err2_in += (F_in - r[c_in]) * (F_in - r[c_in]);
    err2_tr += (F_tr - r[c_tr]) * (F_tr - r[c_tr]);
    ++n;
  }
  REQUIRE(n > 100);
  const double rms_in = std::sqrt(err2_in / n) / peak_in, rms_tr = std::sqrt(err2_tr / n) / peak_tr;
  INFO("RMS difference / peak: incident face " << rms_in << ", transmitted face " << rms_tr);
  CHECK(peak_tr > 0.1 * peak_in);  // the pulse went through the specimen
  CHECK(rms_in < 0.01);
  CHECK(rms_tr < 0.01);
}
