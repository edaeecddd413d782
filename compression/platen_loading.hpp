#pragma once
// The loadings of the [platen] section: uniaxial compression (test = "compression") and the Brazilian
// splitting test of a disc (test = "brazilian"), both on the platen mechanics of platen.hpp. They
// tell the run layer what they measured (lib/run/loading.hpp) and write it to /meta (docs/output.md).
// Registered under [platen] by platen_loading.cpp.
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "inertial_number.hpp"
#include "platen.hpp"
#include "run/loading.hpp"
#include "specimen/centre_gauge.hpp"
#include "stress_strain.hpp"

namespace kolsky {

template <int D>
class PlatenLoading : public Loading<D> {
 public:
  PlatenLoading(const PlatenSpec& spec, const LoadingContext& c)
      : spec_(spec), test_(spec, c.specimen), specimen_(c.specimen), reader_(&c.reader), mass_scale_(c.scene.mass_scale) {}

  void add_to(Simulation<D>& sim) override {
    test_.add_walls(sim);
    if (mass_scale_ == 1.0) return;
    // Refuse a mass-scaled run that would not be quasi-static, before it starts.
    double d = 0.0, rho = 0.0;
    grain_size_and_density(sim.particles, d, rho);
    prior_inertial_number_ =
        inertial_number(spec_.strain_rate_per_s, d, rho * mass_scale_, *spec_.mass_scaling_reference_stress_Pa);
    if (prior_inertial_number_ > spec_.inertial_number_limit && !spec_.allow_above_inertial_limit) {
      std::ostringstream m;
      m << "an inertial number I = rate d sqrt(rho f / p) <= " << spec_.inertial_number_limit << " (with d = " << d * 1e3
        << " mm, rho = " << rho << " kg/m^3, p = reference_stress), or mass_scaling.allow_above_limit = true";
      reader_->fail("mass_scaling.factor", m.str(), "I = " + num(prior_inertial_number_) + " at factor " + num(mass_scale_));
    }
  }

  void attach(Simulation<D>& sim, SeriesRecorder& recorder, std::vector<StopCondition>& stops) override {
    sim_ = &sim;
    test_.attach(sim, recorder, stops);
  }

  std::optional<double> expected_steps(double dt_s) const override { return test_.expected_steps(dt_s); }

  std::string header() const override {
    std::ostringstream o;
    o << "platen: strain rate " << test_.platen_speed_m_s() / test_.height_m() << " 1/s, H0 = " << test_.height_m() * 1e3
      << " mm, speed " << test_.platen_speed_m_s() << " m/s, loaded area " << test_.area_m2() << " m^2";
    if (test_.bedding_m() > 0.0)
      o << "; bedding " << test_.bedding_m() * 1e3 << " mm seats " << test_.seated_bottom() << " + " << test_.seated_top()
        << " spheres on the platens";
    o << "\n";
    return o.str();
  }

  std::string mass_scaling_note() const override {
    return "; inertial number before the run I = " + num(prior_inertial_number_) +
           " (at the reference stress; the limit is " + num(spec_.inertial_number_limit) + ")";
  }

  std::vector<std::pair<std::string, double>> start_attributes() const override {
    return {{"platen_strain_rate_per_s", spec_.strain_rate_per_s}};
  }

  std::vector<std::pair<std::string, double>> end_attributes() const override {
    return {{"strain", test_.strain()}, {"stress_Pa", test_.stress_Pa()}};
  }

  typename Loading<D>::SampleReads sample_reads() const override { return {false, {}}; }  // the platens' forces and travel

  std::vector<std::pair<std::string, const Snapshot*>> snapshots() const override {
    std::vector<std::pair<std::string, const Snapshot*>> s;
    if (test_.peak_snapshot()) s.emplace_back("peak", &*test_.peak_snapshot());
    for (const auto& [name, snap] : test_.strain_snapshots()) s.emplace_back(name, &snap);
    return s;
  }

  void save_state(StateWriter& out) const override { test_.save_state(out); }
  void restore_state(StateReader& in) override { test_.restore_state(in); }

