#include "bending_rig.hpp"

#include <algorithm>
#include <cmath>

#include "engine/number_text.hpp"
#include "engine/roller_seat.hpp"
#include "engine/sums_in_blocks.hpp"

namespace kolsky {

template <int D>
BendingRig<D>::BendingRig(const BendingSpec& spec, const SpecimenReport& sp) : spec_(spec) {
  h_ = D - 1;
  centre_m_ = 0.5 * (sp.box_min[0] + sp.box_max[0]);
  mouth_m_ = sp.box_min[h_];
  top_m_ = sp.box_max[h_];
  mean_diameter_m_ = sp.mean_diameter_m;
  beam_.span_m = spec.span_m;
  beam_.load_span_m = spec.four_point() ? spec.load_span_m : 0.0;
  beam_.height_m = top_m_ - mouth_m_;
  beam_.breadth_m = D == 2 ? sp.depth_m : sp.box_max[1] - sp.box_min[1];
  beam_.round_bar = D == 3 && sp.cylinder_axis == 0 && sp.flat_face == 0;
  beam_.semicircular = spec.semicircular;
  crack_plane_m_ = centre_m_;
  if (sp.notch.present) {
    notch_depth_m_ = sp.notch.depth_m;
    notch_width_m_ = sp.notch.width_m;
    crack_plane_m_ = sp.notch.plane_m;
    mouth_m_ = sp.notch.mouth_m;
  }
  crack_length_m_ = notch_depth_m_;
}

template <int D>
void BendingRig<D>::add_rollers(Simulation<D>& sim, const SceneReader& reader) {
  using Vec = typename Dim<D>::Vec;
  const auto& P = sim.particles;
  const double d = mean_diameter_m_, R = spec_.roller_radius_m;
  double x_lo = INFINITY, x_hi = -INFINITY;
  for (std::size_t i = 0; i < P.size(); ++i) {
    x_lo = std::min(x_lo, P.position[i][0] - P.radius[i]);
    x_hi = std::max(x_hi, P.position[i][0] + P.radius[i]);
  }
  if (0.5 * spec_.span_m > 0.5 * (x_hi - x_lo) - 1.5 * d)
    reader.fail("bending.span", "a span that leaves the beam at least 1.5 sphere diameters beyond each support (below " +
                                    num((x_hi - x_lo - 3.0 * d) * 1e3) + " mm for this " + num((x_hi - x_lo) * 1e3) +
                                    " mm beam)",
                num(spec_.span_m * 1e3) + " mm");
  if (beam_.semicircular && std::abs(beam_.height_m - 0.5 * (x_hi - x_lo)) > 2.0 * d)
    reader.fail("bending.specimen", "a half disc for a semi-circular bend (its height half its width along x, within two sphere diameters)",
                num(beam_.height_m * 1e3) + " mm high and " + num((x_hi - x_lo) * 1e3) + " mm wide");
  // A sphere is held by the beam when it has at least three bonds: with two it hinges about the line
  // through them (the law's bonds carry no moment), with fewer it is loose (a packing leaves some,
  // most of them on its faces). Gauge points hold only held spheres; unbonded specimens use all.
  std::vector<int> bonds_of(P.size(), 0);
  for (std::size_t b = 0; b < sim.bonds.size(); ++b) {
    ++bonds_of[sim.bonds.i[b]];
    ++bonds_of[sim.bonds.j[b]];
  }
  const int least_bonds = sim.bonds.size() > 0 ? 3 : 0;
  // A rigid aggregate's spheres hold no bonds among themselves but move with their body.
  if (sim.interfaces.clumps_rigid())
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.clump[i] >= 0) bonds_of[i] = std::max(bonds_of[i], least_bonds);
  // On a round bar's crest a roller meets one or two spheres; one that is not held hinges away from
  // it and the bar is never loaded. There the rollers are seated on held spheres and pass through
  // loose ones (a real bar's loose grain falls off its face). On a flat face a roller meets many.
  // Those few contacts lie beside the bar's axis, so their pushes turn it about its axis, on which it
  // would roll off frictionless rollers: a round bar's rollers turn freely and hold it along their
  // axes (a contact never slides along a roller), as a lab's free rollers do; across them only the
  // left support's pin holds it, as for any beam.
  std::vector<std::uint8_t> passes;
  if (beam_.round_bar)
    for (std::size_t i = 0; i < P.size(); ++i) passes.push_back(bonds_of[i] < least_bonds ? 1 : 0);
  const double E = spec_.roller_E_c_Pa ? *spec_.roller_E_c_Pa : sim.interfaces.max_modulus_Pa();
  Vec axis = Vec::Zero();
  if constexpr (D == 3) axis[1] = 1.0;
  const auto add = [&](const std::string& name, double x, double height, double speed, bool pin) {
    Vec c = Vec::Zero();
    c[0] = x;
    c[h_] = height;
    Wall<D> w = roller_wall<D>(name, c, R, axis, E);
    w.velocity_m_s[h_] = -speed;
    // A pin: a tangential spring whose Coulomb limit is never reached.
    w.tan_mu = pin || beam_.round_bar ? 1e6 : std::tan(spec_.roller_mu_deg * M_PI / 180.0);
    w.nu_c = pin || beam_.round_bar || spec_.roller_mu_deg > 0.0 ? spec_.roller_nu_c : 0.0;
    w.grips_along_axis_only = beam_.round_bar && !pin;
    w.passes = passes;
    sim.walls.push_back(w);
    return sim.walls.size() - 1;
  };
  // Each roller placed where it touches the first sphere it meets coming from below (supports) or
  // above (loading rollers): the beam is seated from the first step (roller_seat.hpp).
  const auto seated = [&](double x, bool below) { return roller_seat_height(P, x, h_, R, below, passes); };
  const double half = 0.5 * spec_.span_m;
  supports_ = {add("support_left", centre_m_ - half, seated(centre_m_ - half, true), 0.0, spec_.pinned_support),
               add("support_right", centre_m_ + half, seated(centre_m_ + half, true), 0.0, false)};
  const double v0 = spec_.ramp_time_s > 0.0 || spec_.cmod_control() || spec_.hopkinson_bar() ? 0.0 : spec_.speed_m_s;
  if (spec_.four_point()) {
    const double l = 0.5 * spec_.load_span_m;
    noses_ = {add("load_left", centre_m_ - l, seated(centre_m_ - l, false), v0, false),
              add("load_right", centre_m_ + l, seated(centre_m_ + l, false), v0, false)};
  } else {
    noses_ = {add("load", centre_m_, seated(centre_m_, false), v0, false)};
  }

