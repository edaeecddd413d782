// The SHPB reduction on laboratory records whose answer is known (tests/lab_signals.hpp: a specimen
// in equilibrium flowing at 40 MPa): a clean record, and the defects real records carry -- a
// bridge's offset, noise, pulses that overlap at the gauge, semicolons and decimal commas.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include "io/figure_python.hpp"
#include "io/run_file_reader.hpp"
#include "io/scene_reader.hpp"
#include "lab_record.hpp"
#include "lab_signals.hpp"
#include "low_pass.hpp"
#include "reduce_command.hpp"
#include "support.hpp"
#include "wave_reduction.hpp"

using namespace kolsky;

namespace {

struct Reduced {
  ReducedCurves curves;
  LabRecordReading reading;
};

Reduced reduce_lab(const std::string& toml) {
  BarSignals sig;
  ReductionSetup setup;
  SceneReader r(toml);
  Reduced out;
  out.reading = read_lab_record(r, sig, setup);
  r.finish();
  out.curves = reduce_shpb(sig, setup);
  return out;
}

// The command's exit status and what it printed.
struct Said {
  int status = 0;
  std::string out, err;
};
Said run_reduce(const std::string& toml, bool allow_overlap) {
  std::ostringstream o, e;
  auto* old_out = std::cout.rdbuf(o.rdbuf());
  auto* old_err = std::cerr.rdbuf(e.rdbuf());
  ReduceOptions options{toml, toml + "-reduced.csv", allow_overlap, ""};
  const int status = reduce_command(options);
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  return {status, o.str(), e.str()};
}

}  // namespace

TEST_CASE("a clean lab record reduces to the specimen's flow stress and strain rate", "[shpb][lab]") {
  const auto dir = test::temp_dir("lab-clean");
  const test::SyntheticShpb s;
  const auto red = reduce_lab(test::write_lab_files(s, test::synthesise(s), dir, "clean"));
  INFO("peak " << red.curves.peak_stress_Pa / 1e6 << " MPa, plateau rate " << red.curves.plateau_rate << " 1/s (flow "
               << s.flow_rate_per_s() << " 1/s), R at the peak " << red.curves.R_at_peak);
  // The 1-wave stress on the transmitted bar is the flow stress: 0.1 % (the CSV's 10 digits and the
  // interpolation between samples).
  CHECK(red.curves.peak_stress_Pa == Approx(s.yield_Pa).epsilon(1e-3));
  // The plateau (3-wave rate above 80 % of its peak) is the flow at 2 c0 / L (eps_I - eps_T), and the
  // top of the pulse's rise: 2 %.
  CHECK(red.curves.plateau_rate == Approx(s.flow_rate_per_s()).epsilon(0.02));
  CHECK(red.curves.R_at_peak < 0.01);
  CHECK_FALSE(red.curves.overlap);
  CHECK(red.reading.delimiter == ',');
  CHECK_FALSE(red.reading.decimal_comma);
  // The figure page: its data beside it (the conditioned record and the windows the reduction used),
  // and the page itself where matplotlib is installed.
  ReduceOptions options{dir + "/clean.toml", dir + "/clean-reduced.csv", false, ""};
  options.figures_dir = dir + "/figures";
  std::ostringstream o;
  auto* old = std::cout.rdbuf(o.rdbuf());
  const int status = reduce_command(options);
  std::cout.rdbuf(old);
  INFO(o.str());
  REQUIRE(status == 0);
  std::ifstream windows(options.figures_dir + "/windows.json");
  std::stringstream w;
  w << windows.rdbuf();
  CHECK(w.str().find("\"reflected_window\": \"nominal\"") != std::string::npos);
  CHECK(std::filesystem::file_size(options.figures_dir + "/signals.csv") > 100000);
  CHECK(std::filesystem::file_size(options.figures_dir + "/reduced.csv") > 100000);
  if (!find_figure_python().empty()) {
    CHECK(std::filesystem::exists(options.figures_dir + "/reduction.png"));
    CHECK(std::filesystem::exists(options.figures_dir + "/reduction.svg"));
  }
}

