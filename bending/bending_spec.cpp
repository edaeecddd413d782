#include "bending_spec.hpp"

#include <algorithm>

#include "engine/number_text.hpp"

namespace kolsky {

BendingSpec read_bending_scene(SceneReader& r) {
  BendingSpec s;
  const Range positive{0.0, 1e3, true};
  s.layout = r.text_value("bending.layout", {"three_point", "four_point"}, std::string("three_point"));
  s.span_m = r.quantity("bending.span", Unit::length, positive);
  if (s.four_point()) {
    s.load_span_m = r.quantity("bending.load_span", Unit::length, positive);
    if (s.load_span_m >= s.span_m)
      r.fail("bending.load_span", "a loading span shorter than the support span (" + num(s.span_m * 1e3) + " mm)",
             num(s.load_span_m * 1e3) + " mm");
  } else if (r.has("bending.load_span")) {
    r.fail("bending.load_span", "no loading span for layout = \"three_point\" (one roller at midspan)", "one");
  }
  s.roller_radius_m = r.quantity("bending.roller_radius", Unit::length, positive);
  if (r.has("bending.roller_E_c")) s.roller_E_c_Pa = r.quantity("bending.roller_E_c", Unit::pressure, {0.0, 1e13, true});
  s.roller_mu_deg = r.quantity("bending.roller_mu_c", Unit::angle_deg, {0.0, 89.9}, 0.0);
  s.roller_nu_c = r.quantity("bending.roller_nu_c", Unit::none, {0.0, 10.0}, 0.2);
  s.pinned_support = r.boolean("bending.pinned_support", true);
  s.control = r.text_value("bending.control", {"velocity", "cmod", "drop_weight", "hopkinson_bar"}, std::string("velocity"));
  s.speed_m_s = r.quantity("bending.speed", Unit::velocity, {0.0, 1e3, true});
  s.ramp_time_s = r.quantity("bending.ramp_time", Unit::time, {0.0, 1e6}, 0.0);
  if (s.drop_weight()) {
    s.impactor_mass_kg = r.quantity("bending.impactor_mass", Unit::mass, {0.0, 1e6, true});
    if (s.four_point()) r.fail("bending.control", "a drop weight on a three-point beam (one impactor)", "four_point");
    if (s.ramp_time_s > 0.0) r.fail("bending.ramp_time", "no ramp for a drop weight (it meets the beam at its speed)", num(s.ramp_time_s) + " s");
  } else if (r.has("bending.impactor_mass")) {
    r.fail("bending.impactor_mass", "bending.control = \"drop_weight\" for an impactor", "control = \"" + s.control + "\"");
  }
  const char* bar_keys[] = {"bending.bar_diameter", "bending.bar_length", "bending.striker_length",
                            "bending.gauge_distance", "bending.bar_E", "bending.bar_density", "bending.sample_rate"};
  if (s.hopkinson_bar()) {
    auto& h = s.hopkinson;
    if (s.four_point()) r.fail("bending.control", "a Hopkinson-bar bend on a three-point beam (one nose)", "four_point");
    if (s.ramp_time_s > 0.0)
      r.fail("bending.ramp_time", "no ramp for a Hopkinson bar (the pulse's rise is the striker's)", num(s.ramp_time_s) + " s");
    h.bar.E_Pa = r.quantity("bending.bar_E", Unit::pressure, {0.0, 1e13, true}, 210e9);
    h.bar.density_kg_m3 = r.quantity("bending.bar_density", Unit::density, {0.0, 1e6, true}, 7850.0);
    h.bar_diameter_m = r.quantity("bending.bar_diameter", Unit::length, positive, 0.02);
    h.bar_length_m = r.quantity("bending.bar_length", Unit::length, positive, 1.5);
    h.striker_length_m = r.quantity("bending.striker_length", Unit::length, positive, 0.2);
    h.striker_speed_m_s = s.speed_m_s;
    if (r.has("bending.gauge_distance")) h.gauge_m = r.quantity("bending.gauge_distance", Unit::length, positive);
    const double gauge = h.gauge_m.value_or(0.5 * h.bar_length_m);
    if (gauge >= h.bar_length_m)
      r.fail("bending.gauge_distance", "a gauge on the bar (less than its length, " + num(h.bar_length_m * 1e3) + " mm, from the nose)",
             num(gauge * 1e3) + " mm");
    if (gauge < h.striker_length_m)
      r.fail("bending.gauge_distance",
             "a gauge at least the striker's length (" + num(h.striker_length_m * 1e3) +
                 " mm) from the nose, so that the incident and reflected pulses do not overlap there",
             num(gauge * 1e3) + " mm");
    h.sample_rate_hz = r.quantity("bending.sample_rate", Unit::rate, {0.0, 1e12, true}, 10e6);
  } else {
    for (const char* k : bar_keys)
      if (r.has(k)) r.fail(k, "bending.control = \"hopkinson_bar\" for a bar", "control = \"" + s.control + "\"");
  }
  if (s.cmod_control()) {
    s.cmod_rate_m_s = r.quantity("bending.cmod_rate", Unit::velocity, {0.0, 1e3, true});
    s.cmod_response_time_s = r.quantity("bending.cmod_response_time", Unit::time, {0.0, 1e6}, 0.0);
  } else {
    for (const char* k : {"bending.cmod_rate", "bending.cmod_response_time"})
      if (r.has(k)) r.fail(k, "bending.control = \"cmod\" for a crack-mouth-opening rate", "control = \"velocity\"");
  }
  if (r.has("bending.tensile_strength"))
    s.tensile_strength_Pa = r.quantity("bending.tensile_strength", Unit::pressure, {0.0, 1e12, true});
  s.poisson_ratio = r.quantity("bending.poisson_ratio", Unit::none, {-1.0, 0.5}, 0.2);
  if (r.has("bending.snapshot_deflections")) {
    s.snapshot_deflections_m =
        r.vector("bending.snapshot_deflections", Unit::length, SceneReader::kAnyLength, {0.0, 1.0, true});
    if (!std::is_sorted(s.snapshot_deflections_m.begin(), s.snapshot_deflections_m.end()))
      r.fail("bending.snapshot_deflections", "deflections in ascending order", "an unsorted list");
  }
  if (r.has("stop.deflection")) s.stop_deflection_m = r.quantity("stop.deflection", Unit::length, {0.0, 1.0, true});
  if (r.has("stop.post_peak_fraction"))
    s.stop_post_peak_fraction = r.quantity("stop.post_peak_fraction", Unit::none, {0.0, 1.0, true});
  return s;
}

}  // namespace kolsky