  // The bottom-face spheres of an x window: those within three diameters of the window's lowest
  // point (a clip gauge's knife edge on a face as rough as the packing, and as loose: the face's own
  // spheres hold fewer bonds than those inside).
  const auto bottom_gauge = [&](double x_from, double x_to) {
    double lowest = INFINITY;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.position[i][0] > x_from && P.position[i][0] < x_to) lowest = std::min(lowest, P.position[i][h_] - P.radius[i]);
    std::vector<std::int32_t> slots;
    for (std::size_t i = 0; i < P.size(); ++i) {
      const auto& x = P.position[i];
      if (x[0] > x_from && x[0] < x_to && x[h_] < lowest + 3.0 * d && bonds_of[i] >= least_bonds)
        slots.push_back(static_cast<std::int32_t>(i));
    }
    return GaugePoint<D>::of(P, std::move(slots));
  };
  // The spheres within 1.5 diameters of the beam's mid-height at x (as a yoke's pins are fixed there:
  // away from the indentation under the rollers).
  const auto mid_height_gauge = [&](double x_from, double x_to, double mid_height) {
    std::vector<std::int32_t> slots;
    for (std::size_t i = 0; i < P.size(); ++i) {
      const auto& x = P.position[i];
      if (x[0] > x_from && x[0] < x_to && std::abs(x[h_] - mid_height) < 1.5 * d && bonds_of[i] >= least_bonds)
        slots.push_back(static_cast<std::int32_t>(i));
    }
    return GaugePoint<D>::of(P, std::move(slots));
  };
  const double mid_height = 0.5 * (mouth_m_ + top_m_);
  support_gauges_.clear();
  for (double xs : {centre_m_ - half, centre_m_ + half})
    support_gauges_.push_back(mid_height_gauge(xs - 1.5 * d, xs + 1.5 * d, mid_height));
  const double edge = 0.5 * notch_width_m_, reach = 4.0 * d;
  // Over a notch, the ligament's mid-height: the beam's mid-height would sit at the tip of a deep
  // notch, in the crack's own near field.
  midspan_gauge_ = mid_height_gauge(centre_m_ - edge - 1.5 * d, centre_m_ + edge + 1.5 * d,
                                    notch_depth_m_ > 0.0 ? 0.5 * (mouth_m_ + notch_depth_m_ + top_m_) : mid_height);
  cmod_left_ = bottom_gauge(crack_plane_m_ - edge - reach, crack_plane_m_ - edge);
  cmod_right_ = bottom_gauge(crack_plane_m_ + edge, crack_plane_m_ + edge + reach);
  if (support_gauges_[0].empty() || support_gauges_[1].empty() || midspan_gauge_.empty() || cmod_left_.empty() ||
      cmod_right_.empty())
    reader.fail("bending.span", "a beam with bonded spheres at mid-height over both supports and at midspan, and on its "
                                "bottom face beside the notch mouth",
                "an empty gauge point (a pore or a loose face where a gauge sits)");
  mass_between_supports_kg_ = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (std::abs(P.position[i][0] - centre_m_) < half) mass_between_supports_kg_ += P.mass[i];
}

