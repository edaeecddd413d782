// The [spall] loading of spall_loading.hpp, and its registration.
#include "spall_loading.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/wall_bedding.hpp"
#include "run/loading_registry.hpp"
#include "run/time_record.hpp"

namespace kolsky {

template <int D>
SpallLoading<D>::SpallLoading(const SpallSpec& spec, const LoadingContext& c) : spec_(spec) {
  lo_m_ = c.specimen.box_min[spec.axis];
  hi_m_ = c.specimen.box_max[spec.axis];
  area_m2_ = c.specimen.cross_section_m2(spec.axis);
  const double d_b = spec.bar.bar_diameter_m;
  // 2D: the bar's area is its diameter times the specimen's depth (docs/model.md section 6).
  bar_area_m2_ = D == 2 ? d_b * c.specimen.depth_m : 0.25 * M_PI * d_b * d_b;
  mean_diameter_m_ = c.specimen.mean_diameter_m;
}

template <int D>
void SpallLoading<D>::add_to(Simulation<D>& sim) {
  const double E = spec_.face_E_c_Pa ? *spec_.face_E_c_Pa : sim.interfaces.max_modulus_Pa();
  face_ = sim.walls.size();
  sim.walls.push_back(axis_wall<D>("bar_face", spec_.axis, lo_m_, true, E));
  seated_ = bed_plane_wall(sim.walls[face_], sim.particles, spec_.bedding_m, [](std::size_t) { return true; });  // a bar's end, no flats
}

template <int D>
double SpallLoading<D>::face_force_N() const {
  const auto& w = sim_->walls[face_];
  return w.force_on_particles_N.dot(w.normal);
}

template <int D>
double SpallLoading<D>::free_end_velocity_m_s() const {
  const auto& P = sim_->particles;
  double v = 0.0;
  for (auto i : free_end_gauge_.slots) v += P.velocity[i][spec_.axis];
  return free_end_gauge_.slots.empty() ? 0.0 : v / static_cast<double>(free_end_gauge_.slots.size());
}

template <int D>
void SpallLoading<D>::attach(Simulation<D>& sim, SeriesRecorder& rec, std::vector<StopCondition>&) {
  sim_ = &sim;
  const auto& P = sim.particles;
  mass_kg_ = 0.0;
  std::vector<std::int32_t> end;
  built_position_.resize(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    built_position_[i] = P.position[i][spec_.axis];
    mass_kg_ += P.mass[i];
    if (P.position[i][spec_.axis] + P.radius[i] > hi_m_ - mean_diameter_m_) end.push_back(static_cast<std::int32_t>(i));
  }
  free_end_gauge_ = GaugePoint<D>::of(P, std::move(end));
  bar_.emplace(spec_.bar, bar_area_m2_);
  bar_->build(sim.dt_s);
  sim.pipeline.add({"spall_bar",
                    "striker and incident bar (" + std::to_string(bar_->substeps()) + " bar step(s) per DEM step, " +
                        std::to_string(bar_->bar().nodes()) + " nodes); the face moves with the bar's end",
                    Hook::after_forces, [this](std::int64_t) {
                      const double F = face_force_N();
                      const double travel = bar_->advance(bar_->time_offset_s() + sim_->time_s + sim_->dt_s, F);
                      sim_->walls[face_].velocity_m_s = (travel / sim_->dt_s) * Dim<D>::Vec::Unit(spec_.axis);
                      time_.push_back(sim_->time_s);
                      face_force_.push_back(F);
                      sim_->share_spheres(free_end_gauge_.slots);  // split over ranks: from their owners
                      free_end_.push_back(free_end_velocity_m_s());
                    }});
  rec.add({"spall_face_force", "N", "the bar face's force on the specimen, compression positive"}, [this] { return face_force_N(); });
  rec.add({"spall_free_end_velocity", "m/s", "the free end's velocity (the spheres within a mean diameter of it), away from the bar"},
          [this] { return free_end_velocity_m_s(); });
  rec.add({"spall_gauge_strain", "", "the incident bar's gauge, compression positive"}, [this] { return bar_->gauge_strain(); });
}

template <int D>
std::string SpallLoading<D>::header() const {
  std::ostringstream o;
  o << "spall: striker " << bar_->striker().length_m() << " m at " << spec_.bar.striker_speed_m_s << " m/s on a "
    << bar_->bar().length_m() << " m bar (c_0 " << bar_->bar().wave_speed() << " m/s, area " << bar_area_m2_
    << " m^2), gauge " << bar_->gauge_m() << " m from the face; specimen " << (hi_m_ - lo_m_) * 1e3 << " mm long, section "
    << area_m2_ << " m^2, its far end free (" << free_end_gauge_.slots.size() << " spheres read as the vibrometer's spot)";
  if (spec_.bedding_m > 0.0) o << "; bedding " << spec_.bedding_m * 1e3 << " mm seats " << seated_ << " spheres on the face";
  o << "; the pulse reached the face after " << bar_->time_offset_s() << " s of bar time\n";
  return o.str();
}

template <int D>
std::vector<std::pair<std::string, double>> SpallLoading<D>::start_attributes() const {
  return {{"spall_specimen_length_m", hi_m_ - lo_m_}, {"spall_specimen_area_m2", area_m2_}};
}

template <int D>
SpallResult SpallLoading<D>::evaluate() const {
  SpallResult r;
  r.length_m = hi_m_ - lo_m_;
  // Mass over the outline's volume (the section times the length): the density a lab weighs.
  r.density_kg_m3 = mass_kg_ / (area_m2_ * r.length_m);
  // The front's time of flight: at the face and at the free end, each where it first reaches 10 % of
  // its largest. The body's transit by cross-correlation up to the pullback minimum.
  const auto t_in = first_reaching(time_, face_force_, 0.1), t_out = first_reaching(time_, free_end_, 0.1);
  if (t_in && t_out && *t_out > *t_in) r.front_speed_m_s = r.length_m / (*t_out - *t_in);
  r.pullback = find_pullback(time_, free_end_);
  if (r.pullback)
    if (const auto transit = transit_by_correlation(time_, face_force_, free_end_, r.pullback->t_min_s))
      r.wave_speed_m_s = r.length_m / *transit;
  if (r.pullback && r.wave_speed_m_s) {
    r.pullback_stress_Pa = r.pullback->stress_Pa(r.density_kg_m3, *r.wave_speed_m_s);
    r.strain_rate_per_s = r.pullback->strain_rate_per_s(*r.wave_speed_m_s);
    if (r.front_speed_m_s)
      r.two_speed_stress_Pa = r.pullback->two_speed_stress_Pa(r.density_kg_m3, *r.wave_speed_m_s, *r.front_speed_m_s);
  }
  // The spall plane: where most bonds broke in tension once the reflected pulse's front had reached
  // them (at t_out + x / c_front, x from the free end; breaks before it are the compressive pass's,
  // under the face or across the specimen), by their midpoints as built.
  const auto& B = sim_->bonds;
  std::vector<double> at, at_time;
  for (std::size_t b = 0; b < B.size(); ++b) {
    if (B.failure[b] != FailureMode::tensile) continue;
    ++r.tensile_breaks;
    const double mid = 0.5 * (built_position_[static_cast<std::size_t>(B.i[b])] + built_position_[static_cast<std::size_t>(B.j[b])]);
    const double t_break = static_cast<double>(B.step_broken[b]) * sim_->dt_s;
    if (r.front_speed_m_s && t_out && t_break >= *t_out + (hi_m_ - mid - mean_diameter_m_) / *r.front_speed_m_s) {
      at.push_back(mid);
      at_time.push_back(t_break);
      ++r.reflected_tensile_breaks;
    }
  }
  const double bin = std::max(mean_diameter_m_, 1e-6);
  if (const auto plane = fullest_plane_m(at, lo_m_, hi_m_, bin); plane && r.wave_speed_m_s) {
    r.spall_plane_from_free_end_m = hi_m_ - *plane;
    // When the plane first cracked: the earliest of its breaks.
    double cracked = INFINITY;
    for (std::size_t k = 0; k < at.size(); ++k)
      if (std::abs(at[k] - *plane) <= 0.5 * bin) cracked = std::min(cracked, at_time[k]);
    r.spall_time_s = cracked;
    // The tension there until it cracked: the free end's record up to the time the crack's own wave
    // could reach it (the reconstruction's instants up to the crack).
    r.plane_stress_Pa = free_end_tension_Pa(time_, free_end_, r.density_kg_m3, *r.wave_speed_m_s,
                                            *r.spall_plane_from_free_end_m, cracked + *r.spall_plane_from_free_end_m / *r.wave_speed_m_s);
  }
  return r;
}

template <int D>
template <class Archive>
void SpallLoading<D>::transfer_state(Archive& a) {
  typename Archive::Scope scope(a, "spall");
  if constexpr (Archive::reading) bar_->restore_state(a);
  else bar_->save_state(a);
  a.field("time", time_);
  a.field("face_force", face_force_, time_.size());
  a.field("free_end", free_end_, time_.size());
}

template <int D>
void SpallLoading<D>::save_state(StateWriter& out) const {
  const_cast<SpallLoading&>(*this).transfer_state(out);  // the writer only reads the fields
}

template <int D>
void SpallLoading<D>::restore_state(StateReader& in) {
  transfer_state(in);
}

template <int D>
Measurement SpallLoading<D>::measures() {
  Measurement m;
  m.test = "spall";
  m.title = "Hopkinson-bar spalling";
  m.strength_symbol = "f_t";
  m.kind = LoadKind::tension;
  m.rate_measured = true;
  m.strain_series = "spall_free_end_velocity";
  return m;
}

template <int D>
Measurement SpallLoading<D>::finish(RunFile& file, const RunEnd&, std::vector<std::string>& lines) {
  const SpallResult r = evaluate();
  // The vibrometer's record: the free end's velocity resampled at its rate (linear between steps).
  std::vector<double> vt, vv;
  resample_record(time_, free_end_, spec_.vibrometer_rate_hz, vt, vv);
  file.write_doubles("/spall/free_end/time", vt, 1, "s");
  file.write_doubles("/spall/free_end/velocity", vv, 1, "m/s");
  file.write_doubles("/spall/face/time", time_, 1, "s");
  file.write_doubles("/spall/face/force", face_force_, 1, "N");
  file.write_doubles("/spall/gauge/time", bar_->gauge_time_s(), 1, "s");
  file.write_doubles("/spall/gauge/strain", bar_->gauge_strain_record(), 1, "");
  file.set_number_attribute("/meta", "spall_density_kg_m3", r.density_kg_m3);
  file.set_number_attribute("/meta", "spall_tensile_breaks", static_cast<double>(r.tensile_breaks));
  file.set_number_attribute("/meta", "spall_reflected_tensile_breaks", static_cast<double>(r.reflected_tensile_breaks));
  if (r.wave_speed_m_s) file.set_number_attribute("/meta", "spall_wave_speed_m_s", *r.wave_speed_m_s);
  if (r.front_speed_m_s) file.set_number_attribute("/meta", "spall_front_speed_m_s", *r.front_speed_m_s);
  if (r.pullback) {
    file.set_number_attribute("/meta", "spall_v_max_m_s", r.pullback->v_max_m_s);
    file.set_number_attribute("/meta", "spall_v_min_m_s", r.pullback->v_min_m_s);
    file.set_number_attribute("/meta", "spall_rebound", r.pullback->rebound ? 1.0 : 0.0);
  }
  if (r.pullback_stress_Pa) file.set_number_attribute("/meta", "spall_pullback_stress_Pa", *r.pullback_stress_Pa);
  if (r.strain_rate_per_s) file.set_number_attribute("/meta", "spall_strain_rate_per_s", *r.strain_rate_per_s);
  if (r.two_speed_stress_Pa) file.set_number_attribute("/meta", "spall_two_speed_stress_Pa", *r.two_speed_stress_Pa);
  if (r.spall_plane_from_free_end_m) file.set_number_attribute("/meta", "spall_plane_from_free_end_m", *r.spall_plane_from_free_end_m);
  if (r.plane_stress_Pa) file.set_number_attribute("/meta", "spall_plane_stress_Pa", *r.plane_stress_Pa);
  if (r.spall_time_s) file.set_number_attribute("/meta", "spall_time_s", *r.spall_time_s);

  std::ostringstream o;
  o << "  spall: density " << r.density_kg_m3 << " kg/m^3, wave speed "
    << (r.wave_speed_m_s ? num(*r.wave_speed_m_s) + " m/s (the pulse's body: face force and free-end velocity cross-correlated)"
                         : std::string("n/a (the pulse never reached the free end)"));
  if (r.front_speed_m_s) o << ", its front " << num(*r.front_speed_m_s) << " m/s (time of flight of the feet)";
  lines.push_back(o.str());
  o.str("");
  if (r.pullback) {
    o << "  free end: v_max " << r.pullback->v_max_m_s << " m/s at " << r.pullback->t_max_s * 1e6 << " us, then "
      << r.pullback->v_min_m_s << " m/s at " << r.pullback->t_min_s * 1e6 << " us"
      << (r.pullback->rebound ? " and a rebound (the spall signal)" : " with no rebound after it (no spall signal)");
    if (r.pullback_stress_Pa)
      o << "; pullback stress rho c dv / 2 = " << *r.pullback_stress_Pa / 1e6 << " MPa at " << *r.strain_rate_per_s << " 1/s";
    if (r.two_speed_stress_Pa)
      o << " (Novikov's two-speed form, the spall signal's front at the front's speed: " << *r.two_speed_stress_Pa / 1e6 << " MPa)";
    lines.push_back(o.str());
  } else {
    lines.push_back("  free end: it never moved (the pulse did not reach it)");
  }
  o.str("");
  o << "  " << r.tensile_breaks << " bonds broke in tension, " << r.reflected_tensile_breaks
    << " of them once the reflected pulse had reached them";
  if (r.spall_plane_from_free_end_m)
    o << "; most of those " << *r.spall_plane_from_free_end_m * 1e3 << " mm from the free end (the spall plane, first cracked at "
      << *r.spall_time_s * 1e6 << " us)";
  if (r.plane_stress_Pa)
    o << ", where the free end's record gives a tension of " << *r.plane_stress_Pa / 1e6 << " MPa until then (1D waves)"
      << (r.pullback_stress_Pa && *r.plane_stress_Pa < 0.5 * *r.pullback_stress_Pa
              ? " -- below half the pullback stress: 1D waves do not explain the crack there (lateral inertia, a dispersed front)"
              : "");
  lines.push_back(o.str());
  lines.push_back("  records: " + file.path() + " /spall/free_end (the vibrometer), /spall/face, /spall/gauge");

  Measurement m = measures();
  const bool spalled = r.pullback && r.pullback->rebound && r.reflected_tensile_breaks > 0;
  if (r.pullback_stress_Pa) {
    m.strength_Pa = *r.pullback_stress_Pa;
    m.rate_per_s = r.strain_rate_per_s;
    m.apparent = !spalled;
    m.apparent_reason = spalled ? "" : "no spall: the free end's velocity has no rebound, or no bond broke in tension";
    m.indicators = spalled ? "pullback with rebound" : "no spall signal";
  } else {
    m.problem = "no pullback: the pulse did not reach the free end, or its speed is unknown";
  }
  m.density_kg_m3 = r.density_kg_m3;
  m.wave_speed_m_s = r.wave_speed_m_s;
  return m;
}

template class SpallLoading<2>;
template class SpallLoading<3>;

namespace {

class SpallScene final : public LoadingScene {
 public:
  SpallScene(SceneReader& r, const EngineScene& e) : spec_(read_spall_scene(r, e.dimension)) {}
  Measurement measures() const override { return SpallLoading<2>::measures(); }
  std::unique_ptr<Loading<2>> build_2d(const LoadingContext& c) const override { return std::make_unique<SpallLoading<2>>(spec_, c); }
  std::unique_ptr<Loading<3>> build_3d(const LoadingContext& c) const override { return std::make_unique<SpallLoading<3>>(spec_, c); }
  std::string rate_hint() const override { return "its rate is the striker's (vary spall.striker.velocity)"; }

 private:
  SpallSpec spec_;
};

const RegisterLoading kSpall{{"spall", "a long specimen on the end of a struck Hopkinson bar, its far end free: spalling",
                              [](SceneReader& r, const EngineScene& e) -> std::unique_ptr<LoadingScene> {
                                return std::make_unique<SpallScene>(r, e);
                              },
                              ""}};

}  // namespace

}  // namespace kolsky