TEST_CASE("a bridge's offset is removed from the record's quiet start", "[shpb][lab]") {
  const auto dir = test::temp_dir("lab-offset");
  test::SyntheticShpb s;
  const auto clean = reduce_lab(test::write_lab_files(s, test::synthesise(s), dir, "clean"));
  s.offset = 2e-5;  // 2 % of the incident pulse: an unbalanced bridge
  const auto shifted = test::synthesise(s);
  const auto raw = reduce_lab(test::write_lab_files(s, shifted, dir, "raw", ',', false, "baseline = \"none\"\n"));
  const auto fixed = reduce_lab(test::write_lab_files(s, shifted, dir, "fixed"));
  INFO("peak clean " << clean.curves.peak_stress_Pa / 1e6 << ", raw " << raw.curves.peak_stress_Pa / 1e6 << ", conditioned "
                     << fixed.curves.peak_stress_Pa / 1e6 << " MPa; R at the peak " << raw.curves.R_at_peak << " raw, "
                     << fixed.curves.R_at_peak << " conditioned; baseline " << fixed.reading.incident.offset << " over "
                     << fixed.reading.incident.samples << " samples");
  // Uncorrected, the offset shifts the stresses and breaks the equilibrium the record has.
  CHECK(std::abs(raw.curves.peak_stress_Pa / clean.curves.peak_stress_Pa - 1.0) > 0.02);
  // Removed: the offset read back to 1e-9 (it is exact in a noiseless record) and the clean answer
  // to 0.1 %.
  CHECK(fixed.reading.baseline_removed);
  CHECK(fixed.reading.incident.offset == Approx(s.offset).epsilon(1e-6));
  CHECK(fixed.curves.peak_stress_Pa == Approx(clean.curves.peak_stress_Pa).epsilon(1e-3));
  CHECK(fixed.curves.plateau_rate == Approx(clean.curves.plateau_rate).epsilon(1e-3));
  CHECK(fixed.curves.R_at_peak < 0.01);
}

