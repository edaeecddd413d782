#pragma once
// Dynamic splitting in the split Hopkinson bar (ISRM suggested method for the dynamic tensile
// strength): a disc (2D) or a cylinder across its axis (3D) between the bar faces, `[shpb] test =
// "brazilian"`. The faces' forces come from the lab's reduction of the gauges (wave_reduction.hpp):
// f_t(t) = k 2 P(t) / (pi D t) from the transmitted face (1-wave) and from the mean of both faces
// (2-wave), with R(t) their equilibrium; a strain gauge across the centre gives the tensile strain
// rate, as the gauge labs glue there. The split check of disc_split.hpp is made at the peak of the
// 1-wave f_t, and the time the first bond broke near the centre is set against the time of the peak
// and of the first break under a face (a split starts at the centre, before the faces crush).
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "shpb_gauged_loading.hpp"
#include "specimen/centre_gauge.hpp"
#include "specimen/disc_split.hpp"

namespace kolsky {

template <int D>
class ShpbBrazilianLoading final : public ShpbGaugedLoading<D> {
 public:
  ShpbBrazilianLoading(const ShpbSpec& spec, const LoadingContext& c) : ShpbGaugedLoading<D>(spec, c, "shpb_brazilian") {}

  void attach(Simulation<D>& sim, SeriesRecorder& recorder, std::vector<StopCondition>& stops) override {
    ShpbLoading<D>::attach(sim, recorder, stops);
    const auto& P = sim.particles;
    watch_.emplace(disc(), sim.bonds, [&](std::int32_t slot, int k) { return P.position[slot][k]; });
    gauge_ = CentreGauge<D>(disc(), P);
    this->watch_gauge(sim, recorder, "shpb_brazilian", "the disc's centre gauge",
                      {"shpb_centre_strain", "", "strain across the disc's centre over R/2, tension positive"});
  }

