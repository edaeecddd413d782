#include "reduce_command.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "dispersion.hpp"
#include "engine/number_text.hpp"
#include "io/scene_reader.hpp"
#include "lab_record.hpp"
#include "reduction_figures.hpp"
#include "low_pass.hpp"
#include "wave_reduction.hpp"

namespace kolsky {

int reduce_command(const ReduceOptions& o) {
  try {
    BarSignals sig;
    ReductionSetup setup;
    const bool h5 = o.input.size() > 3 && o.input.substr(o.input.size() - 3) == ".h5";
    std::ostringstream how;
    std::vector<double> raw_incident, raw_transmitted;
    if (h5) {
      read_run_signals(o.input, sig, setup);
    } else {
      SceneReader r(o.input);
      LabRecordReading reading = read_lab_record(r, sig, setup);
      r.finish();
      raw_incident = std::move(reading.raw_incident);
      raw_transmitted = std::move(reading.raw_transmitted);
      how << "read as ";
      if (reading.delimiter == '\t') how << "tab";
      else how << '\'' << reading.delimiter << '\'';
      how << "-separated" << (reading.decimal_comma ? " with decimal commas" : "") << "; ";
      const auto say = [&](const char* name, const Baseline& b) {
        how << name << " baseline " << b.offset;
        if (b.slope_per_s != 0.0) how << " + " << b.slope_per_s << " /s x (t - " << b.mid_s * 1e6 << " us)";
        how << " removed (" << (b.slope_per_s != 0.0 ? "line fitted to " : "mean of ") << b.samples << " samples from "
            << b.from_s * 1e6 << " to " << b.to_s * 1e6 << " us; noise " << b.noise_rms << " rms); ";
      };
      if (reading.baseline_removed) {
        say("incident", reading.incident);
        say("transmitted", reading.transmitted);
      } else {
        how << "no baseline removed; ";
      }
      if (reading.low_pass_hz > 0.0) {
        how << "low-pass at " << reading.low_pass_hz * 1e-3 << " kHz (zero phase";
        if (reading.bar_diameter_m > 0.0) {
          const bool amplitude = setup.dispersion == DispersionCorrection::phase_and_amplitude;
          how << "; a " << (amplitude ? "phase and amplitude" : "phase") << " dispersion correction covers up to "
              << DispersionTable(setup.incident_bar.poisson)
                         .top_frequency_hz(reading.bar_diameter_m, setup.incident_bar.wave_speed_m_s,
                                           amplitude ? BarQuantity::force : BarQuantity::surface_strain) *
                     1e-3
              << " kHz in the incident bar";
        }
        how << "): the transmitted pulse's 10-90 % rise " << reading.rise_unfiltered_s * 1e6 << " us before, "
            << reading.rise_filtered_s * 1e6 << " us after; ";
      }
      if (setup.peak_smoothing_s > 0.0) {
        how << "peak read on the 1-wave curve averaged over " << setup.peak_smoothing_s * 1e6 << " us";
        if (reading.smoothing == "chosen")
          how << " (a fifth of the transmitted pulse's 10-90 % rise of " << reading.rise_s * 1e6 << " us; its noise is "
              << 100.0 * reading.noise_fraction << " % of its peak)";
      } else {
        how << "peak read on the raw 1-wave curve";
      }
      how << "\n";
    }
    ReducedCurves red;
    try {
      red = reduce_shpb(sig, setup);
    } catch (const std::invalid_argument& e) {
      throw InputError(o.input + ": " + e.what());
    }
    if (red.overlap) {
      // The gauge keeps pulses of up to 2 d / c0 apart; this one is still high at the end of that.
      std::ostringstream m;
      m << "the incident and reflected pulses overlap at the incident gauge " << sig.incident_gauge_m
        << " m from the face: the incident pulse is still at " << 100.0 * red.incident_tail_fraction
        << " % of its peak when its reflection arrives (2 d / c0 = " << red.incident_window_s * 1e6
        << " us after its foot); a gauge at least c0 T / 2 from the face keeps a pulse of duration T apart ("
        << 0.5 * setup.incident_bar.wave_speed_m_s * red.incident_window_s << " m for this " << red.incident_window_s * 1e6
        << " us, more for the pulse's real length)";
      if (!o.allow_overlap) throw InputError(o.input + ": " + m.str() + "; --allow-overlap reduces it anyway");
      std::cerr << "kolsky: warning: " << m.str() << ": the reflected pulse, the 2-wave stress and the rates are not valid\n";
    }
    std::ostringstream after;
    after << "windows at the incident gauge: incident pulse from " << red.incident_arrival_at_gauge_s * 1e6
          << " us" << (setup.incident_start_s >= 0.0 ? " (given)" : "") << ", reflected from "
          << red.reflected_arrival_at_gauge_s * 1e6 << " us (" << red.reflected_window;
    if (std::string(red.reflected_window) != "nominal")
      after << ": round trip " << (red.reflected_arrival_at_gauge_s - red.incident_arrival_at_gauge_s) * 1e6
            << " us, so the incident bar's c0 is " << red.incident_wave_speed_m_s << " m/s against "
            << setup.incident_bar.wave_speed_m_s << " m/s from its E and density";
    else
      after << ": 2 d / c0";
    after << "); the transmitted pulse's foot " << red.transmitted_arrival_at_gauge_s * 1e6 << " us: "
          << red.specimen_transit_s * 1e6 << " us through the specimen";
    if (red.specimen_transit_s < -2.0 * (sig.time_s[1] - sig.time_s[0]))
      after << " -- before the incident pulse could have crossed it: check the gauge distances and the bars' wave speeds";
    after << "\n";
    if (setup.peak_plateau)
      after << "peak: the plateau's level, the mean of the 1-wave stress over " << red.peak_top_samples << " samples from "
            << red.peak_top_from_s * 1e6 << " to " << red.peak_top_to_s * 1e6
            << " us where the smoothed curve stays above that level less 4.5 sigma of its noise (its maximum "
            << red.peak_smoothed_max_Pa / 1e6 << " MPa)\n";
    if (setup.dispersion != DispersionCorrection::none) {
      const bool amplitude = setup.dispersion == DispersionCorrection::phase_and_amplitude;
      after << (amplitude ? "phase and amplitude" : "phase") << " dispersion correction to the faces up to "
            << red.correction_top_incident_hz * 1e-3 << " kHz (incident bar) and " << red.correction_top_transmitted_hz * 1e-3
            << " kHz (transmitted bar); above them " << 100.0 * red.above_top_incident << " % and "
            << 100.0 * red.above_top_transmitted << " % of the gauge signals' energy, "
            << (amplitude ? "removed" : "left uncorrected") << "\n";
    }
    // The pulses' energies through the faces: what the specimen took is W_i - W_r - W_t; less than
    // nothing means the gauges' calibration, the bar constants or the windows are wrong.
    const double absorbed = red.absorbed_energy_J.empty() ? 0.0 : red.absorbed_energy_J.back();
    after << "energies through the faces: incident " << red.incident_energy_J << " J, reflected " << red.reflected_energy_J
          << " J, transmitted " << red.transmitted_energy_J << " J; the specimen took " << absorbed << " J ("
          << 100.0 * absorbed / std::max(red.incident_energy_J, 1e-300) << " % of the incident)";
    if (absorbed < -0.05 * red.incident_energy_J)
      after << " -- the energies do not balance (reflected + transmitted exceed the incident by more than 5 %): check the "
               "gauge factors, the bars' E and areas and the windows";
    after << "\n";
    std::string out = o.output;
    if (out.empty()) out = o.input.substr(0, o.input.find_last_of('.')) + "-reduced.csv";
    std::ofstream csv(out);
    csv << "time [s],eps_i [-],eps_r [-],eps_t [-],force_incident [N],force_transmitted [N],stress_1wave [Pa],"
           "stress_2wave [Pa],rate_1wave [1/s],rate_3wave [1/s],strain_1wave [-],strain_3wave [-],true_stress [Pa],"
           "true_strain [-],R [-],absorbed_energy [J]\n";
    csv.precision(10);
    for (std::size_t k = 0; k < red.time_s.size(); ++k)
      csv << red.time_s[k] << "," << red.eps_i[k] << "," << red.eps_r[k] << "," << red.eps_t[k] << "," << red.force_incident_N[k]
          << "," << red.force_transmitted_N[k] << "," << red.stress_1wave_Pa[k] << "," << red.stress_2wave_Pa[k] << ","
          << red.rate_1wave[k] << "," << red.rate_3wave[k] << "," << red.strain_1wave[k] << "," << red.strain_3wave[k] << ","
          << red.true_stress_Pa[k] << "," << red.true_strain[k] << "," << red.R[k] << "," << red.absorbed_energy_J[k] << "\n";
    if (!csv) {
      std::cerr << "kolsky: " << out << ": writing failed\n";
      return 1;
    }
    if (!o.figures_dir.empty()) {
      std::string title;
      for (char ch : o.input) title += ch == '"' || ch == '\\' ? '_' : ch;
      const std::string problem =
          write_reduction_figures(o.figures_dir, {sig, raw_incident, raw_transmitted, setup, red, "kolsky reduce " + title});
      if (!problem.empty()) std::cerr << "kolsky reduce: " << problem << "\n";
      else after << "figures: " << o.figures_dir << "/reduction.png and .svg\n";
    }
    std::cout << how.str() << after.str() << "reduced " << sig.time_s.size() << " samples: plateau strain rate " << red.plateau_rate
              << " 1/s (3-wave), dynamic " << (setup.tension ? "tensile " : "") << "strength " << red.peak_stress_Pa / 1e6
              << " MPa (1-wave" << (setup.tension ? ", tension positive" : "") << ") at "
              << red.peak_time_s * 1e6 << " us after the incident pulse reached the specimen, R = " << red.R_at_peak
              << " at the peak" << (red.R_at_peak > 0.05 ? " -- not in equilibrium (R > 0.05)" : "")
              << (red.peak_at_end ? " -- the peak is the record's end, not a peak: the record ends before the force falls" : "")
              << "\n"
              << "curves: " << out << "\n";
    return 0;
  } catch (const InputError& e) {
    std::cerr << "kolsky: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace kolsky
