#include "scene_run.hpp"

#include <sstream>

#include "inertial_number.hpp"
#include "engine/watchdog.hpp"

namespace kolsky {

ParsedScene parse_scene(const std::string& path, const std::vector<std::string>& overrides) {
  ParsedScene s;
  s.reader = std::make_unique<SceneReader>(path, overrides);
  auto& reader = *s.reader;
  s.engine = read_engine_scene(reader);
  if (reader.has("platen") && reader.has("shpb"))
    reader.fail("shpb", "one loading: either [platen] or [shpb]", "both");
  s.platen = read_platen_scene(reader, s.engine.dimension);
  s.shpb = read_shpb_scene(reader, s.engine.dimension);
  reader.finish();
  auto& e = s.engine;
  const auto& p = s.platen;
  if (e.time_step_rule == "paper") {
    // The compression study's dt = 1e-8 s / rate (Nitka & Tejchman, section 2).
    if (!p) reader.fail("time_step.rule", "a [platen] loading (the paper's step is 1e-8 s / strain rate)", "\"paper\"");
    e.time_step.fixed_s = 1e-8 / p->strain_rate_per_s;
  }
  if (p && p->test == "brazilian") {
    // 3D (a cylinder across its axis) is not validated yet: a first try lost contact with the platens
    // before any bond broke, so it is refused rather than reported.
    if (e.dimension == 3)
      reader.fail("platen.test", "\"compression\" in 3D (the Brazilian test is validated in 2D, on a disc)", "\"brazilian\"");
    // The Brazilian formula needs a disc (in 3D a cylinder loaded across its axis, once validated).
    const auto& shape = e.particles.shape;
    const bool disc = e.particles.kind == "generate" && shape.kind == SpecimenShape::Kind::cylinder && shape.axis != p->axis;
    if (disc && shape.flat_half_angle_rad > 0.0 && shape.flat_axis != p->axis)
      reader.fail("particles.generate.flats_axis", "the platen axis (the flats are where the platens press)",
                  std::string(1, static_cast<char>('x' + shape.flat_axis)));
    if (!disc)
      reader.fail("platen.test", "a disc (particles.generate.shape = \"disc\") for a Brazilian test", "a " + shape.name());
  }
  if (e.mass_scale != 1.0) {
    if (!p) reader.fail("mass_scaling.factor", "a [platen] loading (the inertial number needs its strain rate)", "no platen");
    if (!p->mass_scaling_reference_stress_Pa)
      reader.fail("mass_scaling.reference_stress",
                  "the stress at which to judge the inertial number before the run (e.g. the expected f_c)", "none");
  }
  if (!e.stop_time_s && !e.stop_steps && !(p && (p->stop_strain || p->stop_post_peak_fraction)) &&
      !(s.shpb && s.shpb->stop_strain))
    reader.fail("stop", "at least one stop condition (stop.time, stop.steps, stop.strain, stop.post_peak_fraction)",
                "none");
  if (p && p->stop_post_peak_fraction && !p->stop_strain && !e.stop_time_s && !e.stop_steps)
    reader.fail("stop", "stop.strain, stop.time or stop.steps as well (a specimen may never soften)",
                "stop.post_peak_fraction alone");
  return s;
}

template <int D>
SceneRun<D>::SceneRun(const ParsedScene& scene) {
  const auto& e = scene.engine;
  time_step_rule_ = e.time_step_rule;
  if (scene.shpb) scene_striker_velocity_ = scene.shpb->striker_velocity_m_s;
  if (scene.platen) platen_limit_ = scene.platen->inertial_number_limit;
  specimen = build_specimen<D>(e, sim);
  apply_engine_scene<D>(e, sim);
  if (scene.platen) {
    platen.emplace(*scene.platen, specimen);
    platen->add_walls(sim);
    const auto& ps = *scene.platen;
    if (e.mass_scale != 1.0) {
      // Refuse a mass-scaled run that would not be quasi-static, before it starts.
      double d = 0.0, rho = 0.0;
      grain_size_and_density(sim.particles, d, rho);
      prior_inertial_number_ = inertial_number(ps.strain_rate_per_s, d, rho * e.mass_scale, *ps.mass_scaling_reference_stress_Pa);
      if (prior_inertial_number_ > ps.inertial_number_limit && !ps.allow_above_inertial_limit) {
        std::ostringstream m;
        m << "an inertial number I = rate d sqrt(rho f / p) <= " << ps.inertial_number_limit << " (with d = " << d * 1e3
          << " mm, rho = " << rho << " kg/m^3, p = reference_stress), or mass_scaling.allow_above_limit = true";
        scene.reader->fail("mass_scaling.factor", m.str(), "I = " + num(prior_inertial_number_) + " at factor " + num(e.mass_scale));
      }
    }
  }
  if (scene.shpb) {
    shpb.emplace(*scene.shpb, specimen);
    shpb->add_walls(sim);
  }
  try {
    sim.initialise();
  } catch (const std::invalid_argument& err) {
    const bool step = std::string(err.what()).rfind("fixed time step", 0) == 0;
    if (step && e.time_step_rule == "paper")
      scene.reader->fail("time_step.rule",
                         "the paper's step 1e-8 s / rate below the stability limit (at this rate it is not: use the "
                         "stable rule, or mass scaling to raise the limit)",
                         err.what());
    if (step) scene.reader->fail("time_step.fixed", "a step below the stability limit", err.what());
    throw InputError(scene.engine.path + ": " + err.what());  // e.g. a rigid clump that cannot be one
  }
  // Sampling interval: the scene's, or about output.samples rows over a run of known length.
  std::optional<double> expected;
  if (e.stop_steps) expected = static_cast<double>(*e.stop_steps);
  if (e.stop_time_s) expected = std::min(expected.value_or(1e300), *e.stop_time_s / sim.dt_s);
  if (platen && platen->expected_steps(sim.dt_s))
    expected = std::min(expected.value_or(1e300), *platen->expected_steps(sim.dt_s));
  sim.sample_every = e.sample_every ? *e.sample_every
                                    : std::max<std::int64_t>(1, static_cast<std::int64_t>((expected ? *expected : 2e5) / e.samples));
  sim.pipeline.find("energy_ledger")->every = sim.sample_every;

  install_watchdog(sim);
  add_engine_columns(sim, recorder);
  if (platen) platen->attach(sim, recorder, runner);
  if (shpb) shpb->attach(sim, recorder, runner);
  runner.install_recorder();
  if (e.stop_time_s)
    runner.stops.push_back({[this, t = *e.stop_time_s]() -> std::optional<std::string> {
                              if (sim.time_s >= t) return "time reached";
                              return std::nullopt;
                            },
                            [this, t = *e.stop_time_s] { return sim.time_s / t; }});
  if (e.stop_steps)
    runner.stops.push_back({[this, s = *e.stop_steps]() -> std::optional<std::string> {
                              if (sim.step >= s) return "step count reached";
                              return std::nullopt;
                            },
                            [this, s = *e.stop_steps] { return static_cast<double>(sim.step) / s; }});
}

template <int D>
std::string SceneRun<D>::header() const {
  std::ostringstream head;
  head << specimen.text(sim.interfaces) << "\n";
  head << "time step " << sim.dt_s << " s ("
       << (time_step_rule_ == "paper" ? "the paper's rule 1e-8 s / rate"
           : sim.time_step.fixed_s  ? "fixed"
                                    : "safety factor " + num(sim.time_step.safety_factor))
       << ", stability limit " << sim.critical_dt() << " s), damping alpha_d = " << sim.damping_alpha << "\n";
  if (sim.mass_scale != 1.0)
    head << "mass scaling: every mass x " << sim.mass_scale << "; inertial number before the run I = "
         << prior_inertial_number_ << " (at the reference stress; the limit is "
         << (platen ? num(platen_limit_) : std::string("-")) << ")\n";
  if (shpb) {
    const auto& b = *shpb;
    head << "shpb: striker " << b.striker().length_m() << " m at " << scene_striker_velocity_ << " m/s, incident "
         << b.incident().length_m() << " m and transmitted " << b.transmitted().length_m() << " m bars (c_0 "
         << b.incident().wave_speed() << " m/s, bar area " << b.bar_area_m2() << " m^2, specimen area "
         << b.specimen_area_m2() << " m^2, L_s " << b.specimen_length_m() * 1e3 << " mm), " << b.bar_steps_per_dem_step()
         << " bar step(s) per DEM step; the pulse reached the specimen after " << b.time_offset_s()
         << " s of bar time (the bars ran alone until then)\n";
  }
  if (platen)
    head << "platen: strain rate " << platen->platen_speed_m_s() / platen->height_m() << " 1/s, H0 = "
         << platen->height_m() * 1e3 << " mm, speed " << platen->platen_speed_m_s()
         << " m/s, loaded area " << platen->area_m2() << " m^2\n";
  return head.str();
}

template class SceneRun<2>;
template class SceneRun<3>;

}  // namespace kolsky