  Measurement finish(RunFile& file, const RunEnd& end, std::vector<std::string>& lines) override {
    const auto metrics =
        stress_strain_metrics(test_.curve_strain(), test_.curve_stress_Pa(), 0.1, 0.4, test_.curve_arrival_index());
    const InertiaIndicators in = test_.inertia();
    const auto& peak = test_.peak();
    file.set_number_attribute("/meta", "peak_stress_Pa", peak.stress_Pa);
    file.set_text_attribute("/meta", "test", spec_.test);
    file.set_number_attribute("/meta", "strain_at_peak", peak.strain);
    file.set_number_attribute("/meta", "transient_peak_stress_Pa", test_.transient_peak().stress_Pa);
    if (metrics.E_Pa) file.set_number_attribute("/meta", "E_secant_10_40_Pa", *metrics.E_Pa);
    file.set_number_attribute("/meta", "post_peak_energy_J_m3", metrics.post_peak_energy_J_m3);
    if (metrics.softening_slope_Pa) file.set_number_attribute("/meta", "softening_slope_Pa", *metrics.softening_slope_Pa);
    file.set_number_attribute("/meta", "density_kg_m3", in.density_kg_m3);
    file.set_number_attribute("/meta", "wave_speed_m_s", in.wave_speed_m_s);
    file.set_number_attribute("/meta", "wave_stress_ratio", in.wave_stress_ratio);
    file.set_number_attribute("/meta", "transits_before_peak", in.transits_before_peak);
    file.set_number_attribute("/meta", "inertial_number_at_peak", in.inertial_number);
    file.set_number_attribute("/meta", "mass_scale", sim_->mass_scale);

    std::ostringstream o;
    // A stopped run may not have reached its peak: its highest stress is not shown as an f_c.
    const std::string f = measures(spec_).strength_symbol;
    o << (end.aborted ? "  highest stress before the stop (not a confirmed " + f + ") = " : "  peak stress " + f + " = ")
      << peak.stress_Pa / 1e6 << " MPa at strain " << peak.strain << " (alpha_d = " << sim_->damping_alpha << ")"
      << (test_.tension() ? ", tension positive" : "");
    lines.push_back(o.str());
    if (test_.tension()) {
      o.str("");
      o << "  glue: " << test_.glue_broken() << " of " << test_.glued_spheres() << " glued spheres came off the platens";
      lines.push_back(o.str());
      file.set_number_attribute("/meta", "glued_spheres", static_cast<double>(test_.glued_spheres()));
      file.set_number_attribute("/meta", "glue_broken", static_cast<double>(test_.glue_broken()));
      if (specimen_.neck_width_m > 0.0 && spec_.axis == D - 1) {
        broke_outside_neck_ = dog_bone_check(file, lines);
      }
    }
    const auto& tp = test_.transient_peak();
    if (test_.arrival_time_s() && tp.stress_Pa > 0.5 * peak.stress_Pa) {
      o.str("");
      o << "  impact transient before the load reached the bottom platen: mean stress " << tp.stress_Pa / 1e6
        << " MPa at strain " << tp.strain << " (not counted as " << f << ")";
      lines.push_back(o.str());
    }
    const bool quasi_static_branch = in.wave_speed_m_s > 0.0 && in.transits_before_peak >= 2.0;
    o.str("");
    o << "  E = " << (metrics.E_Pa ? std::to_string(*metrics.E_Pa / 1e9) + " GPa" : std::string("n/a"))
      << " (secant of the rising branch between 10 % and 40 % of " << f << ")";
    if (metrics.E_Pa && !quasi_static_branch)
      o << " -- apparent: fewer than 2 wave transits before the peak, the branch is a wave transient";
    lines.push_back(o.str());
    o.str("");
    o << "  after the peak: " << metrics.post_peak_energy_J_m3 / 1e3 << " kJ/m^3 to the end of the curve; softening slope "
      << (metrics.softening_slope_Pa ? std::to_string(*metrics.softening_slope_Pa / 1e9) + " GPa" : std::string("n/a"))
      << " (secant from the peak to 70 % of it)";
    lines.push_back(o.str());
    o.str("");
    o << "  inertia: rho c v / " << f << " = " << in.wave_stress_ratio << ", " << in.transits_before_peak
      << " wave transits before the peak (c = " << in.wave_speed_m_s << " m/s measured from the load's arrival"
      << " at the bottom platen, rho = " << in.density_kg_m3 << " kg/m^3)";
    if (in.wave_speed_m_s == 0.0) o << " -- the load never reached the bottom platen";
    else if (in.transits_before_peak < 2.0 || in.wave_stress_ratio > 0.5)
      o << " -- wave dominated (N_tr < 2 or rho c v > " << f << " / 2): " << f << " is apparent";
    lines.push_back(o.str());
    o.str("");
    o << "  inertial number at the peak I = " << in.inertial_number << " (rate d sqrt(rho / " << f << ")";
    if (sim_->mass_scale != 1.0) {
      o << ", masses x " << sim_->mass_scale << ")";
      if (in.inertial_number > spec_.inertial_number_limit) o << " -- above the limit " << spec_.inertial_number_limit << ": not quasi-static";
    } else {
      o << ")";
    }
    lines.push_back(o.str());

    Measurement m = measures(spec_);
    m.strength_Pa = peak.stress_Pa;
    m.rate_per_s = spec_.strain_rate_per_s;
    m.strain_at_peak = peak.strain;
    m.E_Pa = metrics.E_Pa;
    // Wave dominated (N_tr < 2 or rho c v / f_c > 0.5, docs/model.md section 7): the strength is
    // apparent, and the secant is the impact, not a modulus.
    wave_dominated_ = in.transits_before_peak < 2.0 || in.wave_stress_ratio > 0.5;
    m.E_apparent = wave_dominated_;
    m.apparent = wave_dominated_ || broke_outside_neck_;
    m.apparent_reason = broke_outside_neck_ ? "broke outside the dog-bone's neck (at an end)" : wave_dominated_ ? "wave dominated" : "";
    o.str("");
    o.precision(3);
    o << "N_tr " << in.transits_before_peak << ", rho c v/" << f << " " << in.wave_stress_ratio;
    indicators_ = o.str();
    m.indicators = indicators_ + (wave_dominated_ ? " (wave dominated)" : "") + (broke_outside_neck_ ? ", broke outside the neck" : "");
    m.curve_strain = "/series/strain";
    m.curve_stress = "/series/stress";
    m.strain_series = "strain";
    m.density_kg_m3 = in.density_kg_m3;
    m.wave_speed_m_s = in.wave_speed_m_s;
    return m;
  }

