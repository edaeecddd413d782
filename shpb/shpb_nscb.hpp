#pragma once
// Dynamic fracture toughness by the notched semi-circular bend in the split Hopkinson bar (ISRM
// suggested method, Zhou et al. 2012): `[shpb] test = "nscb"`. A half disc lies with its arc on the
// incident face and its flat face, notched from the middle, on two support rollers that ride on the
// transmitted bar's end (split_hopkinson_bar.hpp). The lab's reduction of the gauges gives the load
// P(t) on the transmitted side (1-wave) and the mean of both sides (2-wave), with their equilibrium
// R(t); K(t) = Y' P sqrt(pi a) / (2 R B) (semicircular_bend.hpp), K_Id at the peak of the 1-wave
// K(t) and the loading rate K-dot over its rise from 20 % to 80 %. A clip gauge across the notch's
// mouth (R/2 long, on the flat face) gives the opening strain rate the result is read at. The crack
// must start at the notch's tip and run up the ligament (most bonds broken by the peak within R/4
// of the notch plane), before the regions under the supports and the arc's contact crush.
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "shpb_gauged_loading.hpp"
#include "specimen/centre_gauge.hpp"
#include "specimen/disc_split.hpp"
#include "specimen/gauge_point.hpp"

namespace kolsky {

template <int D>
class ShpbNscbLoading final : public ShpbGaugedLoading<D> {
 public:
  ShpbNscbLoading(const ShpbSpec& spec, const LoadingContext& c)
      : ShpbGaugedLoading<D>(spec, c, "shpb_nscb"), reader_(&c.reader), specimen_(c.specimen) {}

  void add_to(Simulation<D>& sim) override {
    check_specimen();
    ShpbLoading<D>::add_to(sim);
  }