TEST_CASE("noise of 1 % of the incident pulse leaves the peak read on the smoothed curve within its own bound", "[shpb][lab]") {
  const auto dir = test::temp_dir("lab-noise");
  test::SyntheticShpb s;
  const auto clean = reduce_lab(test::write_lab_files(s, test::synthesise(s), dir, "clean"));
  s.noise_rms = 1e-5;  // 1 % of the incident pulse, on each channel
  const auto noisy = test::synthesise(s);
  const auto raw = reduce_lab(test::write_lab_files(s, noisy, dir, "raw", ',', false, "peak_smoothing = \"0 us\"\n"));
  const auto smoothed = reduce_lab(test::write_lab_files(s, noisy, dir, "smoothed"));
  const auto plateau = reduce_lab(test::write_lab_files(s, noisy, dir, "plateau", ',', false, "peak = \"plateau\"\n"));
  INFO("peak clean " << clean.curves.peak_stress_Pa / 1e6 << ", raw " << raw.curves.peak_stress_Pa / 1e6 << ", smoothed "
                     << smoothed.curves.peak_stress_Pa / 1e6 << " MPa; noise read in the baseline window "
                     << smoothed.reading.transmitted.noise_rms);
  // The raw maximum is the noise's: several sigma above the flow stress.
  CHECK(raw.curves.peak_stress_Pa > 1.02 * clean.curves.peak_stress_Pa);
  // The baseline window measures the noise (1e-5) to 10 % (its ~900 samples).
  CHECK(smoothed.reading.transmitted.noise_rms == Approx(s.noise_rms).epsilon(0.1));
  // The transmitted signal is small (1.07e-4 on the plateau: the noise is 9 % of it), and each
  // sample of the 1-wave stress carries E A_b / A_s x 1e-5 = 3.7 MPa of noise. The reduction
  // averages over a fifth of the transmitted pulse's rise, n samples: the noise falls by sqrt(n);
  // the largest of the smoothed plateau's values stays within 4 of those sigma (with independent
  // windows every n samples over the 5,000 of the plateau, a 1 % chance to exceed it; the seed is fixed).
  // Measured: a rise of 7.2 us, 14 samples, +9.2 % against the bound's 10.0 % (the raw peak: +25 %).
  CHECK(smoothed.reading.smoothing == "chosen");
  const double n = std::round(smoothed.reading.rise_s / 5.0 * s.sample_rate_hz);
  const double sigma = s.bar_E_Pa / s.area_ratio() * s.noise_rms / std::sqrt(n);
  INFO("averaged over " << n << " samples (rise " << smoothed.reading.rise_s * 1e6 << " us): bound " << 4.0 * sigma / 1e6 << " MPa");
  CHECK(smoothed.curves.peak_stress_Pa > clean.curves.peak_stress_Pa);
  CHECK(smoothed.curves.peak_stress_Pa < clean.curves.peak_stress_Pa + 4.0 * sigma);
  // signals.peak = "plateau": the mean of the raw 1-wave stress over the span where the smoothed
  // curve stays above that mean less 4.5 sigma -- the flat top, M samples, whose mean carries
  // sigma_raw / sqrt(M) of noise; within 4 of those of the flow stress.
  const double sigma_raw = s.bar_E_Pa / s.area_ratio() * s.noise_rms;
  const double M = static_cast<double>(plateau.curves.peak_top_samples);
  INFO("plateau: " << M << " samples from " << plateau.curves.peak_top_from_s * 1e6 << " to " << plateau.curves.peak_top_to_s * 1e6
                   << " us, mean " << plateau.curves.peak_stress_Pa / 1e6 << " MPa; its noise " << sigma_raw / std::sqrt(M) / 1e6);
  CHECK(M > 1000.0);
  CHECK(std::abs(plateau.curves.peak_stress_Pa - clean.curves.peak_stress_Pa) < 4.0 * sigma_raw / std::sqrt(M));
  CHECK(plateau.curves.peak_smoothed_max_Pa == Approx(smoothed.curves.peak_stress_Pa));
}

TEST_CASE("pulses that overlap at the incident gauge are refused, with the distance that keeps them apart", "[shpb][lab]") {
  const auto dir = test::temp_dir("lab-overlap");
  test::SyntheticShpb s;
  s.incident_gauge_m = s.transmitted_gauge_m = 0.2;  // 2 d / c0 = 77 us against a 150 us pulse
  const auto toml = test::write_lab_files(s, test::synthesise(s), dir, "near");
  const Said refused = run_reduce(toml, false);
  INFO(refused.err);
  CHECK(refused.status == 2);
  CHECK(refused.err.find("overlap at the incident gauge 0.2 m from the face") != std::string::npos);
  CHECK(refused.err.find("--allow-overlap") != std::string::npos);
  const Said allowed = run_reduce(toml, true);
  INFO(allowed.err << allowed.out);
  CHECK(allowed.status == 0);
  CHECK(allowed.err.find("warning") != std::string::npos);
  // 1 m away the same pulse stays apart.
  s.incident_gauge_m = s.transmitted_gauge_m = 1.0;
  CHECK(run_reduce(test::write_lab_files(s, test::synthesise(s), dir, "far"), false).status == 0);
}

TEST_CASE("semicolon- and tab-separated records with decimal commas read as the comma file", "[shpb][lab][input]") {
  const auto dir = test::temp_dir("lab-delimiters");
  const test::SyntheticShpb s;
  const auto record = test::synthesise(s);
  const auto comma = reduce_lab(test::write_lab_files(s, record, dir, "comma"));
  const auto semicolon = reduce_lab(test::write_lab_files(s, record, dir, "semicolon", ';', true));
  const auto tab = reduce_lab(test::write_lab_files(s, record, dir, "tab", '\t', true));
  CHECK(semicolon.reading.delimiter == ';');
  CHECK(semicolon.reading.decimal_comma);
  CHECK(tab.reading.delimiter == '\t');
  CHECK(tab.reading.decimal_comma);
  // The same digits: the same numbers, exactly.
  CHECK(semicolon.curves.peak_stress_Pa == comma.curves.peak_stress_Pa);
  CHECK(tab.curves.plateau_rate == comma.curves.plateau_rate);
  const Said said = run_reduce(test::write_lab_files(s, record, dir, "said", ';', true), false);
  CHECK(said.status == 0);
  CHECK(said.out.find("read as ';'-separated with decimal commas") != std::string::npos);
}

