// The SHPB coupling: the striker's energy ends up in the bars and the specimen (work of the
// faces) with nothing created or lost; face forces reconstructed from the gauge signals, shifted by
// the known travel times, agree with the true face forces (bars without dispersion); the reduction
// on an elastic specimen; `kolsky reduce` on a lab's CSV.
#include <catch2/catch.hpp>
#include <algorithm>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "reduce_command.hpp"
#include "run/scene_run.hpp"
#include "shpb_design.hpp"
#include "wave_reduction.hpp"
#include "support.hpp"
#include "viscoelastic_sls.hpp"

using namespace kolsky;

namespace {

// A 10 x 10 mm bonded mortar plate between 10 mm steel bars; a 0.1 m striker (pulse 38.7 us) at the
// given speed, gauges 0.3 m from the faces (58 us away: the incident and reflected pulses do not
// overlap there), sampled at every bar step (1 GHz here): the incident face of so small a specimen
// carries contact-scale jitter above 5 MHz, which a 10 MHz oscilloscope cannot follow (measured RMS
// difference 13 % of the peak at 10 MHz against 0.8 % at full rate; the transmitted face, smoothed by
// the specimen, 0.26 % at either rate).
std::string shpb_scene(double striker_m_s, double stop_us, const std::string& striker_length = "0.1 m",
                       const std::string& gauge = "0.3 m", double T_MPa = 24, double C_MPa = 48) {
  std::string t = test::platen_scene(2, 10.0, "", T_MPa, C_MPa, 10.0, 0.01);
  // Replace the platen by the bars.
  t.replace(t.find("[platen]"), t.find("[stop]") - t.find("[platen]"),
            "[shpb]\nbar_diameter = \"10 mm\"\nincident_length = \"2 m\"\ntransmitted_length = \"2 m\"\n"
            "incident_gauge = \"" + gauge + "\"\ntransmitted_gauge = \"" + gauge +
                "\"\nsample_rate = 1e9\n[shpb.striker]\nlength = \"" + striker_length + "\"\nvelocity = " +
                std::to_string(striker_m_s) + "\n[damping]\nalpha = 0.05\n");
  t.replace(t.find("[stop]\nstrain"), std::string::npos, "[stop]\ntime = \"" + std::to_string(stop_us) + " us\"\n");
  return t;
}

// The same plate with bonds that cannot break (T = C = 100 GPa): a linear elastic specimen.
std::string elastic_shpb_scene(double striker_m_s, double stop_us, const std::string& striker_length,
                               const std::string& gauge) {
  return shpb_scene(striker_m_s, stop_us, striker_length, gauge, 1e5, 1e5);
}

double interpolate(const std::vector<double>& t, const std::vector<double>& y, double at) {
  if (at <= t.front() || at >= t.back()) return 0.0;
  const auto k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), at) - t.begin());
  const double w = (at - t[k - 1]) / (t[k] - t[k - 1]);
  return y[k - 1] + w * (y[k] - y[k - 1]);
}

}  // namespace

