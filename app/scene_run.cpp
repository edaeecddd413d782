#include "scene_run.hpp"

#include <sstream>

#include "watchdog.hpp"

namespace kolsky {

ParsedScene parse_scene(const std::string& path) {
  ParsedScene s;
  s.reader = std::make_unique<SceneReader>(path);
  auto& reader = *s.reader;
  s.engine = read_engine_scene(reader);
  s.platen = read_platen_scene(reader, s.engine.dimension);
  reader.finish();
  const auto& e = s.engine;
  const auto& p = s.platen;
  if (!e.stop_time_s && !e.stop_steps && !(p && (p->stop_strain || p->stop_post_peak_fraction)))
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
  specimen = build_specimen<D>(e, sim);
  if (scene.platen) {
    platen.emplace(*scene.platen, specimen);
    platen->add_walls(sim);
  }
  try {
    sim.initialise();
  } catch (const std::invalid_argument& err) {
    if (scene.engine.time_step.fixed_s && std::string(err.what()).rfind("fixed time step", 0) == 0)
      scene.reader->fail("time_step.fixed", "a step below the stability limit", err.what());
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
       << (sim.time_step.fixed_s ? "fixed" : "safety factor " + num(sim.time_step.safety_factor))
       << ", stability limit " << sim.critical_dt() << " s), damping alpha_d = " << sim.damping_alpha << "\n";
  if (platen)
    head << "platen: strain rate " << platen->platen_speed_m_s() / platen->height_m() << " 1/s, H0 = "
         << platen->height_m() * 1e3 << " mm, speed " << platen->platen_speed_m_s()
         << " m/s, loaded area " << platen->area_m2() << " m^2\n";
  return head.str();
}

template class SceneRun<2>;
template class SceneRun<3>;

}  // namespace kolsky
