#pragma once
// The [shpb] loading: the specimen between the emulated bars (split_hopkinson_bar.hpp), and at the
// end the lab's data reduction on the recorded gauge signals (wave_reduction.hpp): the dynamic
// strength (1-wave), the plateau strain rate (3-wave) and the equilibrium R(t), written to /shpb and
// /meta (docs/output.md). Registered under [shpb] by shpb_loading.cpp.
#include <algorithm>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "run/loading.hpp"
#include "split_hopkinson_bar.hpp"
#include "wave_reduction.hpp"

namespace kolsky {

template <int D>
class ShpbLoading : public Loading<D> {
 public:
  ShpbLoading(const ShpbSpec& spec, const LoadingContext& c) : spec_(spec), bar_(spec, c.specimen) {}

  void add_to(Simulation<D>& sim) override { bar_.add_walls(sim); }
  typename Loading<D>::SampleReads sample_reads() const override { return {false, {}}; }  // the bars' gauges and faces

  void attach(Simulation<D>& sim, SeriesRecorder& recorder, std::vector<StopCondition>& stops) override {
    sim_ = &sim;
    bar_.attach(sim, recorder, stops);
  }

  std::string header() const override {
    const auto& b = bar_;
    std::ostringstream o;
    o << "shpb: striker " << b.striker().length_m() << " m at " << spec_.striker_velocity_m_s << " m/s, incident "
      << b.incident().length_m() << " m and transmitted " << b.transmitted().length_m() << " m bars (c_0 "
      << b.incident().wave_speed() << " m/s, bar area " << b.bar_area_m2() << " m^2";
    if (b.transmitted().impedance() != b.incident().impedance())
      o << "; transmitted bar: c_0 " << b.transmitted().wave_speed() << " m/s, area " << b.transmitted_area_m2()
        << " m^2, impedance " << b.transmitted().impedance() / b.incident().impedance() << " of the incident bar's";
    o << ", specimen area "
      << b.specimen_area_m2() << " m^2, L_s " << b.specimen_length_m() * 1e3 << " mm), " << b.bar_steps_per_dem_step()
      << " bar step(s) per DEM step; the pulse reached the specimen after " << b.time_offset_s()
      << " s of bar time (the bars ran alone until then)";
    if (b.tension())
      o << "; a tension bar: the striker is a tube on the incident bar's flange, the specimen glued to both faces within "
        << b.bedding_m() * 1e3 << " mm (" << b.glued_spheres() << " spheres)";
    else if (b.bedding_m() > 0.0)
      o << "; bedding " << b.bedding_m() * 1e3 << " mm seats " << b.seated_spheres() << " spheres on the faces";
    o << "\n";
    return o.str();
  }

  void save_state(StateWriter& out) const override { bar_.save_state(out); }
  void restore_state(StateReader& in) override { bar_.restore_state(in); }

  Measurement finish(RunFile& file, const RunEnd& end, std::vector<std::string>& lines) override {
    std::string problem;
    const std::optional<ReducedCurves> reduced = write_bar_record(file, end, lines, problem);
    Measurement m = bar_.tension() ? tension_measures() : measures();
    if (reduced) {
      const auto& r = *reduced;
      std::ostringstream o;
      o << "  shpb reduction (gauges shifted to the faces" << (bar_.tension() ? ", tension positive" : "")
        << "): plateau strain rate " << r.plateau_rate << " 1/s (3-wave), dynamic " << (bar_.tension() ? "tensile " : "")
        << "strength " << r.peak_stress_Pa / 1e6 << " MPa (1-wave) at " << r.peak_time_s * 1e6
        << " us, R = " << r.R_at_peak << " at the peak" << (r.R_at_peak > 0.05 ? " -- not in equilibrium (R > 0.05)" : "");
      const bool at_end = r.peak_at_end;
      if (at_end) o << record_end_warning(r);
      lines.push_back(o.str());
      if (bar_.tension()) {
        o.str("");
        o << "  glue: " << bar_.glue_broken() << " of " << bar_.glued_spheres() << " glued spheres came off the faces";
        lines.push_back(o.str());
        file.set_number_attribute("/meta", "shtb_glued_spheres", static_cast<double>(bar_.glued_spheres()));
        file.set_number_attribute("/meta", "shtb_glue_broken", static_cast<double>(bar_.glue_broken()));
      }
      lines.push_back("  gauge signals: " + file.path() + " /shpb/gauges; reduced curves: /shpb/reduced");
      m.strength_Pa = r.peak_stress_Pa;
      m.rate_per_s = r.plateau_rate;
      // Equilibrium (docs/model.md section 8): R = 2 |F_1 - F_2| / (F_1 + F_2) below 0.05 at the peak.
      const bool out_of_equilibrium = !(r.R_at_peak <= 0.05);
      m.apparent = out_of_equilibrium || at_end;
      m.apparent_reason = at_end ? kRecordEndReason : out_of_equilibrium ? "not in equilibrium, R > 0.05" : "";
      o.str("");
      o.precision(3);
      o << "R at peak " << r.R_at_peak << (out_of_equilibrium ? " (not in equilibrium)" : "") << (at_end ? ", peak at the record's end" : "");
      m.indicators = o.str();
    } else {
      lines.push_back("  shpb reduction not possible: " + problem);
      m.problem = "no reduction: " + problem;
    }
    return m;
  }