TEST_CASE("the zero-phase low-pass widens a Gaussian pulse as convolution says and cuts white noise by its bandwidth",
          "[shpb][lab]") {
  // A Gaussian pulse (sigma 10 us) in the middle of a 10 MHz record: a Gaussian gain is a Gaussian
  // kernel, so the filtered pulse is the Gaussian of sigma^2 + sigma_k^2 with the same area, centred
  // where it was (to 1e-6 of its height: the transform's round-off and the tails at the ends).
  // White noise falls to sqrt(B 2 f_c dt), B the noise bandwidth; the filtered noise has some
  // 2 x 0.75 x 16,000 x 0.02 = 480 independent samples in the window read, so its rms is known to
  // 1/sqrt(2 x 480) = 3.2 %: three of those.
  const double dt = 1e-7, fc = 100e3, s0 = 10e-6;
  const std::size_t n = 20000;
  std::vector<double> t(n), pulse(n), noise(n), expected(n);
  std::mt19937 rng(3);
  std::normal_distribution<double> white(0.0, 1.0);
  const double sk = low_pass_kernel_sigma_s(fc), s1 = std::sqrt(s0 * s0 + sk * sk);
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = static_cast<double>(k) * dt;
    const double u = t[k] - 1e-3;
    pulse[k] = std::exp(-0.5 * u * u / (s0 * s0));
    expected[k] = s0 / s1 * std::exp(-0.5 * u * u / (s1 * s1));
    noise[k] = white(rng);
  }
  const auto filtered = low_pass(pulse, dt, fc);
  double worst = 0.0;
  for (std::size_t k = 0; k < n; ++k) worst = std::max(worst, std::abs(filtered[k] - expected[k]));
  INFO("kernel sigma " << sk * 1e6 << " us, worst departure " << worst);
  CHECK(worst < 1e-6);
  const auto quiet = low_pass(noise, dt, fc);
  double sum2 = 0.0;
  for (std::size_t k = n / 10; k < n - n / 10; ++k) sum2 += quiet[k] * quiet[k];
  const double rms = std::sqrt(sum2 / static_cast<double>(n - 2 * (n / 10)));
  CHECK(rms == Approx(std::sqrt(low_pass_noise_bandwidth() * 2.0 * fc * dt)).epsilon(0.1));
}