template <int D>
double BendingRig<D>::cmod_gauge_length_m() const {
  return cmod_right_.initial_mean[0] - cmod_left_.initial_mean[0];
}

template <int D>
double BendingRig<D>::load_N() const {
  double p = 0.0;
  for (auto k : noses_) p -= sim_->walls[k].force_on_particles_N[h_];
  return p;
}

template <int D>
double BendingRig<D>::support_reaction_N(int k) const {
  return sim_->walls[supports_[static_cast<std::size_t>(k)]].force_on_particles_N[h_];
}

template <int D>
double BendingRig<D>::deflection_m() const {
  const double nose = load_point_travel_m();
  const double sink = -0.5 * (support_gauges_[0].displacement(sim_->particles)[h_] +
                              support_gauges_[1].displacement(sim_->particles)[h_]);
  return nose - sink;
}

template <int D>
double BendingRig<D>::midspan_deflection_m() const {
  const auto& P = sim_->particles;
  const double mid = -midspan_gauge_.displacement(P)[h_];
  const double sink = -0.5 * (support_gauges_[0].displacement(P)[h_] + support_gauges_[1].displacement(P)[h_]);
  return mid - sink;
}

template <int D>
double BendingRig<D>::cmod_m() const {
  const auto& P = sim_->particles;
  return cmod_right_.displacement(P)[0] - cmod_left_.displacement(P)[0];
}

template <int D>
double BendingRig<D>::cmod_target_m(double t_s) const {
  // The opening rate ramps in over ramp_time as the speed does under velocity control.
  const double r = spec_.cmod_rate_m_s, T = spec_.ramp_time_s;
  if (t_s < T) return 0.5 * r * t_s * t_s / T;
  return r * (t_s - 0.5 * T);
}

template <int D>
double BendingRig<D>::cmod_target_rate_m_s(double t_s) const {
  return spec_.cmod_rate_m_s * (t_s < spec_.ramp_time_s ? t_s / spec_.ramp_time_s : 1.0);
}

