#include "scene.hpp"

#include <cmath>

namespace kolsky {

namespace {
constexpr double kBig = 1e300;
const Range positive{0.0, kBig, true};
const Range non_negative{0.0, kBig, false};
}  // namespace

EngineScene read_engine_scene(SceneReader& r) {
  EngineScene s;
  s.path = r.path();
  s.text = r.text();
  s.dimension = static_cast<int>(r.integer("dimension", 2, 3));
  s.seed = static_cast<std::uint64_t>(r.integer("seed", 0, INT64_MAX, 1));
  const std::size_t D = static_cast<std::size_t>(s.dimension);

  // Phases (materials) and the interface table (MODEL.md sections 2 and 4).
  for (const auto& name : r.subtables("materials")) {
    const double rho = r.quantity("materials." + name + ".density", Unit::density, {1.0, 1e5});
    s.interfaces.add_phase({name, rho});
  }
  for (const auto& name : r.subtables("interfaces")) {
    const std::string k = "interfaces." + name + ".";
    InterfaceParams p;
    p.name = name;
    p.E_c_Pa = r.quantity(k + "E_c", Unit::pressure, {0.0, 1e13, true});
    p.nu_c = r.quantity(k + "nu_c", Unit::none, {0.0, 10.0});
    const double mu = r.quantity(k + "mu_c", Unit::angle_deg, {0.0, 89.9});
    p.tan_mu = std::tan(mu * M_PI / 180.0);
    p.C_Pa = r.quantity(k + "C", Unit::pressure, {0.0, 1e12});
    p.T_Pa = r.quantity(k + "T", Unit::pressure, {0.0, 1e12});
    const auto idx = s.interfaces.add_interface(p);
    const auto phases = r.string_list(k + "phases", 2);
    for (int side = 0; side < 2; ++side)
      if (s.interfaces.phase_index(phases[side]) < 0)
        r.fail(k + "phases", "names of phases defined under [materials]", "\"" + phases[side] + "\"");
    s.interfaces.set_rule(static_cast<std::uint8_t>(s.interfaces.phase_index(phases[0])),
                          static_cast<std::uint8_t>(s.interfaces.phase_index(phases[1])), idx);
  }

  // Particles.
  auto& ps = s.particles;
  ps.kind = r.text_value("particles.source", {"generate", "csv"});
  if (ps.kind == "generate") {
    const std::string g = "particles.generate.";
    ps.box_m = r.vector(g + "size", Unit::length, D, positive);
    ps.r_min_m = r.quantity(g + "r_min", Unit::length, positive);
    ps.r_max_m = r.quantity(g + "r_max", Unit::length, positive);
    if (ps.r_min_m > ps.r_max_m)
      r.fail(g + "r_max", "r_max >= r_min (" + std::to_string(ps.r_min_m) + " m)", std::to_string(ps.r_max_m) + " m");
    for (std::size_t k = 0; k < D; ++k)
      if (ps.box_m[k] < 4.0 * ps.r_max_m)
        r.fail(g + "size", "a box at least 4 r_max wide in every direction", "a side of " + std::to_string(ps.box_m[k]) + " m");
    ps.packing_fraction = r.quantity(g + "packing_fraction", Unit::none, {0.1, D == 2 ? 0.86 : 0.64}, 0.0);
    ps.phase = r.text_value(g + "phase", {});
    if (s.interfaces.phase_index(ps.phase) < 0) r.fail(g + "phase", "a phase defined under [materials]", "\"" + ps.phase + "\"");
  } else {
    ps.csv_path = r.path_value("particles.csv.file");
  }
  if (r.has("particles.coordination")) {
    ps.coordination = r.quantity("particles.coordination", Unit::none, {0.0, 20.0});
  } else {
    ps.bond_range = r.quantity("particles.bond_range", Unit::none, {0.0, 2.0}, 1.0);
  }
  if (D == 2 && r.has("particles.depth")) ps.depth_m = r.quantity("particles.depth", Unit::length, positive);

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
  if (r.has("time_step.fixed")) {
    s.time_step.fixed_s = r.quantity("time_step.fixed", Unit::time, positive);
    if (r.has("time_step.safety_factor"))
      r.fail("time_step.safety_factor", "either time_step.fixed or time_step.safety_factor", "both");
  } else {
    s.time_step.safety_factor = r.quantity("time_step.safety_factor", Unit::none, {0.0, 1.0, true}, 0.5);
  }
  s.time_step.enforce_limit = r.boolean("time_step.enforce_limit", true);
  s.skin_m = r.quantity("neighbours.skin", Unit::length, positive, 0.0);

  if (r.has("stop.time")) s.stop_time_s = r.quantity("stop.time", Unit::time, positive);
  if (r.has("stop.steps")) s.stop_steps = r.integer("stop.steps", 1, INT64_MAX / 2);
  if (r.has("output.sample_every")) s.sample_every = r.integer("output.sample_every", 1, INT64_MAX / 2);
  s.samples = r.integer("output.samples", 10, 10000000, 2000);
  s.output_directory = r.text_value("output.directory", {}, "");
  return s;
}

}  // namespace kolsky