TEST_CASE("a noisy record low-passed at 100 kHz reads its peak within the filtered noise's bound", "[shpb][lab]") {
  const auto dir = test::temp_dir("lab-filter");
  test::SyntheticShpb s;
  const auto clean = reduce_lab(test::write_lab_files(s, test::synthesise(s), dir, "clean"));
  const auto clean_filtered =
      reduce_lab(test::write_lab_files(s, test::synthesise(s), dir, "clean-filtered", ',', false, "low_pass = \"100 kHz\"\n"));
  s.noise_rms = 1e-5;
  const auto filtered =
      reduce_lab(test::write_lab_files(s, test::synthesise(s), dir, "noisy-filtered", ',', false, "low_pass = \"100 kHz\"\n"));
  INFO("peak clean " << clean.curves.peak_stress_Pa / 1e6 << ", clean filtered " << clean_filtered.curves.peak_stress_Pa / 1e6
                     << ", noisy filtered " << filtered.curves.peak_stress_Pa / 1e6 << " MPa; rise "
                     << filtered.reading.rise_unfiltered_s * 1e6 << " -> " << filtered.reading.rise_filtered_s * 1e6
                     << " us; transmitted noise after the filter " << filtered.reading.transmitted.noise_rms << "; smoothing "
                     << filtered.reading.smoothing << " " << filtered.reading.rise_s * 1e6);
  // On a clean record the filter leaves the plateau as it is (no overshoot): 0.1 %.
  CHECK(clean_filtered.curves.peak_stress_Pa == Approx(clean.curves.peak_stress_Pa).epsilon(1e-3));
  // The noise left, sqrt(0.753 x 2 x 100 kHz / 10 MHz) = 0.123 of it, read in the baseline window
  // (900 samples, some 13.5 independent ones after the filter: its rms known to 1/sqrt(27) = 19 %;
  // two of those). Measured 0.89 of it.
  const double left = s.noise_rms * std::sqrt(low_pass_noise_bandwidth() * 0.02);
  CHECK(filtered.reading.transmitted.noise_rms == Approx(left).epsilon(0.4));
  // Its largest excursion on the plateau within 4 of its sigma: E A_b / A_s x 1.23e-6 = 0.46 MPa.
  // Measured +3.4 % against the bound's 4.6 % (the raw peak: +33 %).
  const double sigma = s.bar_E_Pa / s.area_ratio() * left;
  CHECK(std::abs(filtered.curves.peak_stress_Pa - clean.curves.peak_stress_Pa) < 4.0 * sigma);
}

TEST_CASE("a tension bar's record reduces tension positive, from a lab's CSV and from a run", "[shpb][lab][tension]") {
  // The synthetic record pulled instead of pushed (every signal negated), described as a tension
  // record: the same numbers as the compression one, exactly.
  const auto dir = test::temp_dir("lab-tension");
  const test::SyntheticShpb s;
  auto record = test::synthesise(s);
  const auto pushed = reduce_lab(test::write_lab_files(s, record, dir, "pushed"));
  for (auto* channel : {&record.incident, &record.transmitted})
    for (double& v : *channel) v = -v;
  const auto pulled = reduce_lab(test::write_lab_files(s, record, dir, "pulled", ',', false, "loading = \"tension\"\n"));
  CHECK(pulled.curves.peak_stress_Pa == pushed.curves.peak_stress_Pa);
  CHECK(pulled.curves.plateau_rate == pushed.curves.plateau_rate);
  // An SHTB run's own gauges through `kolsky reduce`: the run's reduction, tension positive.
  const std::string scene = std::string(KOLSKY_SOURCE_DIR) + "/cases/tension/shtb-3d.toml";
  const auto run = test::run_kolsky(scene, dir + "/run", 0,
                                    {"particles.generate.r_min=1.2 mm", "particles.generate.r_max=1.6 mm",
                                     "mesostructure.min_gap=1.2 mm", "stop.time=200 us"});
  INFO(run.out << run.err);
  REQUIRE(run.status == 0);
  const RunFileReader f(dir + "/run/run.h5");
  const Said said = run_reduce(dir + "/run/run.h5", false);
  INFO(said.out << said.err);
  REQUIRE(said.status == 0);
  CHECK(said.out.find("dynamic tensile strength") != std::string::npos);
  const double own = f.number("/meta", "shpb_peak_stress_Pa");
  CHECK(own > 0.0);
  std::ostringstream expected;
  expected << "dynamic tensile strength " << own / 1e6 << " MPa";
  CHECK(said.out.find(expected.str()) != std::string::npos);
}