  void attach(Simulation<D>& sim, SeriesRecorder& recorder, std::vector<StopCondition>& stops) override {
    ShpbLoading<D>::attach(sim, recorder, stops);
    const auto& P = sim.particles;
    const auto& n = specimen_.notch;
    const int ax = this->spec_.axis;
    const double R = scb().radius_m, d = specimen_.mean_diameter_m, tip_reach = std::max(2.0 * d, 0.125 * R);
    const double apex = n.mouth_m - R;  // the arc's top, on the incident face
    const auto zone = [&](std::int32_t i, std::int32_t j) {
      const auto& xi = P.position[i];
      const auto& xj = P.position[j];
      const double x = 0.5 * (xi[0] + xj[0]), h = 0.5 * (xi[ax] + xj[ax]);
      std::uint8_t z = 0;
      // The ligament: within R/4 of the notch plane, between the tip and the arc.
      if (std::abs(x - n.plane_m) < 0.25 * R && h < n.tip_m + 0.5 * d) z |= SplitWatch::band;
      if ((z & SplitWatch::band) && std::hypot(x - n.plane_m, h - n.tip_m) < tip_reach) z |= SplitWatch::centre;
      // Under the loads: within R/4 of a support's contact or of the arc's.
      for (double xs : {n.plane_m - scb().half_span_m, n.plane_m + scb().half_span_m})
        if (std::hypot(x - xs, h - n.mouth_m) < 0.25 * R) z |= SplitWatch::face;
      if (std::hypot(x - n.plane_m, h - apex) < 0.25 * R) z |= SplitWatch::face;
      return z;
    };
    watch_.emplace(SplitWatch::ByZone{}, sim.bonds, zone);
    // The clip gauge's knife edges: the spheres within a mean diameter (at least R/10) of the flat
    // face at R/4 either side of the notch plane.
    const double reach = std::max(d, 0.1 * R);
    for (int side : {-1, 1}) {
      std::vector<std::int32_t> slots;
      for (std::size_t i = 0; i < P.size(); ++i)
        if (std::hypot(P.position[i][0] - (n.plane_m + 0.25 * side * R), P.position[i][ax] - n.mouth_m) < reach)
          slots.push_back(static_cast<std::int32_t>(i));
      (side < 0 ? mouth_left_ : mouth_right_) = GaugePoint<D>::of(P, std::move(slots));
    }
    this->watch_gauge(sim, recorder, "shpb_nscb", "the notch mouth's clip gauge",
                      {"shpb_mouth_strain", "", "opening of the notch's mouth over R/2 on the flat face, per R/2"});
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
    const SemicircularBend& g = scb();
    const double area = this->bar_.specimen_area_m2(), k_per_load = g.stress_intensity_per_load();
    const double nominal_per_load = 1.0 / (2.0 * g.radius_m * g.thickness_m);
    std::vector<double> k1(r.time_s.size()), k2(r.time_s.size()), sigma1(r.time_s.size()), sigma2(r.time_s.size());
    for (std::size_t k = 0; k < r.time_s.size(); ++k) {
      const double p1 = r.stress_1wave_Pa[k] * area, p2 = r.stress_2wave_Pa[k] * area;
      k1[k] = k_per_load * p1;
      k2[k] = k_per_load * p2;
      sigma1[k] = nominal_per_load * p1;
      sigma2[k] = nominal_per_load * p2;
    }
    const std::vector<double> strain = this->gauge_on(r);
    const std::size_t peak = static_cast<std::size_t>(std::max_element(k1.begin(), k1.end()) - k1.begin());
    const double K_Id = k1[peak], t_peak = r.time_s[peak], R_peak = r.R[peak];
    const SplittingRise rise = splitting_rise(r.time_s, k1, strain);
    const auto face_time = [&](std::int64_t step) { return this->face_time_s(r, step); };
    const auto peak_step = this->step_at_s(r, t_peak);
    const SplitCheck crack = watch_->by_step(this->sim_->bonds, peak_step);
    const auto tip_break = watch_->first_centre_break(this->sim_->bonds);
    const auto load_break = watch_->first_face_break(this->sim_->bonds);
    const auto crushed = watch_->face_crush_step(this->sim_->bonds, kCrushedFraction);
    const bool tip_first = tip_break && *tip_break <= peak_step && (!crushed || *tip_break <= *crushed);
    const bool valid = crack.valid() && tip_first;
    const bool in_range = g.in_range();
    const auto at = [&](const std::vector<double>& y, double time) { return record_at(r.time_s, y, time); };

    file.write_doubles("/shpb/nscb/time", r.time_s, 1, "s");
    file.write_doubles("/shpb/nscb/K_1wave", k1, 1, "Pa m^0.5");
    file.write_doubles("/shpb/nscb/K_2wave", k2, 1, "Pa m^0.5");
    file.write_doubles("/shpb/nscb/nominal_stress_1wave", sigma1, 1, "Pa");
    file.write_doubles("/shpb/nscb/nominal_stress_2wave", sigma2, 1, "Pa");
    file.write_doubles("/shpb/nscb/mouth_strain", strain, 1, "");
    file.set_number_attribute("/meta", "nscb_K_Id_Pa_sqrt_m", K_Id);
    file.set_number_attribute("/meta", "nscb_K_dot_Pa_sqrt_m_s", rise.stress_rate_Pa_s);
    file.set_number_attribute("/meta", "nscb_mouth_strain_rate_per_s", rise.strain_rate_per_s);
    file.set_number_attribute("/meta", "nscb_peak_time_s", t_peak);
    file.set_number_attribute("/meta", "nscb_R_at_peak", R_peak);
    file.set_number_attribute("/meta", "nscb_geometry_factor", SemicircularBend::kuruppu_Y(g.beta(), g.s_over_R()));
    file.set_number_attribute("/meta", "nscb_radius_m", g.radius_m);
    file.set_number_attribute("/meta", "nscb_thickness_m", g.thickness_m);
    file.set_number_attribute("/meta", "nscb_half_span_m", g.half_span_m);
    file.set_number_attribute("/meta", "nscb_notch_depth_m", g.notch_m);
    file.set_number_attribute("/meta", "nscb_a_over_R", g.beta());
    file.set_number_attribute("/meta", "nscb_s_over_R", g.s_over_R());
    file.set_number_attribute("/meta", "nscb_geometry_in_range", in_range ? 1.0 : 0.0);
    file.set_number_attribute("/meta", "nscb_bonds_broken_at_peak", static_cast<double>(crack.broken));
    file.set_number_attribute("/meta", "nscb_bonds_in_ligament", static_cast<double>(crack.in_band));
    file.set_number_attribute("/meta", "nscb_crack_from_tip", valid ? 1.0 : 0.0);
    if (tip_break) {
      file.set_number_attribute("/meta", "nscb_first_tip_crack_time_s", face_time(*tip_break));
      file.set_number_attribute("/meta", "nscb_K_at_first_tip_crack_Pa_sqrt_m", at(k1, face_time(*tip_break)));
    }
    if (load_break) file.set_number_attribute("/meta", "nscb_first_crack_under_a_load_time_s", face_time(*load_break));
    if (crushed) file.set_number_attribute("/meta", "nscb_load_regions_crushed_time_s", face_time(*crushed));

    std::ostringstream o;
    o << "  SHPB NSCB test: dynamic fracture toughness K_Id = Y' P sqrt(pi a) / (2 R B) = " << K_Id / 1e6
      << " MPa m^0.5 (transmitted side, 1-wave; Y' = " << SemicircularBend::kuruppu_Y(g.beta(), g.s_over_R()) << " at a/R = "
      << g.beta() << ", s/R = " << g.s_over_R() << ", " << g.formula_name()
      << (in_range ? "" : "; OUTSIDE its range s/R 0.5-0.8, a/R 0.2-0.6") << ") at " << t_peak * 1e6 << " us, R = " << R_peak
      << " at the peak" << (R_peak > 0.05 ? " -- not in equilibrium (R > 0.05)" : "");
    const bool at_end = peak_at_record_end(r, t_peak);
    if (at_end) o << this->record_end_warning(r);
    lines.push_back(o.str());
    o.str("");
    o << "  rise from 20 % to 80 % of K_Id in " << rise.seconds * 1e6 << " us: K-dot " << rise.stress_rate_Pa_s / 1e9
      << " GPa m^0.5/s, notch mouth opening strain rate " << rise.strain_rate_per_s << " 1/s (clip gauge over R/2)";
    lines.push_back(o.str());
    o.str("");
    o << "  first crack at the notch tip at " << (tip_break ? num(face_time(*tip_break) * 1e6) + " us" : std::string("(none)"))
      << ", under a support or the arc's contact at "
      << (load_break ? num(face_time(*load_break) * 1e6) + " us" : std::string("(none)")) << " (crushed, "
      << 100.0 * kCrushedFraction << " % of their bonds broken, "
      << (crushed ? "at " + num(face_time(*crushed) * 1e6) + " us" : std::string("never")) << "), peak at " << t_peak * 1e6
      << " us; " << crack.in_band << " of " << crack.broken << " bonds broken by the peak within R/4 of the notch plane: "
      << (valid ? "a crack from the notch tip"
                : !crack.valid() ? "NOT a crack from the notch (the bonds broken by the peak are not along the ligament)"
                                 : "NOT a crack from the notch (the load regions crushed first, or the tip held to the peak)");
    lines.push_back(o.str());
    if (tip_break) {
      o.str("");
      o << "  when the tip first cracked: K(t) = " << at(k1, face_time(*tip_break)) / 1e6 << " MPa m^0.5 (1-wave), "
        << at(k2, face_time(*tip_break)) / 1e6 << " MPa m^0.5 (2-wave), R = " << at(r.R, face_time(*tip_break));
      lines.push_back(o.str());
    }
    lines.push_back("  NSCB curves: " + file.path() + " /shpb/nscb; gauge signals: /shpb/gauges");

    m.strength_Pa = sigma1[peak];
    m.rate_per_s = rise.strain_rate_per_s;
    const bool out_of_equilibrium = !(R_peak <= 0.05);
    m.apparent = out_of_equilibrium || !valid || !in_range || at_end;
    m.apparent_reason = at_end                ? this->kRecordEndReason
                        : !valid              ? "not a crack from the notch"
                        : out_of_equilibrium ? "not in equilibrium, R > 0.05"
                        : !in_range           ? "geometry outside the formula's range"
                                              : "";
    o.str("");
    o.precision(3);
    o << "K_Id " << K_Id / 1e6 << " MPa m^0.5, R at peak " << R_peak << (out_of_equilibrium ? " (not in equilibrium)" : "")
      << (valid ? ", crack from the tip" : ", NOT a crack from the tip") << (at_end ? ", peak at the record's end" : "");
    m.indicators = o.str();
    return m;
  }

