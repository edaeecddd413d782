#include "shpb_design.hpp"

#include <sstream>
#include <stdexcept>

namespace kolsky {

ShpbDesign design_shpb(const ShpbDesignInput& in) {
  if (!(in.target_rate_per_s > 0.0 && in.specimen_length_m > 0.0 && in.specimen_area_m2 > 0.0 &&
        in.specimen_wave_speed_m_s > 0.0 && in.bar_E_Pa > 0.0 && in.bar_wave_speed_m_s > 0.0 && in.bar_area_m2 > 0.0 &&
        in.striker_wave_speed_m_s > 0.0))
    throw std::invalid_argument("SHPB design: every input must be positive");
  ShpbDesign d;
  const double c0 = in.bar_wave_speed_m_s, L = in.specimen_length_m;
  d.transmitted_strain_at_peak = in.strength_Pa * in.specimen_area_m2 / (in.bar_E_Pa * in.bar_area_m2);
  d.striker_velocity_m_s = in.target_rate_per_s * L + 2.0 * c0 * d.transmitted_strain_at_peak;
  d.incident_strain = d.striker_velocity_m_s / (2.0 * c0);
  d.equilibrium_time_s = 4.0 * L / in.specimen_wave_speed_m_s;
  const double to_failure = in.failure_strain / in.target_rate_per_s;
  d.pulse_duration_s = d.equilibrium_time_s + to_failure;
  d.striker_length_m = 0.5 * in.striker_wave_speed_m_s * d.pulse_duration_s;
  d.min_gauge_distance_m = 0.5 * c0 * d.pulse_duration_s;
  d.needs_pulse_shaper = to_failure < d.equilibrium_time_s;
  std::ostringstream o;
  if (d.needs_pulse_shaper) {
    o << "the specimen would fail " << to_failure * 1e6 << " us after loading starts, before equilibrium ("
      << d.equilibrium_time_s * 1e6 << " us, four transits): use a pulse shaper that ramps the load over at least that"
      << " time, or a shorter specimen";
    d.notes.push_back(o.str());
    o.str("");
  }
  if (in.incident_length_m > 0.0 && 2.0 * d.min_gauge_distance_m > in.incident_length_m) {
    o << "the incident bar (" << in.incident_length_m << " m) is too short to keep the incident and reflected pulses "
      << "apart at a gauge: it needs at least " << 2.0 * d.min_gauge_distance_m << " m";
    d.notes.push_back(o.str());
    o.str("");
  }
  if (d.incident_strain * in.bar_E_Pa > 0.5e9) {
    o << "the incident stress " << d.incident_strain * in.bar_E_Pa / 1e6 << " MPa is beyond what a steel bar keeps elastic"
      << " with margin (about 500 MPa)";
    d.notes.push_back(o.str());
  }
  return d;
}

}  // namespace kolsky