  Measurement finish(RunFile& file, const RunEnd& end, std::vector<std::string>& lines) override {
    std::string problem;
    const std::optional<ReducedCurves> reduced = this->write_bar_record(file, end, lines, problem);
    Measurement m = measures();
    if (!reduced) {
      lines.push_back("  shpb reduction not possible: " + problem);
      m.problem = "no reduction: " + problem;
      return m;
    }
    const auto& r = *reduced;
    const double area = this->bar_.specimen_area_m2();
    std::vector<double> ft1(r.time_s.size()), ft2(r.time_s.size());
    for (std::size_t k = 0; k < r.time_s.size(); ++k) {
      ft1[k] = disc().splitting_stress_Pa(r.stress_1wave_Pa[k] * area);
      ft2[k] = disc().splitting_stress_Pa(r.stress_2wave_Pa[k] * area);
    }
    const std::vector<double> strain = this->gauge_on(r);
    const std::size_t peak = static_cast<std::size_t>(std::max_element(ft1.begin(), ft1.end()) - ft1.begin());
    const double f_t = ft1[peak], t_peak = r.time_s[peak];
    // Loading and strain rates over the rise from 20 % to 80 % of the peak.
    const SplittingRise rise = splitting_rise(r.time_s, ft1, strain);
    const double rise_s = rise.seconds, stress_rate = rise.stress_rate_Pa_s, strain_rate = rise.strain_rate_per_s;
    // Where and when it cracked, on the face clock.
    const auto face_time = [&](std::int64_t step) { return this->face_time_s(r, step); };
    const auto peak_step = this->step_at_s(r, t_peak);
    const SplitCheck split = watch_->by_step(this->sim_->bonds, peak_step);
    const auto centre_break = watch_->first_centre_break(this->sim_->bonds);
    const auto face_break = watch_->first_face_break(this->sim_->bonds);
    const auto crushed = watch_->face_crush_step(this->sim_->bonds, kCrushedFraction);
    const bool centre_first = centre_break && *centre_break <= peak_step && (!crushed || *centre_break <= *crushed);
    const bool valid = split.valid() && centre_first;
    const double R_peak = r.R[peak];
    // The splitting stress and R when the centre first cracked (the reduction's curves at that time).
    const auto at = [&](const std::vector<double>& y, double time) { return record_at(r.time_s, y, time); };

    file.write_doubles("/shpb/brazilian/time", r.time_s, 1, "s");
    file.write_doubles("/shpb/brazilian/f_t_1wave", ft1, 1, "Pa");
    file.write_doubles("/shpb/brazilian/f_t_2wave", ft2, 1, "Pa");
    file.write_doubles("/shpb/brazilian/centre_strain", strain, 1, "");
    file.set_number_attribute("/meta", "splitting_tensile_strength_Pa", f_t);
    file.set_number_attribute("/meta", "splitting_peak_time_s", t_peak);
    file.set_number_attribute("/meta", "splitting_R_at_peak", R_peak);
    file.set_number_attribute("/meta", "splitting_loading_rate_Pa_s", stress_rate);
    file.set_number_attribute("/meta", "splitting_centre_strain_rate_per_s", strain_rate);
    file.set_number_attribute("/meta", "brazilian_bonds_broken_at_peak", static_cast<double>(split.broken));
    file.set_number_attribute("/meta", "brazilian_bonds_in_band", static_cast<double>(split.in_band));
    file.set_number_attribute("/meta", "brazilian_split_through_centre", valid ? 1.0 : 0.0);
    if (centre_break) {
      file.set_number_attribute("/meta", "splitting_first_centre_crack_time_s", face_time(*centre_break));
      file.set_number_attribute("/meta", "splitting_stress_at_first_centre_crack_Pa", at(ft1, face_time(*centre_break)));
    }
    if (face_break) file.set_number_attribute("/meta", "splitting_first_face_crack_time_s", face_time(*face_break));
    if (crushed) file.set_number_attribute("/meta", "splitting_faces_crushed_time_s", face_time(*crushed));

    std::ostringstream o;
    o << "  SHPB Brazilian test: dynamic splitting tensile strength f_t = k 2 P / (pi D t) = " << f_t / 1e6
      << " MPa (transmitted face, 1-wave; k = " << disc().flat_factor() << ") at " << t_peak * 1e6 << " us, R = " << R_peak
      << " at the peak" << (R_peak > 0.05 ? " -- not in equilibrium (R > 0.05)" : "");
    const bool at_end = peak_at_record_end(r, t_peak);
    if (at_end) o << this->record_end_warning(r);
    lines.push_back(o.str());
    o.str("");
    o << "  rise from 20 % to 80 % of f_t in " << rise_s * 1e6 << " us: loading rate " << stress_rate / 1e9
      << " GPa/s, centre strain rate " << strain_rate << " 1/s (gauge across the centre over R/2)";
    lines.push_back(o.str());
    o.str("");
    o << "  first crack near the centre at "
      << (centre_break ? num(face_time(*centre_break) * 1e6) + " us" : std::string("(none)")) << ", under a face at "
      << (face_break ? num(face_time(*face_break) * 1e6) + " us" : std::string("(none)")) << " (the faces crushed, "
      << 100.0 * kCrushedFraction << " % of their bonds broken, "
      << (crushed ? "at " + num(face_time(*crushed) * 1e6) + " us" : std::string("never")) << "), peak at " << t_peak * 1e6
      << " us; " << split.in_band << " of " << split.broken << " bonds broken by the peak within R/4 of the loaded diameter, "
      << split.in_centre << " of them within R/2 of the centre: "
      << (valid ? "split through the centre"
                : !split.valid() ? "NOT a splitting failure (the bonds broken by the peak are not along the loaded diameter)"
                                 : "NOT a splitting failure (the faces crushed before the centre cracked)");
    lines.push_back(o.str());
    if (centre_break) {
      o.str("");
      o << "  when the centre first cracked: f_t(t) = " << at(ft1, face_time(*centre_break)) / 1e6 << " MPa (1-wave), "
        << at(ft2, face_time(*centre_break)) / 1e6 << " MPa (2-wave), R = " << at(r.R, face_time(*centre_break));
      lines.push_back(o.str());
    }
    lines.push_back("  splitting curves: " + file.path() + " /shpb/brazilian; gauge signals: /shpb/gauges");

    m.strength_Pa = f_t;
    m.rate_per_s = strain_rate;
    const bool out_of_equilibrium = !(R_peak <= 0.05);
    m.apparent = out_of_equilibrium || !valid || at_end;
    m.apparent_reason = at_end                ? this->kRecordEndReason
                        : !valid              ? "not split through the centre"
                        : out_of_equilibrium ? "not in equilibrium, R > 0.05"
                                              : "";
    o.str("");
    o.precision(3);
    o << "R at peak " << R_peak << (out_of_equilibrium ? " (not in equilibrium)" : "")
      << (valid ? ", split through the centre" : ", NOT split through the centre") << (at_end ? ", peak at the record's end" : "");
    m.indicators = o.str();
    return m;
  }

  static Measurement measures() {
    Measurement m = ShpbLoading<D>::measures();
    m.test = "shpb-brazilian";
    m.title = "SHPB Brazilian splitting";
    m.strength_symbol = "f_t";
    m.kind = LoadKind::tension;
    m.curve_strain = "/shpb/brazilian/centre_strain";
    m.curve_stress = "/shpb/brazilian/f_t_1wave";
    m.curve_stress_alt = "/shpb/brazilian/f_t_2wave";
    m.curve_note = "k 2 P / (pi D t) against the centre gauge; transmitted face (1-wave) solid, both faces (2-wave) dashed";
    m.strain_series = "shpb_centre_strain";
    return m;
  }

  const DiscGeometry& disc() const { return *this->bar_.disc(); }  // the scene check ensures a disc
  double centre_strain() const { return gauge_.strain(this->sim_->particles); }
  double gauge_strain() const override { return centre_strain(); }
  std::vector<std::int32_t> gauge_spheres() const override { return gauge_.slots(); }

 private:
  // A face region (beyond 3R/4 from the centre along the load) counts as crushed once it has lost
  // this share of its bonds.
  static constexpr double kCrushedFraction = 0.05;

  std::optional<SplitWatch> watch_;
  CentreGauge<D> gauge_;
};

extern template class ShpbBrazilianLoading<2>;
extern template class ShpbBrazilianLoading<3>;

}  // namespace kolsky