template <int D>
double BendingRig<D>::load_point_travel_m() const {
  double nose = 0.0;
  for (auto k : noses_) nose -= sim_->walls[k].displacement_m[h_];
  return nose / static_cast<double>(noses_.size());
}

template <int D>
double BendingRig<D>::load_point_speed_m_s() const {
  return -sim_->walls[noses_[0]].velocity_m_s[h_];
}

template <int D>
void BendingRig<D>::set_roller_speed(double v) {
  for (auto k : noses_) sim_->walls[k].velocity_m_s[h_] = -v;
}

template <int D>
void BendingRig<D>::measure_crack() {
  // The highest broken bond within W/2 of the crack plane, below the loading rollers' crushing zone.
  const auto& P = sim_->particles;
  const auto& B = sim_->bonds;
  const double band = 0.5 * beam_.height_m, ceiling = top_m_ - 3.0 * mean_diameter_m_;
  double highest = notch_depth_m_;
  for (std::size_t b = 0; b < B.size(); ++b) {
    // Split over ranks, a bond's state is current on the rank of its row (its sphere i).
    if (!broke(B.failure[b]) || !sim_->owns_sphere(static_cast<std::size_t>(B.i[b]))) continue;
    const auto mid = 0.5 * (P.position[B.i[b]] + P.position[B.j[b]]);
    if (std::abs(mid[0] - crack_plane_m_) > band || mid[h_] > ceiling) continue;
    highest = std::max(highest, mid[h_] - mouth_m_);
  }
  crack_length_m_ = sim_->max_over_ranks(highest);
}

template <int D>
void BendingRig<D>::note_first_crack() {
  // A broken bond in the tension half of the ligament (below its mid-height: the notch tip lies
  // there) between the supports (away from their crushing zones) is the beam's first crack: what
  // arms the post-peak stop. Looked for on the step a bond broke.
  if (cracked_) return;
  std::int64_t broken = 0;
  for (auto n : sim_->broken) broken += n;
  if (broken == broken_seen_) return;
  broken_seen_ = broken;
  const auto& P = sim_->particles;
  const auto& B = sim_->bonds;
  const double ligament_mid = 0.5 * (mouth_m_ + notch_depth_m_ + top_m_);
  const double reach = 0.5 * spec_.span_m - 3.0 * mean_diameter_m_;
  bool cracked = false;
  for (std::size_t b = 0; b < B.size() && !cracked; ++b) {
    if (!broke(B.failure[b]) || !sim_->owns_sphere(static_cast<std::size_t>(B.i[b]))) continue;  // as measure_crack
    const auto mid = 0.5 * (P.position[B.i[b]] + P.position[B.j[b]]);
    cracked = mid[h_] < ligament_mid && std::abs(mid[0] - centre_m_) < reach;
  }
  cracked_ = sim_->max_over_ranks(cracked ? 1.0 : 0.0) > 0.0;
}

template <int D>
std::optional<double> BendingRig<D>::expected_steps(double dt_s) const {
  if (!spec_.stop_deflection_m || spec_.cmod_control()) return std::nullopt;
  return (*spec_.stop_deflection_m / spec_.speed_m_s + 0.5 * spec_.ramp_time_s) / dt_s;
}

