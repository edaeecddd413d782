#include "engine_scene.hpp"

#include <cmath>

namespace kolsky {

namespace {
constexpr double kBig = 1e300;
const Range positive{0.0, kBig, true};
}  // namespace

EngineScene read_engine_scene(SceneReader& r) {
  EngineScene s;
  static_cast<SpecimenScene&>(s) = read_specimen_scene(r);
  s.path = r.path();
  s.text = r.text();
  const std::size_t D = static_cast<std::size_t>(s.dimension);

  // Walls.
  if (r.has("walls"))
    for (const auto& name : r.subtables("walls")) {
      const std::string k = "walls." + name + ".";
      WallSpec w;
      w.name = name;
      w.point = r.vector(k + "point", Unit::length, D, {-kBig, kBig});
      w.normal = r.vector(k + "normal", Unit::none, D, {-kBig, kBig});
      double len = 0.0;
      for (double c : w.normal) len += c * c;
      if (len == 0.0) r.fail(k + "normal", "a non-zero vector", "the zero vector");
      w.velocity = r.vector(k + "velocity", Unit::velocity, D, {-1e4, 1e4}, std::vector<double>(D, 0.0));
      w.E_c_Pa = r.quantity(k + "E_c", Unit::pressure, {0.0, 1e13, true});
      w.mu_deg = r.quantity(k + "mu_c", Unit::angle_deg, {0.0, 89.9}, 0.0);
      w.nu_c = r.quantity(k + "nu_c", Unit::none, {0.0, 10.0}, w.mu_deg > 0.0 ? 0.2 : 0.0);
      s.walls.push_back(w);
    }
  s.gravity = r.vector("gravity", Unit::acceleration, D, {-1e6, 1e6}, std::vector<double>(D, 0.0));

  s.damping_alpha = r.quantity("damping.alpha", Unit::none, {0.0, 0.99}, 0.0);
  // The compression study's rule dt = 1e-8 s / rate (time_step.rule = "paper") is completed by the
  // loading section, which knows the rate; the default is the stable step with a safety factor.
  // A step chosen with --set replaces the file's choice (rule, fixed or safety factor), so that a
  // study or a sweep can try the paper's rule on a scene that sets a safety factor.
  const char* step_choices[] = {"time_step.rule", "time_step.fixed", "time_step.safety_factor"};
  for (const char* given : step_choices)
    if (r.overridden(given))
      for (const char* other : step_choices)
        if (!r.overridden(other)) r.drop(other);
  s.time_step_rule = r.text_value("time_step.rule", {"stable", "paper"}, std::string("stable"));
  if (s.time_step_rule == "paper") {
    for (const char* k : {"time_step.fixed", "time_step.safety_factor"})
      if (r.has(k)) r.fail(k, "either time_step.rule = \"paper\" or a fixed step or safety factor", "both");
  } else if (r.has("time_step.fixed")) {
    s.time_step.fixed_s = r.quantity("time_step.fixed", Unit::time, positive);
    if (r.has("time_step.safety_factor"))
      r.fail("time_step.safety_factor", "either time_step.fixed or time_step.safety_factor", "both");
  } else {
    s.time_step.safety_factor = r.quantity("time_step.safety_factor", Unit::none, {0.0, 1.0, true}, 0.5);
  }
  s.time_step.enforce_limit = r.boolean("time_step.enforce_limit", true);
  // "auto" (the default, 0 here): the engine's skin, chosen at every rebuild in 3D (skin_rule.hpp).
  s.skin_m = r.quantity_or_word("neighbours.skin", "auto", Unit::length, positive).value_or(0.0);
  s.mass_scale = r.quantity("mass_scaling.factor", Unit::none, {1.0, 1e12}, 1.0);

  if (r.has("stop.time")) s.stop_time_s = r.quantity("stop.time", Unit::time, positive);
  if (r.has("stop.steps")) s.stop_steps = r.integer("stop.steps", 1, INT64_MAX / 2);
  if (r.has("output.sample_every")) s.sample_every = r.integer("output.sample_every", 1, INT64_MAX / 2);
  s.samples = r.integer("output.samples", 10, 10000000, 2000);
  s.output_directory = r.text_value("output.directory", {}, "");
  if (r.has("checkpoint.every_steps")) s.checkpoint.every_steps = r.integer("checkpoint.every_steps", 1, INT64_MAX / 2);
  s.checkpoint.interval_wall_s = r.quantity("checkpoint.interval", Unit::time, {0.0, 1e9}, 1800.0);
  s.checkpoint.on_signal = r.boolean("checkpoint.on_signal", true);
  return s;
}

template <int D>
void apply_engine_scene(const EngineScene& scene, Simulation<D>& sim) {
  for (const auto& ws : scene.walls) {
    Wall<D> w;
    w.name = ws.name;
    for (int k = 0; k < D; ++k) {
      w.point[k] = ws.point[k];
      w.normal[k] = ws.normal[k];
      w.velocity_m_s[k] = ws.velocity[k];
    }
    w.normal.normalize();
    w.E_c_Pa = ws.E_c_Pa;
    w.nu_c = ws.nu_c;
    w.tan_mu = std::tan(ws.mu_deg * M_PI / 180.0);
    sim.walls.push_back(w);
  }
  for (int k = 0; k < D; ++k) sim.gravity_m_s2[k] = scene.gravity[k];
  sim.damping_alpha = scene.damping_alpha;
  sim.time_step = scene.time_step;
  sim.mass_scale = scene.mass_scale;
  sim.skin_m = scene.skin_m;
}

template void apply_engine_scene<2>(const EngineScene&, Simulation<2>&);
template void apply_engine_scene<3>(const EngineScene&, Simulation<3>&);

}  // namespace kolsky