  // A dog-bone pulled along its height is valid when it broke in its reduced section (the neck and
  // its fillets), as a tension specimen that breaks at a grip is discarded: the bonds the run broke,
  // by their midpoints now, inside it and outside. True if most lie outside.
  bool dog_bone_check(RunFile& file, std::vector<std::string>& lines) const {
    const auto& B = sim_->bonds;
    const auto& P = sim_->particles;
    std::size_t broken = 0, inside = 0;
    for (std::size_t b = 0; b < B.size(); ++b) {
      if (!broke(B.failure[b])) continue;
      ++broken;
      const double h = 0.5 * (P.position[static_cast<std::size_t>(B.i[b])][D - 1] + P.position[static_cast<std::size_t>(B.j[b])][D - 1]);
      if (h >= specimen_.reduced_from_m && h <= specimen_.reduced_to_m) ++inside;
    }
    const bool outside = broken > 0 && 2 * inside < broken;
    std::ostringstream o;
    o << "  dog-bone: " << inside << " of " << broken << " broken bonds in the reduced section (the neck and its fillets, "
      << specimen_.reduced_from_m * 1e3 << " to " << specimen_.reduced_to_m * 1e3 << " mm along the height)";
    if (outside) o << " -- it broke outside the neck, at an end: f_t is apparent (a longer end, a larger fillet radius or a narrower neck)";
    lines.push_back(o.str());
    file.set_number_attribute("/meta", "dog_bone_bonds_broken", static_cast<double>(broken));
    file.set_number_attribute("/meta", "dog_bone_bonds_in_reduced_section", static_cast<double>(inside));
    return outside;
  }