  static Measurement measures() {
    Measurement m = ShpbLoading<D>::measures();
    m.test = "shpb-nscb";
    m.title = "SHPB notched semi-circular bend (sigma_N = P / (2 R B), proportional to K_Id)";
    m.strength_symbol = "sigma_N";
    m.kind = LoadKind::tension;
    m.curve_strain = "/shpb/nscb/mouth_strain";
    m.curve_stress = "/shpb/nscb/nominal_stress_1wave";
    m.curve_stress_alt = "/shpb/nscb/nominal_stress_2wave";
    m.curve_note = "against the notch mouth's clip gauge; 1-wave solid, 2-wave dashed";
    m.strain_series = "shpb_mouth_strain";
    return m;
  }

  const SemicircularBend& scb() const { return *this->bar_.semicircular_bend(); }
  double gauge_strain() const override { return mouth_strain(); }
  std::vector<std::int32_t> gauge_spheres() const override { return slots_of(mouth_left_, mouth_right_); }
  double mouth_strain() const {
    const auto& P = this->sim_->particles;
    return (mouth_right_.displacement(P)[0] - mouth_left_.displacement(P)[0]) / (0.5 * scb().radius_m);
  }

 private:
  // A load region counts as crushed once it has lost this share of its bonds.
  static constexpr double kCrushedFraction = 0.05;