  static Measurement measures() {
    Measurement m;
    m.test = "shpb";
    m.title = "SHPB compression";
    m.strength_symbol = "f_c";
    m.kind = LoadKind::compression;
    m.rate_measured = true;
    m.curve_strain = "/shpb/reduced/strain_3wave";
    m.curve_stress = "/shpb/reduced/stress_1wave";
    m.curve_stress_alt = "/shpb/reduced/stress_2wave";
    m.curve_note = "3-wave strain; back face (1-wave) solid, front face (2-wave) dashed";
    m.strain_series = "shpb_specimen_strain";
    return m;
  }

  // The split Hopkinson tension bar's: the same curves, tension positive.
  static Measurement tension_measures() {
    Measurement m = measures();
    m.test = "shtb";
    m.title = "SHTB direct tension";
    m.strength_symbol = "f_t";
    m.kind = LoadKind::tension;
    m.curve_note = "3-wave strain and 1-wave stress, tension positive; back face (1-wave) solid, front face (2-wave) dashed";
    return m;
  }

  // The apparatus, for tests and this folder's commands (shpb-design, reduce).
  const SplitHopkinsonBar<D>& bar() const { return bar_; }

 protected:
  // A peak at the reduced record's end (peak_at_record_end): what the run says, and its remedy (the
  // emulated record ends at stop.time less a gauge's travel from its face).
  static std::string record_end_warning(const ReducedCurves& r) {
    return " -- the peak is the reduced record's end (" + num(r.time_s.back() * 1e6) +
           " us: stop.time less the gauges' travel), not a peak: a longer stop.time";
  }
  static constexpr const char* kRecordEndReason = "the peak is the reduced record's end (a longer stop.time)";