TEST_CASE("an aluminium transmitted bar behind a steel incident bar: each bar's own constants, and the energies balance",
          "[shpb][lab]") {
  // [bars.transmitted]: 70 GPa, 2700 kg/m^3, 25 mm behind the 20 mm steel bar (impedance 0.52 of
  // it): the transmitted strain is 1.9 times the like bars' for the same specimen.
  const auto dir = test::temp_dir("lab-unlike");
  test::SyntheticShpb s;
  s.transmitted_E_Pa = 70e9;
  s.transmitted_density = 2700.0;
  s.transmitted_diameter_m = 0.025;
  const auto record = test::synthesise(s);
  const auto toml = test::write_lab_files(s, record, dir, "unlike");
  const auto red = reduce_lab(toml);
  const double absorbed = red.curves.absorbed_energy_J.back();
  INFO("peak " << red.curves.peak_stress_Pa / 1e6 << " MPa, plateau " << red.curves.plateau_rate << " 1/s (flow "
               << s.flow_rate_per_s() << " 1/s); energies: incident " << red.curves.incident_energy_J << " J, reflected "
               << red.curves.reflected_energy_J << " J, transmitted " << red.curves.transmitted_energy_J << " J, absorbed "
               << absorbed << " J against the specimen's work " << record.work_at(red.curves.time_s.back()) << " J by then");
  // The like bars' tolerances (the clean record above).
  CHECK(red.curves.peak_stress_Pa == Approx(s.yield_Pa).epsilon(1e-3));
  CHECK(red.curves.plateau_rate == Approx(s.flow_rate_per_s()).epsilon(0.02));
  CHECK(red.curves.R_at_peak < 0.01);
  // What the pulses say the specimen took is the work the model did on it by the record's last face
  // time, A_s L int sigma d eps (measured 1e-5 apart; 1e-3 covers the 10 MHz samples of the rise,
  // the 10-digit CSV and the 10 ns steps of the work's record).
  CHECK(absorbed == Approx(record.work_at(red.curves.time_s.back())).epsilon(1e-3));
  // Told that the 25 mm transmitted bar is steel (a wrong bar in the description), the transmitted
  // pulse carries three times the energy it did, more than the specimen left: the command says the
  // energies do not balance.
  std::string text;
  {
    std::ifstream in(toml);
    std::stringstream b;
    b << in.rdbuf();
    text = b.str();
  }
  text.replace(text.find("[bars.transmitted]"), text.find("[specimen]") - text.find("[bars.transmitted]"),
               "[bars.transmitted]\ndiameter = \"25 mm\"\n");
  const std::string wrong = dir + "/wrong.toml";
  std::ofstream(wrong) << text;
  const auto said = run_reduce(wrong, false);
  INFO(said.out << said.err);
  CHECK(said.status == 0);
  CHECK(said.out.find("the energies do not balance") != std::string::npos);
  CHECK(run_reduce(toml, false).out.find("the energies do not balance") == std::string::npos);
}

TEST_CASE("the reflected pulse found by cross-correlation corrects a bar's nominal wave speed", "[shpb][lab]") {
  // The description's bar density 3 % high (c0 1.5 % low, the round trip 2 d / c0 5.8 us late at
  // 1 m): the reflected window starts late and the rates carry the wrong c0. Cross-correlating the
  // incident front's slope with the record finds the true round trip, hence c0; a given
  // reflected_start does the same by hand.
  const auto dir = test::temp_dir("lab-align");
  const test::SyntheticShpb s;
  const auto record = test::synthesise(s);
  const auto with = [&](const std::string& stem, const std::string& extra) {
    const auto toml = test::write_lab_files(s, record, dir, stem, ',', false, extra);
    std::ifstream in(toml);
    std::stringstream b;
    b << in.rdbuf();
    std::string text = b.str();
    text.replace(text.find("density = 7850"), 14, "density = 8085.5");
    std::ofstream(toml) << text;
    return toml;
  };
  const auto nominal = reduce_lab(with("nominal", ""));
  const auto found = reduce_lab(with("found", "reflected_window = \"correlate\"\n"));
  const double true_start_us = (s.pretrigger_s + 2.0 * s.incident_gauge_m / s.c0()) * 1e6;
  const auto given = reduce_lab(with("given", "reflected_start = \"" + std::to_string(true_start_us) + " us\"\n"));
  INFO("c0 true " << s.c0() << " m/s; nominal " << nominal.curves.incident_wave_speed_m_s << ", found "
                  << found.curves.incident_wave_speed_m_s << ", given " << given.curves.incident_wave_speed_m_s
                  << "; plateau rate: true " << s.flow_rate_per_s() << ", nominal " << nominal.curves.plateau_rate << ", found "
                  << found.curves.plateau_rate << ", given " << given.curves.plateau_rate);
  CHECK(std::string(found.curves.reflected_window) == "correlated");
  // The incident pulse's foot is found to a fraction of a sample (its 20 us rise extrapolated), and
  // the round trip with it: c0 to 0.1 %.
  CHECK(found.curves.incident_wave_speed_m_s == Approx(s.c0()).epsilon(1e-3));
  CHECK(given.curves.incident_wave_speed_m_s == Approx(s.c0()).epsilon(1e-3));
  CHECK(nominal.curves.incident_wave_speed_m_s == Approx(s.c0() / std::sqrt(1.03)).epsilon(1e-6));
  // The rates: the clean record's 2 % once the round trip is found; off by more than the c0 error
  // with the nominal one.
  CHECK(found.curves.plateau_rate == Approx(s.flow_rate_per_s()).epsilon(0.02));
  CHECK(given.curves.plateau_rate == Approx(found.curves.plateau_rate).epsilon(2e-3));
  CHECK(std::abs(nominal.curves.plateau_rate / s.flow_rate_per_s() - 1.0) >
        std::abs(found.curves.plateau_rate / s.flow_rate_per_s() - 1.0) + 0.01);
}