  // What the scene check could not see before the spheres were built: a half disc (its height along
  // the bars half its width), notched from the flat face on the supports, the supports on that face.
  void check_specimen() const {
    const auto& sp = specimen_;
    const int a = this->spec_.axis;
    const double width = sp.box_max[0] - sp.box_min[0], height = sp.box_max[a] - sp.box_min[a], d = sp.mean_diameter_m;
    if (std::abs(height - 0.5 * width) > 2.0 * d)
      reader_->fail("shpb.test", "a half disc for an nscb test (its height along the bars half its width along x, within two sphere diameters)",
                    num(height * 1e3) + " mm high and " + num(width * 1e3) + " mm wide");
    if (!sp.notch.present || sp.notch.direction > 0)
      reader_->fail("particles.notch", "a notch from the flat face on the transmitted bar's supports (particles.notch.face = \"top\")",
                    sp.notch.present ? "a notch from the bottom face" : "none");
    const double R = scb().radius_m, s = scb().half_span_m, r = this->bar_.support_radius_m();
    const double notch_half_width = 0.5 * sp.notch.width_m;
    if (!(s + r < R) || !(s - r > notch_half_width))
      reader_->fail("shpb.support_span", "supports on the flat face beside the notch (span 2s with s + r < R = " + num(R * 1e3) +
                                             " mm and s - r beyond the notch; the ISRM method uses 2s/D from 0.5 to 0.8)",
                    num(2.0 * s * 1e3) + " mm with supports of r = " + num(r * 1e3) + " mm");
  }

  const SceneReader* reader_;  // used while the run is built (add_to) only
  SpecimenReport specimen_;
  std::optional<SplitWatch> watch_;
  GaugePoint<D> mouth_left_, mouth_right_;
};

extern template class ShpbNscbLoading<2>;
extern template class ShpbNscbLoading<3>;

}  // namespace kolsky