  // The platen mechanics (stress, strain, peak), for tests and tools of this folder.
  const PlatenTest<D>& test() const { return test_; }
  // The inertial number a mass-scaled run was judged by before it started (0 without mass scaling).
  double prior_inertial_number() const { return prior_inertial_number_; }

  static Measurement measures(const PlatenSpec& spec) {
    Measurement m;
    const bool tension = spec.test == "tension";
    m.test = tension ? "direct-tension" : "platen";
    m.title = tension ? "direct tension between glued platens" : "platen compression";
    m.strength_symbol = tension ? "f_t" : "f_c";
    m.kind = tension ? LoadKind::tension : LoadKind::compression;
    m.measures_modulus = true;
    m.reference_candidate = true;
    return m;
  }

 protected:
  PlatenSpec spec_;
  PlatenTest<D> test_;
  SpecimenReport specimen_;
  const SceneReader* reader_;  // used while the run is built (add_to) only
  double mass_scale_ = 1.0;
  double prior_inertial_number_ = 0.0;
  Simulation<D>* sim_ = nullptr;
  bool wave_dominated_ = false, broke_outside_neck_ = false;
  std::string indicators_;
};

// The Brazilian test: a disc (2D) or a cylinder across its axis (3D) split between the platens;
// f_t = k 2 P / (pi D t), valid only if the disc split along the loaded diameter (disc_split.hpp).
template <int D>
class BrazilianLoading final : public PlatenLoading<D> {
 public:
  using PlatenLoading<D>::PlatenLoading;

  typename Loading<D>::SampleReads sample_reads() const override { return {false, gauge_.slots()}; }  // the centre gauge

  void attach(Simulation<D>& sim, SeriesRecorder& recorder, std::vector<StopCondition>& stops) override {
    PlatenLoading<D>::attach(sim, recorder, stops);
    const auto& disc = this->test_.disc();
    if (!disc) return;
    watch_.emplace(*disc, sim.bonds, [&](std::int32_t slot, int k) { return sim.particles.position[slot][k]; });
    gauge_ = CentreGauge<D>(*disc, sim.particles);
    sim.pipeline.add({"brazilian_centre_gauge", "the disc's centre gauge and its splitting stress at every sample", Hook::sample,
                      [this](std::int64_t) {
                        time_s_.push_back(this->sim_->time_s);
                        f_t_Pa_.push_back(this->test_.disc()->splitting_stress_Pa(this->test_.stress_Pa() * this->test_.area_m2()));
                        centre_strain_.push_back(gauge_.strain(this->sim_->particles));
                      },
                      sim.sample_every});
    recorder.add({"brazilian_centre_strain", "", "strain across the disc's centre over R/2, tension positive"},
                 [this] { return gauge_.strain(this->sim_->particles); });
  }

  void save_state(StateWriter& out) const override {
    PlatenLoading<D>::save_state(out);
    const_cast<BrazilianLoading&>(*this).transfer_gauge(out);  // the writer only reads the fields
  }
  void restore_state(StateReader& in) override {
    PlatenLoading<D>::restore_state(in);
    transfer_gauge(in);
  }