TEST_CASE("a drifting bridge is levelled by a line fitted to the quiet start", "[shpb][lab]") {
  // A drift of 0.04 strain/s on both channels (4e-5 over the 1 ms record, 4 % of the incident pulse and
  // a third of the transmitted plateau by its end): a constant offset removed leaves the ramp in the
  // stresses; signals.baseline = "linear" removes it.
  const auto dir = test::temp_dir("lab-drift");
  test::SyntheticShpb s;
  const auto clean = reduce_lab(test::write_lab_files(s, test::synthesise(s), dir, "clean"));
  s.drift_per_s = 0.04;
  const auto drifting = test::synthesise(s);
  const auto offset_only = reduce_lab(test::write_lab_files(s, drifting, dir, "offset"));
  const auto levelled = reduce_lab(test::write_lab_files(s, drifting, dir, "linear", ',', false, "baseline = \"linear\"\n"));
  INFO("peak clean " << clean.curves.peak_stress_Pa / 1e6 << ", offset removed " << offset_only.curves.peak_stress_Pa / 1e6
                     << ", line removed " << levelled.curves.peak_stress_Pa / 1e6 << " MPa; slope read "
                     << levelled.reading.transmitted.slope_per_s << " /s; plateau rate clean " << clean.curves.plateau_rate
                     << ", line removed " << levelled.curves.plateau_rate);
  // The slope of a noiseless line is read exactly (to the CSV's 10 digits).
  CHECK(levelled.reading.transmitted.slope_per_s == Approx(0.04).epsilon(1e-4));
  CHECK(levelled.reading.incident.slope_per_s == Approx(0.04).epsilon(1e-4));
  // The clean answers back, as for a constant offset (0.1 %); the offset alone leaves the ramp.
  CHECK(levelled.curves.peak_stress_Pa == Approx(clean.curves.peak_stress_Pa).epsilon(1e-3));
  CHECK(levelled.curves.plateau_rate == Approx(clean.curves.plateau_rate).epsilon(1e-3));
  CHECK(std::abs(offset_only.curves.peak_stress_Pa / clean.curves.peak_stress_Pa - 1.0) > 0.05);
}