template <int D>
void BendingRig<D>::attach(Simulation<D>& sim, SeriesRecorder& rec, std::vector<StopCondition>& stops) {
  sim_ = &sim;
  if (sim.exchange) {
    // Split over ranks, the gauges' spheres go from their owners to every rank as soon as the
    // leapfrog has moved them: the CMOD control after it, the stops between steps, the monitor and
    // the samples of the next step all read them, and every rank must see what one rank would.
    for (const auto* g : {&support_gauges_[0], &support_gauges_[1], &midspan_gauge_, &cmod_left_, &cmod_right_})
      gauge_spheres_.insert(gauge_spheres_.end(), g->slots.begin(), g->slots.end());
    sim.pipeline.add({"bending_gauges_shared",
                      "the run is split over ranks: the " + std::to_string(gauge_spheres_.size()) +
                          " gauge spheres from their owners to every rank after each leapfrog",
                      Hook::integrate, [this](std::int64_t) { sim_->share_spheres(gauge_spheres_); }});
  }
  if (spec_.cmod_control()) {
    // The feedback acts over several wave transits of the span: 5 S / c, c = sqrt(E_c / rho) of the
    // stiffest interface and the spheres' density (at 1.35 S / c the loop chases the waves and rings).
    double d = 0.0, rho = 0.0;
    grain_size_and_density(sim.particles, d, rho);
    const double c = std::sqrt(sim.interfaces.max_modulus_Pa() / rho);
    feedback_time_s_ = spec_.cmod_response_time_s > 0.0 ? spec_.cmod_response_time_s : 5.0 * spec_.span_m / c;
  }
  sim.pipeline.add({"bending_monitor", "load, deflection and the work of the load every step, for the peak and G_F",
                    Hook::after_forces, [this](std::int64_t) {
                      const double p = load_N(), delta = deflection_m();
                      work_J_ += 0.5 * (p + previous_load_N_) * (delta - previous_deflection_m_);
                      // The impulse of the supports less the load up to the last step (the sample
                      // of this step sees the velocities before this step's forces act).
                      net_impulse_Ns_ += (previous_reactions_N_ - previous_load_N_) * previous_dt_s_;
                      previous_reactions_N_ = support_reaction_N(0) + support_reaction_N(1);
                      previous_dt_s_ = sim_->dt_s;
                      previous_load_N_ = p;
                      previous_deflection_m_ = delta;
                      // Seating: until the supports carry half the load, a load is the loading
                      // roller's impact on a beam that floats on its supports. The post-peak stop is
                      // armed once the beam has cracked and the load has risen to 3 times the largest of those.
                      if (!supported_) {
                        seating_load_N_ = std::max(seating_load_N_, p);
                        supported_ = p > 0.0 && support_reaction_N(0) + support_reaction_N(1) > 0.5 * p;
                      }
                      note_first_crack();
                      if (supported_ && cracked_ && !armed_ && p >= 3.0 * seating_load_N_) armed_ = true;
                      if (p > peak_.load_N)
                        peak_ = {p, delta, midspan_deflection_m(), cmod_m(), sim_->time_s,
                                 support_reaction_N(0) + support_reaction_N(1), sim_->step};
                    }});
  if (spec_.cmod_control()) {
    sim.pipeline.add({"cmod_control", "loading rollers driven so that the CMOD opens at " + num(spec_.cmod_rate_m_s) +
                                          " m/s (the rate fed forward, the error fed back over " + num(feedback_time_s_) +
                                          " s, speed within +-" + num(spec_.speed_m_s) + " m/s)",
                      Hook::integrate, [this](std::int64_t) {
                        const double t = sim_->time_s + sim_->dt_s;
                        // The target rate fed forward plus the error closed over the time constant:
                        // the mouth settles to the target rate over tau / g (g = dCMOD/d(load point),
                        // 0.3 for a notched beam before its peak, larger as the crack grows),
                        // trailing its target by a constant offset.
                        const double error = cmod_target_m(t) - cmod_m();
                        const double v = cmod_target_rate_m_s(t) + error / feedback_time_s_;
                        set_roller_speed(std::clamp(v, -spec_.speed_m_s, spec_.speed_m_s));
                      }});
  } else if (spec_.drop_weight()) {
    sim.pipeline.add({"drop_weight", "the loading roller a free impactor of " + num(spec_.impactor_mass_kg) +
                                         " kg: its speed changes by (g - P / m) dt", Hook::integrate,
                      [this](std::int64_t) {
                        const double g_down = -sim_->gravity_m_s2[h_];
                        set_roller_speed(load_point_speed_m_s() + (g_down - load_N() / spec_.impactor_mass_kg) * sim_->dt_s);
                      }});
  } else if (spec_.hopkinson_bar()) {
    // 2D: the bar's area is its diameter times the beam's depth, as the SHPB's (docs/model.md section 6).
    const double d_b = spec_.hopkinson.bar_diameter_m;
    nose_.emplace(spec_.hopkinson, D == 2 ? d_b * beam_.breadth_m : 0.25 * M_PI * d_b * d_b);
    nose_->build(sim.dt_s);
    sim.pipeline.add({"hopkinson_bar",
                      "striker and incident bar (" + std::to_string(nose_->substeps()) + " bar step(s) per DEM step, " +
                          std::to_string(nose_->bar().nodes()) + " nodes); the loading roller moves with the bar's end",
                      Hook::after_forces, [this](std::int64_t) {
                        const double travel = nose_->advance(nose_->time_offset_s() + sim_->time_s + sim_->dt_s, load_N());
                        set_roller_speed(travel / sim_->dt_s);
                      }});
    rec.add({"hopkinson_gauge_strain", "", "incident bar's gauge, compression positive"},
            [this] { return nose_->gauge_strain(); });
    rec.add({"hopkinson_nose_velocity", "m/s", "the bar's end (the loading roller), towards the beam"},
            [this] { return nose_->end_velocity_m_s(); });
    rec.add({"hopkinson_bar_energy", "J", "kinetic + strain energy of striker and incident bar"},
            [this] { return nose_->bar_energy_J(); });
  } else if (spec_.ramp_time_s > 0.0) {
    sim.pipeline.add({"bending_ramp", "loading speed ramps in over " + num(spec_.ramp_time_s) + " s", Hook::integrate,
                      [this](std::int64_t) {
                        const double f = std::min(1.0, (sim_->time_s + sim_->dt_s) / spec_.ramp_time_s);
                        set_roller_speed(f * spec_.speed_m_s);
                      }});
  }
  sim.pipeline.add({"bending_curve", "load-deflection, CMOD and crack length at every sample; the state at the highest load",
                    Hook::sample,
                    [this](std::int64_t) {
                      measure_crack();
                      const double p = load_N(), delta = deflection_m();
                      curve_time_.push_back(sim_->time_s);
                      curve_deflection_.push_back(delta);
                      curve_midspan_.push_back(midspan_deflection_m());
                      curve_load_.push_back(p);
                      curve_cmod_.push_back(cmod_m());
                      curve_crack_.push_back(crack_length_m_);
                      curve_reactions_.push_back(support_reaction_N(0) + support_reaction_N(1));
                      const auto& P = sim_->particles;
                      curve_momentum_.push_back(sim_->sum_over_spheres([&](std::size_t i) { return P.mass[i] * P.velocity[i][h_]; }));
                      curve_net_impulse_.push_back(net_impulse_Ns_);
                      const auto attributes = [&] {
                        return std::vector<std::pair<std::string, double>>{
                            {"load_N", p}, {"deflection_m", delta}, {"cmod_m", cmod_m()}, {"crack_length_m", crack_length_m_}};
                      };
                      while (deflection_snapshots_.size() < spec_.snapshot_deflections_m.size() &&
                             delta >= spec_.snapshot_deflections_m[deflection_snapshots_.size()]) {
                        Snapshot snap = take_snapshot(*sim_);
                        snap.attributes = attributes();
                        deflection_snapshots_.emplace_back(
                            "deflection-" + num(spec_.snapshot_deflections_m[deflection_snapshots_.size()] * 1e3) + "mm",
                            std::move(snap));
                      }
                      if (p > peak_snapshot_load_N_) {
                        peak_snapshot_load_N_ = p;
                        peak_snapshot_ = take_snapshot(*sim_);
                        peak_snapshot_->attributes = attributes();
                      }
                    },
                    sim.sample_every});
  rec.add({"load", "N", "push of the loading roller(s) on the beam"}, [this] { return load_N(); });
  rec.add({"deflection", "m", "load-point travel less the beam's sinking into its supports"}, [this] { return deflection_m(); });
  rec.add({"midspan_deflection", "m", "mid-height at midspan less the mid-height over the supports"},
          [this] { return midspan_deflection_m(); });
  rec.add({"cmod", "m", "crack mouth opening between the two bottom-face gauge points"}, [this] { return cmod_m(); });
  rec.add({"crack_length", "m", "height above the mouth of the highest broken bond near the crack plane (a_0 at least)"},
          [this] { return crack_length_m_; });
  rec.add({"reaction_left", "N", "push of the left support on the beam"}, [this] { return support_reaction_N(0); });
  rec.add({"reaction_right", "N", "push of the right support on the beam"}, [this] { return support_reaction_N(1); });
  rec.add({"load_point_speed", "m/s", "speed of the loading roller(s), downwards"}, [this] { return load_point_speed_m_s(); });
  if (spec_.stop_deflection_m)
    stops.push_back({[this]() -> std::optional<std::string> {
                       if (deflection_m() >= *spec_.stop_deflection_m)
                         return "deflection reached " + num(*spec_.stop_deflection_m * 1e3) + " mm";
                       return std::nullopt;
                     },
                     [this] { return std::max(0.0, deflection_m() / *spec_.stop_deflection_m); }});
  if (spec_.stop_post_peak_fraction)
    stops.push_back({[this]() -> std::optional<std::string> {
                       // Once armed (after seating, the beam cracked), after the peak and past 1.2
                       // times its deflection, so that the oscillation of a fast test does not stop
                       // it; under CMOD control past 1.2 times its CMOD (the deflection may snap back).
                       const bool past = spec_.cmod_control() ? cmod_m() > 1.2 * peak_.cmod_m
                                                              : deflection_m() > 1.2 * peak_.deflection_m;
                       if (armed_ && past &&
                           load_N() < *spec_.stop_post_peak_fraction * peak_.load_N)
                         return "load fell below " + num(*spec_.stop_post_peak_fraction) + " of the peak";
                       return std::nullopt;
                     },
                     [] { return 0.0; }});
}