  Measurement finish(RunFile& file, const RunEnd& end, std::vector<std::string>& lines) override {
    auto& test = this->test_;
    std::optional<SplitCheck> split;  // did the disc split through its centre?
    if (watch_ && test.peak_snapshot()) split = watch_->by_step(this->sim_->bonds, test.peak_snapshot()->step);
    const std::size_t first_own_line = lines.size();
    Measurement m = PlatenLoading<D>::finish(file, end, lines);
    file.set_number_attribute("/meta", "splitting_tensile_strength_Pa", test.splitting_tensile_strength_Pa());
    // The tensile strain rate at the centre over the rise of f_t (centre_gauge.hpp): the rate its DIF
    // is read at, as for a disc between the bars.
    const SplittingRise rise = splitting_rise(time_s_, f_t_Pa_, centre_strain_);
    file.set_number_attribute("/meta", "splitting_loading_rate_Pa_s", rise.stress_rate_Pa_s);
    file.set_number_attribute("/meta", "splitting_centre_strain_rate_per_s", rise.strain_rate_per_s);
    if (split) {
      file.set_number_attribute("/meta", "brazilian_bonds_broken_at_peak", static_cast<double>(split->broken));
      file.set_number_attribute("/meta", "brazilian_bonds_in_band", static_cast<double>(split->in_band));
      file.set_number_attribute("/meta", "brazilian_split_through_centre", split->valid() ? 1.0 : 0.0);
    }
    const bool valid = split && split->valid();
    std::ostringstream o;
    o << "  Brazilian test: splitting tensile strength f_t = k 2 P / (pi D t) = " << test.splitting_tensile_strength_Pa() / 1e6
      << " MPa (the peak stress above is P / (D t)); "
      << (valid ? "the disc split through its centre"
                : "NOT a splitting failure: the bonds broken by the peak are not along the loaded diameter "
                  "(a contact failure under a platen; soften the platens, platen.E_c, or widen the flats)")
      << " (" << (split ? split->in_band : 0) << " of " << (split ? split->broken : 0)
      << " bonds broken by the peak within R/4 of the loaded diameter, " << (split ? split->in_centre : 0)
      << " of them within R/2 of the centre)";
    o << "; rise from 20 % to 80 % of f_t in " << rise.seconds * 1e6 << " us: loading rate " << rise.stress_rate_Pa_s / 1e9
      << " GPa/s, centre strain rate " << rise.strain_rate_per_s << " 1/s (gauge across the centre over R/2; the DIF's rate)";
    lines.insert(lines.begin() + static_cast<long>(first_own_line) + 1, o.str());

    const Measurement kind = measures(this->spec_);
    m.test = kind.test;
    m.title = kind.title;
    m.strength_symbol = kind.strength_symbol;
    m.kind = kind.kind;
    m.measures_modulus = kind.measures_modulus;
    m.strength_Pa = test.splitting_tensile_strength_Pa();
    if (rise.strain_rate_per_s > 0.0) m.rate_per_s = rise.strain_rate_per_s;
    m.apparent = this->wave_dominated_ || !valid;
    m.apparent_reason = !valid ? "not split through the centre: a contact failure under a platen (soften the platens, "
                                 "platen.E_c, or widen the flats)"
                               : m.apparent_reason;
    // A non-split is apparent too, but says so in the indicators: the parenthesis names only the wave question.
    m.indicators = this->indicators_ + (valid ? ", split through the centre" : ", NOT split through the centre") +
                   (this->wave_dominated_ ? " (wave dominated)" : "");
    m.curve_note = "P / (D t)";
    return m;
  }

  static Measurement measures(const PlatenSpec& spec) {
    Measurement m = PlatenLoading<D>::measures(spec);
    m.test = "brazilian";
    m.title = "Brazilian splitting";
    m.strength_symbol = "f_t";
    m.kind = LoadKind::tension;
    m.measures_modulus = false;
    return m;
  }

 private:
  template <class Archive>
  void transfer_gauge(Archive& a) {
    typename Archive::Scope scope(a, "brazilian");
    a.field("time_s", time_s_);
    a.field("f_t_Pa", f_t_Pa_, time_s_.size());
    a.field("centre_strain", centre_strain_, time_s_.size());
  }
  std::optional<SplitWatch> watch_;  // the bonds classified by where they lie in the disc
  CentreGauge<D> gauge_;
  std::vector<double> time_s_, f_t_Pa_, centre_strain_;  // at every sample
};

extern template class PlatenLoading<2>;
extern template class PlatenLoading<3>;
extern template class BrazilianLoading<2>;
extern template class BrazilianLoading<3>;

}  // namespace kolsky