TEST_CASE("a record dispersed by 50 mm bars is corrected to the specimen's stress, phase and amplitude", "[shpb][lab][dispersion]") {
  // 50 mm steel bars, gauges 1 m from the faces, a 40 mm x 20 mm specimen, a trapezoid with 5 us
  // ramps at the incident gauge: its front reaches the face rung, and the reflected and transmitted
  // pulses reach their gauges dispersed and read on the bars' surface (tests/lab_signals.hpp). The
  // 1-wave stress against the specimen's own, over the record, per its 40 MPa flow stress.
  const auto dir = test::temp_dir("lab-dispersive");
  test::SyntheticShpb s;
  s.bar_diameter_m = 0.05;
  s.specimen_diameter_m = 0.04;
  s.specimen_length_m = 0.02;
  s.rise_s = 5e-6;
  s.dispersive = true;
  const auto record = test::synthesise(s);
  const auto reduce_with = [&](const std::string& mode) {
    return reduce_lab(test::write_lab_files(s, record, dir, mode, ',', false,
                                            "dispersion = \"" + mode + "\"\n"));
  };
  const auto none = reduce_with("none"), phase = reduce_with("phase"), full = reduce_with("phase_and_amplitude");
  auto rms = [&](const Reduced& red) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < red.curves.time_s.size(); ++k) {
      const auto j = static_cast<std::size_t>(red.curves.time_s[k] / 1e-8);
      if (j >= record.specimen_stress_Pa.size()) break;
      const double d = red.curves.stress_1wave_Pa[k] - record.specimen_stress_Pa[j];
      sum += d * d;
      ++n;
    }
    return std::sqrt(sum / static_cast<double>(n)) / s.yield_Pa;
  };
  INFO("1-wave stress RMS per the flow stress: uncorrected " << rms(none) << ", phase " << rms(phase) << ", phase and amplitude "
                                                             << rms(full) << "; peak " << none.curves.peak_stress_Pa / 1e6 << ", "
                                                             << phase.curves.peak_stress_Pa / 1e6 << ", "
                                                             << full.curves.peak_stress_Pa / 1e6 << " MPa; share removed "
                                                             << full.curves.above_top_transmitted);
  // Measured: RMS 5.7 % uncorrected, 3.5 % phase, 2.7 % phase and amplitude; the peak +19.6 %, +11.2 %,
  // +5.9 % (the front's content above the 54 kHz cut-off, 0.5 % of the transmitted gauge's energy, is
  // what no surface reading restores). The record ends inside the transmitted pulse: the reduction
  // pads it (padded_for_shift) before each shift.
  CHECK(rms(full) < 0.6 * rms(none));
  CHECK(rms(full) < rms(phase));
  CHECK(full.curves.peak_stress_Pa - s.yield_Pa < 0.5 * (none.curves.peak_stress_Pa - s.yield_Pa));
}

TEST_CASE("the transmitted pulse's foot gives the specimen's transit, and a wrong gauge distance shows", "[shpb][lab]") {
  // The synthetic specimen is in equilibrium from the start (no transit in the 1D model): the
  // transmitted foot comes d_i / c0 + d_t / c0 after the incident one, less than a tenth of the 20 us
  // rise later (measured 0.70 us: the transmitted pulse starts as the specimen's strain grows from
  // zero, more roundly than the incident ramp, and its extrapolated foot sits later). A description that puts the transmitted gauge 0.2 m too far (39 us of travel) sees
  // the transmitted pulse arrive before the incident pulse could have crossed the specimen.
  const auto dir = test::temp_dir("lab-transit");
  const test::SyntheticShpb s;
  const auto record = test::synthesise(s);
  const auto toml = test::write_lab_files(s, record, dir, "transit");
  const auto red = reduce_lab(toml);
  INFO("transit " << red.curves.specimen_transit_s * 1e6 << " us");
  CHECK(std::abs(red.curves.specimen_transit_s) < 2e-6);
  std::ifstream in(toml);
  std::stringstream b;
  b << in.rdbuf();
  std::string text = b.str();
  text.replace(text.find("transmitted_gauge = \"1 m\""), 25, "transmitted_gauge = \"1.2 m\"");
  const std::string wrong = dir + "/wrong.toml";
  std::ofstream(wrong) << text;
  const auto said = run_reduce(wrong, false);
  INFO(said.out << said.err);
  CHECK(said.out.find("before the incident pulse could have crossed it") != std::string::npos);
  CHECK(run_reduce(toml, false).out.find("before the incident pulse could have crossed it") == std::string::npos);
}