template <int D>
template <class Archive>
void BendingRig<D>::transfer_state(Archive& a) {
  typename Archive::Scope scope(a, "bending");
  a.field("peak", peak_);
  a.field("work_J", work_J_);
  a.field("previous_load_N", previous_load_N_);
  a.field("previous_deflection_m", previous_deflection_m_);
  a.field("crack_length_m", crack_length_m_);
  a.field("supported", supported_);
  a.field("armed", armed_);
  a.field("cracked", cracked_);
  a.field("broken_seen", broken_seen_);
  a.field("seating_load_N", seating_load_N_);
  a.field("curve_time", curve_time_);
  a.field("curve_deflection", curve_deflection_);
  a.field("curve_midspan", curve_midspan_);
  a.field("curve_load", curve_load_);
  a.field("curve_cmod", curve_cmod_);
  a.field("curve_crack", curve_crack_);
  a.field("curve_reactions", curve_reactions_);
  a.field("curve_momentum", curve_momentum_);
  a.field("curve_net_impulse", curve_net_impulse_);
  a.field("net_impulse_Ns", net_impulse_Ns_);
  a.field("previous_reactions_N", previous_reactions_N_);
  a.field("previous_dt_s", previous_dt_s_);
  transfer_snapshot(a, "peak_snapshot", peak_snapshot_);
  a.field("peak_snapshot_load_N", peak_snapshot_load_N_);
  transfer_snapshots(a, "deflection_snapshots", deflection_snapshots_);
  if (nose_) {
    if constexpr (Archive::reading) nose_->restore_state(a);
    else nose_->save_state(a);
  }
}

template <int D>
void BendingRig<D>::save_state(StateWriter& out) const {
  const_cast<BendingRig&>(*this).transfer_state(out);  // the writer only reads the fields
}

template <int D>
void BendingRig<D>::restore_state(StateReader& in) {
  transfer_state(in);
}

template class BendingRig<2>;
template class BendingRig<3>;

}  // namespace kolsky
