#include "scene_run.hpp"

#include <sstream>

#include "engine/watchdog.hpp"
#include "engine_series.hpp"
#include "loading_registry.hpp"

namespace kolsky {

namespace {

std::string section_list() {
  std::string list;
  for (const auto& l : loading_registry().all()) list += (list.empty() ? "[" : ", [") + l.section + "]";
  return list.empty() ? "none registered" : list;
}

}  // namespace

ParsedScene parse_scene(const std::string& path, const std::vector<std::string>& overrides) {
  ParsedScene s;
  s.reader = std::make_unique<SceneReader>(path, overrides);
  auto& reader = *s.reader;
  s.engine = read_engine_scene(reader);
  const LoadingRegistration* chosen = nullptr;
  for (const auto& l : loading_registry().all()) {
    if (!reader.has(l.section)) continue;
    if (chosen)
      reader.fail(l.section, "one loading section (one of " + section_list() + ")",
                  "[" + chosen->section + "] and [" + l.section + "]");
    chosen = &l;
  }
  if (chosen) {
    s.loading_name = chosen->section;
    s.loading = chosen->read(reader, s.engine);
  }
  reader.finish();
  if (s.loading) s.loading->check(reader, s.engine);
  auto& e = s.engine;
  const LoadingScene* l = s.loading.get();
  if (e.time_step_rule == "paper") {
    // The compression study's dt = 1e-8 s / rate (Nitka & Tejchman, section 2).
    const auto rate = l ? l->prescribed_strain_rate_per_s() : std::nullopt;
    if (!rate)
      reader.fail("time_step.rule", "a loading with a prescribed strain rate, such as [platen] (the paper's step is 1e-8 s / rate)",
                  "\"paper\"" + (l ? " with [" + s.loading_name + "]" : std::string()));
    e.time_step.fixed_s = 1e-8 / *rate;
  }
  if (e.mass_scale != 1.0 && !(l && l->checks_mass_scaling()))
    reader.fail("mass_scaling.factor", "a loading that judges the inertial number, such as [platen] (it needs a prescribed rate)",
                l ? "[" + s.loading_name + "]" : std::string("no loading"));
  if (!e.stop_time_s && !e.stop_steps && !(l && l->has_stop_condition()))
    reader.fail("stop", "at least one stop condition (stop.time, stop.steps, or the loading's: stop.strain, stop.post_peak_fraction)",
                "none");
  return s;
}

template <int D>
SceneRun<D>::SceneRun(const ParsedScene& scene, RankExchange* ranks) {
  const auto& e = scene.engine;
  time_step_rule_ = e.time_step_rule;
  specimen = build_specimen<D>(e, sim);
  apply_engine_scene<D>(e, sim);
  if (scene.loading) {
    const LoadingContext context{e, *scene.reader, specimen};
    if constexpr (D == 2) loading = scene.loading->build_2d(context);
    else loading = scene.loading->build_3d(context);
    loading->add_to(sim);
  }
  sim.exchange = ranks;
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
  if (loading)
    if (const auto steps = loading->expected_steps(sim.dt_s)) expected = std::min(expected.value_or(1e300), *steps);
  sim.sample_every = e.sample_every ? *e.sample_every
                                    : std::max<std::int64_t>(1, static_cast<std::int64_t>((expected ? *expected : 2e5) / e.samples));
  sim.pipeline.find("energy_ledger")->every = sim.sample_every;
  install_watchdog(sim);
  add_engine_columns(sim, recorder);
  if (loading) loading->attach(sim, recorder, runner.stops);
  if (!specimen.bars.empty()) {
    reinforcement = std::make_unique<ReinforcementRecord<D>>(sim, specimen.bars);
    reinforcement->attach(sim, recorder);
  }
  if (ranks) share_for_samples(ranks->size());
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

// Split over ranks, what the samples read of the spheres is shared before the stages that read it:
// the whole state for a loading that reads it, else only the spheres of the loading's gauges, from
// their owners. (The bars' record sums its pairs' forces in force blocks, each rank its own rows.)
template <int D>
void SceneRun<D>::share_for_samples(std::size_t ranks) {
  auto reads = loading ? loading->sample_reads() : typename Loading<D>::SampleReads{false, {}};
  const std::string split = "the run is split over " + std::to_string(ranks) + " ranks and ";
  if (reads.whole_state)
    sim.pipeline.add_ahead({"share_state", split + "the samples read the spheres: every rank's state to every rank", Hook::sample,
                            [this](std::int64_t) { sim.share_state(); }, sim.sample_every});
  else if (!reads.spheres.empty())
    sim.pipeline.add_ahead({"share_gauge_spheres",
                            split + "the samples read " + std::to_string(reads.spheres.size()) +
                                " gauge spheres: each from the rank that owns it to every rank",
                            Hook::sample, [this, spheres = std::move(reads.spheres)](std::int64_t) { sim.share_spheres(spheres); },
                            sim.sample_every});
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
    head << "mass scaling: every mass x " << sim.mass_scale << (loading ? loading->mass_scaling_note() : std::string()) << "\n";
  if (loading) head << loading->header();
  return head.str();
}

template <int D>
void SceneRun<D>::save_state(StateWriter& out) const {
  sim.save_state(out);
  {
    StateWriter::Scope scope(out, "loading");
    if (loading) loading->save_state(out);
  }
  if (reinforcement) reinforcement->save_state(out);
  recorder.save_state(out);
}

template <int D>
void SceneRun<D>::restore_state(StateReader& in) {
  sim.restore_state(in);
  {
    StateReader::Scope scope(in, "loading");
    if (loading) loading->restore_state(in);
  }
  if (reinforcement) reinforcement->restore_state(in);
  recorder.restore_state(in);
  if (!in.at_end()) throw StateMismatch("the checkpoint holds more state than this run has");
}

template class SceneRun<2>;
template class SceneRun<3>;

}  // namespace kolsky