  // The gauges, the lab's reduction of them and the bars' constants into /shpb and /meta, and the
  // energy account of the bars into `lines`; the reduced curves, or why there are none (`problem`).
  std::optional<ReducedCurves> write_bar_record(RunFile& file, const RunEnd& end, std::vector<std::string>& lines,
                                                std::string& problem) {
    const auto& b = bar_;
    // The lab's data reduction on the emulated gauge signals.
    std::optional<ReducedCurves> reduced;
    try {
      reduced = reduce_shpb(b.recorded_signals(), b.reduction_setup());
    } catch (const std::invalid_argument& e) {
      problem = e.what();
    }
    const GaugeRecord g = b.recorded_gauges();  // as a real (dispersive) gauge would show them, if emulated
    if (b.emulates_dispersion()) {
      file.write_doubles("/shpb/gauges_nondispersive/incident_strain", b.gauges().incident_strain, 1, "");
      file.write_doubles("/shpb/gauges_nondispersive/transmitted_strain", b.gauges().transmitted_strain, 1, "");
    }
    file.write_doubles("/shpb/gauges/time", g.time_s, 1, "s");
    file.write_doubles("/shpb/gauges/incident_strain", g.incident_strain, 1, "");
    file.write_doubles("/shpb/gauges/transmitted_strain", g.transmitted_strain, 1, "");
    file.set_number_attribute("/shpb/gauges/time", "incident_gauge_from_face_m", b.incident_gauge_m());
    file.set_number_attribute("/shpb/gauges/time", "transmitted_gauge_from_face_m", b.transmitted_gauge_m());
    file.set_number_attribute("/meta", "shpb_bar_wave_speed_m_s", b.incident().wave_speed());
    file.set_number_attribute("/meta", "shpb_bar_area_m2", b.bar_area_m2());
    file.set_number_attribute("/meta", "shpb_bar_E_Pa", b.incident().material().E_Pa);
    file.set_number_attribute("/meta", "shpb_specimen_area_m2", b.specimen_area_m2());
    file.set_number_attribute("/meta", "shpb_specimen_length_m", b.specimen_length_m());
    file.set_number_attribute("/meta", "shpb_time_offset_s", b.time_offset_s());
    file.set_number_attribute("/meta", "shpb_bar_diameter_m", b.bar_diameter_m());
    file.set_number_attribute("/meta", "shpb_bar_poisson", b.incident().material().poisson);
    file.set_number_attribute("/meta", "shpb_transmitted_bar_wave_speed_m_s", b.transmitted().wave_speed());
    file.set_number_attribute("/meta", "shpb_transmitted_bar_area_m2", b.transmitted_area_m2());
    file.set_number_attribute("/meta", "shpb_transmitted_bar_E_Pa", b.transmitted().material().E_Pa);
    file.set_number_attribute("/meta", "shpb_transmitted_bar_diameter_m", b.transmitted_diameter_m());
    file.set_number_attribute("/meta", "shpb_transmitted_bar_poisson", b.transmitted().material().poisson);
    file.set_number_attribute("/meta", "shpb_gauges_dispersive", b.pochhammer_chree_emulated() ? 1.0 : 0.0);
    if (const auto& t = b.transmitted_propagation()) {
      file.write_doubles("/shpb/transmitted_bar_propagation/frequency", t->frequency_hz, 1, "Hz");
      file.write_doubles("/shpb/transmitted_bar_propagation/attenuation", t->attenuation_np_per_m, 1, "Np/m");
      file.write_doubles("/shpb/transmitted_bar_propagation/phase_velocity", t->phase_velocity_m_s, 1, "m/s");
    }
    if (reduced && reduced->overlap) {
      std::ostringstream o;
      o << "  warning: the incident and reflected pulses overlap at the incident gauge (" << b.incident_gauge_m()
        << " m from the face: the incident pulse is still at " << 100.0 * reduced->incident_tail_fraction
        << " % of its peak when its reflection arrives): the reflected pulse, the 2-wave stress and the rates are not valid";
      lines.push_back(o.str());
    }
    if (reduced) {
      const auto& r = *reduced;
      file.set_number_attribute("/meta", "shpb_pulses_overlap", r.overlap ? 1.0 : 0.0);
      file.write_doubles("/shpb/reduced/time", r.time_s, 1, "s");
      file.write_doubles("/shpb/reduced/eps_i", r.eps_i, 1, "");
      file.write_doubles("/shpb/reduced/eps_r", r.eps_r, 1, "");
      file.write_doubles("/shpb/reduced/eps_t", r.eps_t, 1, "");
      file.write_doubles("/shpb/reduced/stress_1wave", r.stress_1wave_Pa, 1, "Pa");
      file.write_doubles("/shpb/reduced/stress_2wave", r.stress_2wave_Pa, 1, "Pa");
      file.write_doubles("/shpb/reduced/rate_1wave", r.rate_1wave, 1, "1/s");
      file.write_doubles("/shpb/reduced/rate_3wave", r.rate_3wave, 1, "1/s");
      file.write_doubles("/shpb/reduced/strain_1wave", r.strain_1wave, 1, "");
      file.write_doubles("/shpb/reduced/strain_3wave", r.strain_3wave, 1, "");
      file.write_doubles("/shpb/reduced/R", r.R, 1, "");
      file.write_doubles("/shpb/reduced/true_stress", r.true_stress_Pa, 1, "Pa");
      file.write_doubles("/shpb/reduced/true_strain", r.true_strain, 1, "");
      file.write_doubles("/shpb/reduced/absorbed_energy", r.absorbed_energy_J, 1, "J");
      file.set_number_attribute("/meta", "shpb_plateau_rate_per_s", r.plateau_rate);
      file.set_number_attribute("/meta", "shpb_peak_stress_Pa", r.peak_stress_Pa);
      file.set_number_attribute("/meta", "shpb_R_at_peak", r.R_at_peak);
    }

    const double through = b.striker_energy_J();
    const double err = (through - b.bar_energy_J() - b.pulse_shaper_work_J() - sim_->ledger.work_walls_J) / through;
    std::ostringstream o;
    o << "  shpb: specimen strain " << b.specimen_strain() << ", " << b.gauges().time_s.size()
      << " gauge samples; striker energy " << through << " J = bars " << b.bar_energy_J() << " J + work on the specimen "
      << sim_->ledger.work_walls_J << " J"
      << (b.pulse_shaper() ? " + pulse shaper " + num(b.pulse_shaper_work_J()) + " J" : std::string())
      << " (coupling error " << err << "); bars took " << b.bar_seconds() << " s ("
      << 100.0 * b.bar_seconds() / std::max(end.wall_seconds, 1e-9) << " % of the run)";
    lines.push_back(o.str());
    return reduced;
  }

 protected:
  ShpbSpec spec_;
  SplitHopkinsonBar<D> bar_;
  Simulation<D>* sim_ = nullptr;
};

extern template class ShpbLoading<2>;
extern template class ShpbLoading<3>;

}  // namespace kolsky