TEST_CASE("SHPB coupling: striker energy = bar waves + work on the specimen, gauges give the face forces",
          "[shpb]") {
  const auto parsed = parse_scene(test::write_scene(shpb_scene(5.0, 200.0), "shpb"));
  SceneRun<2> run(parsed);
  run.runner.progress = false;
  const auto res = run.runner.run();
  INFO(res.status);
  REQUIRE_FALSE(res.aborted());
  const auto& b = test::shpb_of(run);
  const auto& L = run.sim.ledger;
  // Energy: what the striker had is in the bars or went into the specimen through the faces (measured
  // 1e-5 of it: the faces' work and the bars' end flux use the same forces and displacements, so only
  // the trapezoidal rule's step-to-step error remains; 1 % would catch a lost or doubled step). And the
  // specimen's own ledger closes on that work.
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

namespace {

// Least-squares slope of y against x over the points where lo <= y <= hi, on the rising branch
// (before the peak of y).
double slope_between(const std::vector<double>& x, const std::vector<double>& y, double lo, double hi) {
  const auto peak = static_cast<std::size_t>(std::max_element(y.begin(), y.end()) - y.begin());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k <= peak; ++k)
    if (y[k] >= lo && y[k] <= hi) {
      sx += x[k];
      sy += y[k];
      sxx += x[k] * x[k];
      sxy += x[k] * y[k];
      ++n;
    }
  REQUIRE(n > 10);
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

namespace {

// The lab's reduction of an elastic plate between the bars (its scene `text`) against the plate's
// quasi-static modulus E_qs and its true face forces: the modulus within 5 %, equilibrium after the
// first transits, the 1- and 2-wave stresses within 2 % of the peak. `sign` -1: a tension bar, its
// reduction tension positive, its face forces (compression positive) negative.
void check_elastic_reduction(const std::string& text, const std::string& stem, double E_qs, double sign) {
  const auto parsed = parse_scene(test::write_scene(text, stem));
  SceneRun<2> run(parsed);
  run.runner.progress = false;
  REQUIRE_FALSE(run.runner.run().aborted());
  const auto& b = test::shpb_of(run);
  std::int64_t broken = 0;
  for (auto k : run.sim.broken) broken += k;
  REQUIRE(broken == 0);
  const BarSignals sig = b.recorded_signals();
  const ReductionSetup setup = b.reduction_setup();
  const auto red = reduce_shpb(sig, setup);
  // 3-wave strain against the transmitted (1-wave) stress: the specimen's modulus within 5 %.
  const double E_shpb = slope_between(red.strain_3wave, red.stress_1wave_Pa, 0.2 * red.peak_stress_Pa,
                                      0.8 * red.peak_stress_Pa);
  INFO("E quasi-static " << E_qs << " Pa, from the bars " << E_shpb << " Pa; plateau rate " << red.plateau_rate);
  CHECK(E_shpb == Approx(E_qs).epsilon(0.05));
  // Equilibrium after the first transits, on the loading branch, with the transit time L_s / c from
  // the quasi-static modulus and the specimen's density. The pulse is a step (no pulse shaper): it
  // sets the specimen ringing, and the ringing decays slowly at alpha_d = 0.05, so R < 0.05 holds on
  // average from 8 transits (measured 0.010 in compression) and everywhere from 16 (measured 0.021;
  // 0.058 between).
  double mass = 0.0;
  for (double m : run.sim.particles.mass) mass += m;
  const double rho = mass / (setup.specimen_area_m2 * setup.specimen_length_m);
  const double transit = setup.specimen_length_m / std::sqrt(E_qs / rho);
  double mean_R = 0.0, worst_late = 0.0;
  std::size_t nR = 0;
  for (std::size_t k = 0; k < red.time_s.size() && red.time_s[k] <= red.peak_time_s; ++k) {
    if (red.time_s[k] > 8.0 * transit) mean_R += red.R[k], ++nR;
    if (red.time_s[k] > 16.0 * transit) worst_late = std::max(worst_late, red.R[k]);
  }
  REQUIRE(nR > 10);
  mean_R /= static_cast<double>(nR);
  INFO("R: mean " << mean_R << " after 8 transits (" << 8.0 * transit << " s), worst " << worst_late << " after 16");
  CHECK(mean_R < 0.05);
  CHECK(worst_late < 0.05);
  // 1- and 2-wave stresses against the true face forces over the same window (within 2 % of the peak).
  const auto& rows = run.recorder.rows();
  const int c_t = run.recorder.column("shpb_time"), c_in = run.recorder.column("shpb_incident_face_force"),
            c_tr = run.recorder.column("shpb_transmitted_face_force");
  const double t0 = red.incident_arrival_at_gauge_s + b.incident_gauge_m() / setup.incident_bar.wave_speed_m_s;
  double worst1 = 0.0, worst2 = 0.0;
  for (const auto& r : rows) {
    const double t = r[c_t] - t0;
    if (t < 8.0 * transit || t > red.peak_time_s) continue;  // in equilibrium, loading
    const double s1 = interpolate(red.time_s, red.stress_1wave_Pa, t), s2 = interpolate(red.time_s, red.stress_2wave_Pa, t);
    if (s1 < 0.2 * red.peak_stress_Pa) continue;
    const double true1 = sign * r[c_tr] / setup.specimen_area_m2,
                 true2 = sign * 0.5 * (r[c_in] + r[c_tr]) / setup.specimen_area_m2;
    worst1 = std::max(worst1, std::abs(s1 - true1) / red.peak_stress_Pa);
    worst2 = std::max(worst2, std::abs(s2 - true2) / red.peak_stress_Pa);
  }
  INFO("worst 1-wave difference " << worst1 << ", 2-wave " << worst2 << " (of the peak stress)");
  CHECK(worst1 < 0.02);
  CHECK(worst2 < 0.02);
  // Energy: what the pulses say the specimen took (W_i - W_r - W_t) against the faces' own work,
  // int (F_in v_in - F_tr v_tr) dt from the run's series, up to the reduction's last face time.
  const int c_vi = run.recorder.column("shpb_incident_face_velocity"), c_vt = run.recorder.column("shpb_transmitted_face_velocity");
  double work = 0.0, last_t = 0.0, last_p = 0.0;
  bool first = true;
  for (const auto& r : rows) {
    const double t = r[c_t] - t0;
    if (t < 0.0 || t > red.time_s.back()) continue;
    const double p = r[c_in] * r[c_vi] - r[c_tr] * r[c_vt];
    if (!first) work += 0.5 * (p + last_p) * (t - last_t);
    first = false;
    last_t = t;
    last_p = p;
  }
  const double absorbed = red.absorbed_energy_J.back();
  INFO("pulses: incident " << red.incident_energy_J << " J, reflected " << red.reflected_energy_J << " J, transmitted "
                           << red.transmitted_energy_J << " J; the specimen took " << absorbed << " J, the faces did "
                           << work << " J");
  CHECK(absorbed == Approx(red.incident_energy_J - red.reflected_energy_J - red.transmitted_energy_J)
                        .margin(1e-3 * red.incident_energy_J));
  // Measured within 0.09 % of the incident energy (compression, tension, unlike bars): the gauges'
  // face forces are within 0.1 % of the true ones here; 0.5 % holds that with margin.
  CHECK(std::abs(absorbed - work) < 5e-3 * red.incident_energy_J);
}

// The plate's quasi-static modulus (bonds that cannot break) from a slow platen test: compression,
// or tension between glued platens (`extra` = "test = \"tension\"\n").
double quasi_static_modulus(const std::string& extra, const std::string& stem) {
  std::string platen = test::platen_scene(2, 10.0, "", 1e5, 1e5, 1.0, 4e-4);
  platen.insert(platen.find("[stop]"), extra);
  const auto qs = parse_scene(test::write_scene(platen, stem));
  SceneRun<2> a(qs);
  a.runner.progress = false;
  REQUIRE_FALSE(a.runner.run().aborted());
  const auto& pl = test::platen_of(a);
  return slope_between(pl.curve_strain(), pl.curve_stress_Pa(), 0.2 * pl.peak().stress_Pa, 0.9 * pl.peak().stress_Pa);
}

}  // namespace

TEST_CASE("SHPB on an elastic, unbreakable specimen: modulus, equilibrium, 1- and 2-wave stresses", "[shpb]") {
  // A long pulse (0.5 m striker: 193 us, many transits of the 10 mm plate), gauges 1 m from the faces
  // so that the incident and reflected pulses stay apart there.
  check_elastic_reduction(elastic_shpb_scene(1.0, 420.0, "0.5 m", "1 m"), "elastic_shpb", quasi_static_modulus("", "elastic_qs"),
                          1.0);
}

TEST_CASE("SHPB with an aluminium transmitted bar behind a steel incident bar: each bar's own impedance in the reduction",
          "[shpb]") {
  // A soft specimen's lab answer: a lower-impedance transmitted bar (aluminium, 70 GPa, 2700 kg/m^3,
  // 12 mm: impedance 0.50 of the steel bar's) for a stronger transmitted signal. The reduction with
  // each bar's E, c0 and area against the true face forces and the plate's modulus, at the like
  // bars' tolerances.
  std::string text = elastic_shpb_scene(1.0, 420.0, "0.5 m", "1 m");
  text.insert(text.find("[shpb.striker]"), "[shpb.transmitted_bar]\nE = \"70 GPa\"\ndensity = 2700\npoisson = 0.33\ndiameter = \"12 mm\"\n");
  check_elastic_reduction(text, "elastic_shpb_unlike", quasi_static_modulus("", "elastic_qs_unlike"), 1.0);
  // The bars as the run made them: each its own wave speed, and the transmitted gauge where asked.
  SceneRun<2> probe(parse_scene(test::write_scene(text, "elastic_shpb_unlike_probe")));
  const auto& b = test::shpb_of(probe);
  CHECK(b.reduction_setup().transmitted_bar.wave_speed_m_s == Approx(std::sqrt(70e9 / 2700.0)));
  CHECK(b.reduction_setup().transmitted_bar.area_m2 == Approx(b.bar_area_m2() * 1.2));
}

TEST_CASE("SHPB with a viscoelastic transmitted bar: its measured table brings the transmitted force back to the face",
          "[shpb][viscoelastic]") {
  // A PMMA-like transmitted bar (a standard linear solid, tests/viscoelastic_sls.hpp: 3 GPa relaxed,
  // 5 GPa unrelaxed, tau 5 us), its gauge 0.3 m from the face: the gauge records the face's force
  // pulse as that bar carries it (the closed form's table, 4,000 rows to 5 MHz). The reduction with
  // the table against the true transmitted face force; without it (an elastic bar of the nominal
  // 3 GPa) the 1-wave stress is what the lossy bar let through.
  const test::StandardLinearSolid sls;
  const auto dir = test::temp_dir("viscoelastic_shpb");
  std::filesystem::create_directories(dir);
  sls.write_table(dir + "/pmma.csv", 5e6, 4000);
  std::string text = elastic_shpb_scene(1.0, 420.0, "0.5 m", "1 m");
  text.replace(text.find("transmitted_gauge = \"1 m\""), 25, "transmitted_gauge = \"0.3 m\"");
  text.insert(text.find("[shpb.striker]"), "[shpb.transmitted_bar]\nE = \"3 GPa\"\ndensity = 1190\npoisson = 0.35\npropagation = \"" +
                                                dir + "/pmma.csv\"\n");
  SceneRun<2> run(parse_scene(test::write_scene(text, "viscoelastic_shpb")));
  run.runner.progress = false;
  REQUIRE_FALSE(run.runner.run().aborted());
  const auto& b = test::shpb_of(run);
  const ReductionSetup setup = b.reduction_setup();
  REQUIRE(setup.transmitted_bar.propagation);
  const auto with_table = reduce_shpb(b.recorded_signals(), setup);
  ReductionSetup elastic = setup;
  elastic.transmitted_bar.propagation.reset();
  const auto without = reduce_shpb(b.recorded_signals(), elastic);
  const auto& rows = run.recorder.rows();
  const int c_t = run.recorder.column("shpb_time"), c_tr = run.recorder.column("shpb_transmitted_face_force");
  const double t0 = with_table.incident_arrival_at_gauge_s + b.incident_gauge_m() / setup.incident_bar.wave_speed_m_s;
  double peak = 0.0;
  for (const auto& r : rows) peak = std::max(peak, r[c_tr] / setup.specimen_area_m2);
  auto worst = [&](const ReducedCurves& red) {
    double w = 0.0;
    for (const auto& r : rows) {
      const double t = r[c_t] - t0;
      if (t < 0.0 || t > red.time_s.back()) continue;
      w = std::max(w, std::abs(interpolate(red.time_s, red.stress_1wave_Pa, t) - r[c_tr] / setup.specimen_area_m2) / peak);
    }
    return w;
  };
  INFO("1-wave stress against the true transmitted face stress, worst per the peak " << peak / 1e6 << " MPa: with the table "
                                                                                       << worst(with_table) << ", without " << worst(without));
  // Measured 1.2 % with the table (its own 0.12 %, tests/test_viscoelastic_bar.cpp, and the emulated
  // face's contact jitter); 46 % without.
  CHECK(worst(with_table) < 0.02);
  CHECK(worst(without) > 0.1);
}

TEST_CASE("SHTB on an elastic specimen glued to the bars: the tension reduction recovers the modulus and the face stresses",
          "[shpb][tension]") {
  // The same plate glued to both faces and pulled by a tensile pulse (the striker tube on the
  // incident bar's flange), against its modulus between glued platens pulled apart; the
  // compression reduction's tolerances.
  std::string text = elastic_shpb_scene(1.0, 420.0, "0.5 m", "1 m");
  text.insert(text.find("[shpb.striker]"), "test = \"tension\"\n");
  const double E_tension = quasi_static_modulus("test = \"tension\"\n", "elastic_qs_tension");
  const double E_compression = quasi_static_modulus("bedding = \"0.5 mm\"\nmu_c = 80\n", "elastic_qs_compression");
  // The plate's bonds are linear springs both ways: between platens that hold its faces alike (glued
  // and pulled; bedded as deep, sticking and pushed) it is as stiff in tension as in compression.
  // Measured 4.864 and 4.860 GPa; 1 %: the few touching pairs without a bond, which push only.
  // (Frictionless platens without bedding give 4.08 GPa: the rough faces seat, the ends spread.)
  INFO("E between glued platens " << E_tension << " Pa, in compression " << E_compression << " Pa");
  CHECK(E_tension == Approx(E_compression).epsilon(0.01));
  check_elastic_reduction(text, "elastic_shtb", E_tension, -1.0);
}

TEST_CASE("kolsky reduce: a lab's CSV of bridge voltages gives the run's own reduction", "[shpb][input]") {
  // Emulated gauges written as a lab would record them: time in us, bridge output in volts (half
  // bridge, gauge factor 2.1, 10 V excitation, gain 100), compression negative.
  const auto scene = test::write_scene(shpb_scene(5.0, 200.0), "reduce_csv");
  const auto out = test::temp_dir("reduce_csv");
  REQUIRE(test::run_kolsky(scene, out).status == 0);
  const auto parsed = parse_scene(scene);
  SceneRun<2> run(parsed);  // the same bars and specimen, to read their geometry
  const auto& b = test::shpb_of(run);
  ReduceOptions own{out + "/run.h5", out + "/own.csv", false, ""};
  std::ostringstream o;
  auto* old = std::cout.rdbuf(o.rdbuf());
  const int status_h5 = reduce_command(own);
  std::cout.rdbuf(old);
  REQUIRE(status_h5 == 0);
  // The run file's gauges, as volts.
  hid_t f = H5Fopen((out + "/run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  auto read = [&](const char* n) {
    hid_t d = H5Dopen2(f, n, H5P_DEFAULT);
    hid_t s = H5Dget_space(d);
    std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(s);
    H5Dclose(d);
    return v;
  };
  const auto t = read("/shpb/gauges/time"), ei = read("/shpb/gauges/incident_strain"), et = read("/shpb/gauges/transmitted_strain");
  H5Fclose(f);
  const double volts_per_strain = 100.0 * 10.0 * 2.1 * 0.5;
  const std::string csv = out + "/lab.csv", toml = out + "/lab.toml";
  {
    std::ofstream c(csv);
    c.precision(17);
    c << "# scope export\nt_us,ch1,ch2\n";
    for (std::size_t k = 0; k < t.size(); ++k) c << t[k] * 1e6 << "," << -ei[k] * volts_per_strain << "," << -et[k] * volts_per_strain << "\n";
    std::ofstream m(toml);
    m.precision(17);
    m << "[signals]\nfile = \"lab.csv\"\ntime_column = \"t_us\"\nincident_column = \"ch1\"\ntransmitted_column = \"ch2\"\n"
         "time_unit = \"1 us\"\nkind = \"voltage\"\ncompression = \"negative\"\n[signals.bridge]\nexcitation_volts = 10\n"
         "gauge_factor = 2.1\nbridge_factor = 0.5\ngain = 100\n[bars]\nE = "
      << b.incident().material().E_Pa << "\ndensity = " << b.incident().material().density_kg_m3 << "\narea = " << b.bar_area_m2()
      << "\nincident_gauge = " << b.incident_gauge_m() << "\ntransmitted_gauge = " << b.transmitted_gauge_m()
      << "\n[specimen]\nlength = " << b.specimen_length_m() << "\narea = " << b.specimen_area_m2() << "\n";
  }
  std::ostringstream o2;
  old = std::cout.rdbuf(o2.rdbuf());
  const int status_csv = reduce_command({toml, out + "/lab-reduced.csv", false, ""});
  std::cout.rdbuf(old);
  INFO(o.str() << o2.str());
  REQUIRE(status_csv == 0);
  // Same numbers: the printed plateau and strength agree to the digits printed.
  auto field = [](const std::string& s, const std::string& key) {
    const auto p = s.find(key);
    REQUIRE(p != std::string::npos);
    return std::stod(s.substr(p + key.size()));
  };
  CHECK(field(o2.str(), "plateau strain rate ") == Approx(field(o.str(), "plateau strain rate ")).epsilon(1e-5));
  CHECK(field(o2.str(), "dynamic strength ") == Approx(field(o.str(), "dynamic strength ")).epsilon(1e-5));
  // Bad lab files are named with their line.
  {
    std::ofstream c(csv, std::ios::app);
    c << "1e9,oops,0\n";
  }
  std::ostringstream e3;
  auto* olderr = std::cerr.rdbuf(e3.rdbuf());
  const int bad = reduce_command({toml, "", false, ""});
  std::cerr.rdbuf(olderr);
  CHECK(bad == 2);
  CHECK_THAT(e3.str(), Catch::Contains("lab.csv:") && Catch::Contains("expected a number") && Catch::Contains("oops"));
}

TEST_CASE("the SHPB design helper: 1D estimates, and the rate a run then achieves", "[shpb]") {
  // The formulas on round numbers: steel bars (c0 5172 m/s, E 210 GPa, A 1e-4 m^2), a 10 mm specimen
  // of 1e-4 m^2 failing at 20 MPa and 0.005, c_s 2000 m/s, 200 1/s.
  ShpbDesignInput in;
  in.target_rate_per_s = 200.0;
  in.specimen_length_m = 0.01;
  in.specimen_area_m2 = 1e-4;
  in.specimen_wave_speed_m_s = 2000.0;
  in.strength_Pa = 20e6;
  in.failure_strain = 0.005;
  in.bar_E_Pa = 210e9;
  in.bar_wave_speed_m_s = 5172.0;
  in.bar_area_m2 = 1e-4;
  in.striker_wave_speed_m_s = 5172.0;
  in.incident_length_m = 2.0;
  const auto d = design_shpb(in);
  const double eps_t = 20e6 / 210e9;
  CHECK(d.transmitted_strain_at_peak == Approx(eps_t));
  CHECK(d.striker_velocity_m_s == Approx(200.0 * 0.01 + 2.0 * 5172.0 * eps_t));
  CHECK(d.equilibrium_time_s == Approx(4.0 * 0.01 / 2000.0));
  CHECK(d.pulse_duration_s == Approx(2e-5 + 0.005 / 200.0));
  CHECK(d.striker_length_m == Approx(0.5 * 5172.0 * d.pulse_duration_s));
  CHECK_FALSE(d.needs_pulse_shaper);  // 25 us to failure against 20 us to equilibrium
  CHECK(d.max_equilibrium_rate_per_s == Approx(0.005 / 2e-5));
  CHECK(d.shaper.diameter_m == 0.0);  // no impedances given: no shaper sized
  in.failure_strain = 0.003;          // 15 us: it would fail before equilibrium
  CHECK(design_shpb(in).needs_pulse_shaper);

  // On the emulated bar: the 10 mm elastic plate (quasi-static E 4.08 GPa, c_s 1700 m/s from the
  // elastic test above), designed for 300 1/s with 'strength' E x 0.004: the run's plateau rate is
  // within 20 % of the target (measured 339 1/s, +13 %: the mean over the plateau sits above the
  // rate at the peak, which the estimate aims at).
  const std::string text = elastic_shpb_scene(1.0, 300.0, "0.3 m", "1 m");
  const auto path = test::write_scene(text, "design");
  const auto parsed = parse_scene(path);
  SceneRun<2> probe(parsed);
  const auto& b = test::shpb_of(probe);
  ShpbDesignInput e = b.design_input();
  e.target_rate_per_s = 300.0;
  e.specimen_wave_speed_m_s = 1700.0;
  e.strength_Pa = 4.08e9 * 0.004;
  e.failure_strain = 0.004;
  const auto plan = design_shpb(e);
  const auto designed = parse_scene(path, {"shpb.striker.velocity=" + std::to_string(plan.striker_velocity_m_s),
                                           "shpb.striker.length=" + std::to_string(plan.striker_length_m)});
  SceneRun<2> run(designed);
  run.runner.progress = false;
  REQUIRE_FALSE(run.runner.run().aborted());
  const auto& rb = test::shpb_of(run);
  const auto red = reduce_shpb(rb.recorded_signals(), rb.reduction_setup());
  INFO("striker " << plan.striker_velocity_m_s << " m/s, " << plan.striker_length_m << " m: plateau " << red.plateau_rate
                  << " 1/s for a target of 300");
  CHECK(red.plateau_rate == Approx(300.0).epsilon(0.2));

  // The same plate in front of the 12 mm aluminium transmitted bar (impedance 0.50 of the steel
  // bar's): the design counts the transmitted bar's E A and c0, and the run lands as near the
  // target as with like bars (measured below).
  std::string unlike_text = text;
  unlike_text.insert(unlike_text.find("[shpb.striker]"),
                     "[shpb.transmitted_bar]\nE = \"70 GPa\"\ndensity = 2700\npoisson = 0.33\ndiameter = \"12 mm\"\n");
  const auto unlike_path = test::write_scene(unlike_text, "design_unlike");
  SceneRun<2> unlike_probe(parse_scene(unlike_path));
  ShpbDesignInput u = test::shpb_of(unlike_probe).design_input();
  u.target_rate_per_s = 300.0;
  u.specimen_wave_speed_m_s = 1700.0;
  u.strength_Pa = 4.08e9 * 0.004;
  u.failure_strain = 0.004;
  const auto unlike_plan = design_shpb(u);
  SceneRun<2> unlike_run(parse_scene(unlike_path, {"shpb.striker.velocity=" + std::to_string(unlike_plan.striker_velocity_m_s),
                                                   "shpb.striker.length=" + std::to_string(unlike_plan.striker_length_m)}));
  unlike_run.runner.progress = false;
  REQUIRE_FALSE(unlike_run.runner.run().aborted());
  const auto unlike_red = reduce_shpb(test::shpb_of(unlike_run).recorded_signals(), test::shpb_of(unlike_run).reduction_setup());
  // The design aims at the rate when the specimen reaches its failure strain and strength (here the
  // elastic plate's 0.004 and E x 0.004); the plateau's mean sits above it by the rate's fall with
  // the stress, (c_i (EA)_t/(EA)_i + c_t) eps_t / L, larger here than with like bars.
  const auto at_peak = [](const ReducedCurves& r) {
    std::size_t k = 0;
    while (k + 1 < r.strain_3wave.size() && r.strain_3wave[k] < 0.004) ++k;
    return r.rate_3wave[k];
  };
  INFO("unlike bars: striker " << unlike_plan.striker_velocity_m_s << " m/s (like bars " << plan.striker_velocity_m_s
                               << "): plateau " << unlike_red.plateau_rate << " 1/s, at the failure strain " << at_peak(unlike_red)
                               << " (like bars " << at_peak(red) << ")");
  CHECK(unlike_plan.striker_velocity_m_s != Approx(plan.striker_velocity_m_s).epsilon(0.01));
  // Measured 297.2 1/s with either pair of bars at the failure strain (1 % low: the 1D estimate);
  // the plateau means 339 and 409 1/s.
  CHECK(at_peak(unlike_red) == Approx(300.0).epsilon(0.05));
  CHECK(at_peak(red) == Approx(300.0).epsilon(0.05));
}

TEST_CASE("emulated gauge dispersion is undone by the reduction's Pochhammer-Chree correction", "[shpb][dispersion]") {
  // 50 mm bars (dispersion matters at the pulse's rise), the 10 mm elastic plate, gauges 1.9 m away
  // (the record long enough, 800 us, for the loading to reach the transmitted gauge well before its end);
  // the gauges read the bars' surface (phase and M1 M2 amplitude of the first mode).
  std::string text = elastic_shpb_scene(2.0, 800.0, "0.5 m", "1.9 m");
  text.replace(text.find("bar_diameter = \"10 mm\""), 22, "bar_diameter = \"50 mm\"\nemulate_dispersion = true");
  text.replace(text.find("sample_rate = 1e9"), 17, "sample_rate = 1e8");
  const auto parsed = parse_scene(test::write_scene(text, "dispersive"));
  SceneRun<2> run(parsed);
  run.runner.progress = false;
  REQUIRE_FALSE(run.runner.run().aborted());
  const auto& b = test::shpb_of(run);
  ReductionSetup setup = b.reduction_setup();  // the full correction on, as the run sets it
  REQUIRE(setup.dispersion == DispersionCorrection::phase_and_amplitude);
  const auto ideal_g = b.gauges(), real_g = b.recorded_gauges();
  const BarSignals ideal{ideal_g.time_s, ideal_g.incident_strain, ideal_g.transmitted_strain, b.incident_gauge_m(),
                         b.transmitted_gauge_m()};
  const BarSignals real{real_g.time_s, real_g.incident_strain, real_g.transmitted_strain, b.incident_gauge_m(),
                        b.transmitted_gauge_m()};
  const auto corrected = reduce_shpb(real, setup);
  setup.dispersion = DispersionCorrection::phase;
  const auto phase_only = reduce_shpb(real, setup);
  setup.dispersion = DispersionCorrection::none;
  const auto truth = reduce_shpb(ideal, setup);
  const auto raw = reduce_shpb(real, setup);
  // Compare the 1-wave stress curves over the loading branch (RMS, relative to the peak).
  auto rms = [&](const ReducedCurves& r) {
    double s = 0.0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < truth.time_s.size() && truth.time_s[k] <= truth.peak_time_s; ++k, ++n) {
      const double d = (k < r.stress_1wave_Pa.size() ? r.stress_1wave_Pa[k] : 0.0) - truth.stress_1wave_Pa[k];
      s += d * d;
    }
    return std::sqrt(s / n) / truth.peak_stress_Pa;
  };
  INFO("1-wave stress RMS difference from the non-dispersive gauges: raw " << rms(raw) << ", phase only " << rms(phase_only)
                                                                           << ", phase and amplitude " << rms(corrected)
                                                                           << "; transmitted energy above the 0.6 d/L cut-off "
                                                                           << corrected.above_top_transmitted);
  // The unshaped pulse's sharp rise carries energy above the amplitude cut-off (54 kHz here: measured
  // 0.3 % of the transmitted gauge's), which no surface reading tells and the correction removes;
  // what is left is of the order of the root of that share (Parseval; measured RMS 4.3 % of the peak
  // against 5.5 %). Uncorrected 4.8 %; the phase alone 2.6 % (it keeps the fast components the
  // surface under-reads, at their reading).
  CHECK(rms(corrected) < std::sqrt(corrected.above_top_transmitted));
  CHECK(rms(corrected) < rms(raw));
  CHECK(corrected.above_top_transmitted > 1e-3);  // the removed share is reported
}

TEST_CASE("a pulse shaper sized by the design helper brings the small concrete into equilibrium at 50 1/s",
          "[shpb][design][concrete]") {
  // cases/shpb/small-2d.toml (50 x 50 mm concrete, 50 mm bars) designed for 50 1/s as the rate ladder
  // does it (strength 9.3 MPa, failure strain 0.003, c_s 2000 m/s). A step pulse loads the 50 mm
  // specimen faster than it equilibrates (measured R = 0.40 at the peak, 1.7 transits after arrival);
  // the sized copper disc ramps the load over the four transits t_eq = 100 us and the peak comes in
  // equilibrium (measured R = 0.011 at 101 us). Its apparent strength falls with R (9.78 -> 7.99 MPa):
  // the step pulse's excess is inertia, not material.
  const std::string scene = std::string(KOLSKY_SOURCE_DIR) + "/cases/shpb/small-2d.toml";
  const auto parsed = parse_scene(scene);
  SceneRun<2> probe(parsed);
  ShpbDesignInput in = test::shpb_of(probe).design_input();
  in.target_rate_per_s = 50.0;
  in.specimen_wave_speed_m_s = 2000.0;
  in.strength_Pa = 9.3e6;
  in.failure_strain = 0.003;
  const auto plan = design_shpb(in);
  REQUIRE(plan.needs_pulse_shaper);
  INFO("striker " << plan.striker_velocity_m_s << " m/s, " << plan.striker_length_m << " m; disc "
                  << plan.shaper.diameter_m * 1e3 << " x " << plan.shaper.thickness_m * 1e3 << " mm");
  std::vector<std::string> sets = {"shpb.striker.velocity=" + std::to_string(plan.striker_velocity_m_s),
                                   "shpb.striker.length=" + std::to_string(plan.striker_length_m)};
  auto reduce = [&](const std::vector<std::string>& overrides) {
    SceneRun<2> run(parse_scene(scene, overrides));
    run.runner.progress = false;
    REQUIRE_FALSE(run.runner.run().aborted());
    return reduce_shpb(test::shpb_of(run).recorded_signals(), test::shpb_of(run).reduction_setup());
  };
  const auto step = reduce(sets);
  sets.push_back("shpb.pulse_shaper.diameter=" + std::to_string(plan.shaper.diameter_m));
  sets.push_back("shpb.pulse_shaper.thickness=" + std::to_string(plan.shaper.thickness_m));
  const auto shaped = reduce(sets);
  INFO("step pulse: R " << step.R_at_peak << ", " << step.peak_stress_Pa / 1e6 << " MPa, plateau " << step.plateau_rate
                        << " 1/s; shaped: R " << shaped.R_at_peak << ", " << shaped.peak_stress_Pa / 1e6
                        << " MPa at " << shaped.peak_time_s * 1e6 << " us, plateau " << shaped.plateau_rate << " 1/s");
  CHECK(step.R_at_peak > 0.2);
  CHECK(shaped.R_at_peak < 0.05);  // the lab's equilibrium criterion (docs/model.md section 8)
  CHECK(shaped.peak_stress_Pa < step.peak_stress_Pa);
  // Both near the target: the 1D estimate aims at the step pulse's plateau (measured 54 1/s); the ramp
  // holds a lower mean rate while the specimen equilibrates (measured 42 1/s).
  CHECK(step.plateau_rate == Approx(50.0).epsilon(0.15));
  CHECK(shaped.plateau_rate == Approx(50.0).epsilon(0.25));
}
