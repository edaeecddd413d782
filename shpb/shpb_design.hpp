#pragma once
// SHPB design helper (issue 4): from the specimen, the bars and a target strain rate, the striker
// velocity and length that 1D wave theory suggests (Gray 2000; Chen & Song 2011, chapter 2), and
// whether a pulse shaper is needed. The estimates:
//   strain rate (3-wave, equilibrium, eps_r = eps_t - eps_i):  rate = 2 c_0 / L_s (eps_i - eps_t),
//   eps_i = v_0 / (2 c_0) for equal striker and bar, eps_t = sigma A_s / (E_b A_b),
// so the rate at the peak stress sigma_f is held by v_0 = rate L_s + 2 c_0 eps_t(sigma_f); the pulse
// must last until failure after equilibrium: T = t_eq + eps_f / rate, t_eq = 4 L_s / c_s (four
// transits), and L_st = c_st T / 2; the gauges must be far enough from the faces that incident and
// reflected pulses do not overlap (d >= c_0 T / 2). A specimen that would fail within t_eq of a step
// pulse needs a pulse shaper that ramps the load over at least t_eq.
#include <string>
#include <vector>

namespace kolsky {

struct ShpbDesignInput {
  double target_rate_per_s = 0.0;
  double specimen_length_m = 0.0, specimen_area_m2 = 0.0;
  double specimen_wave_speed_m_s = 0.0;  // c_s, for the equilibrium time
  double strength_Pa = 0.0;              // expected dynamic strength sigma_f
  double failure_strain = 0.0;           // expected strain at the peak
  double bar_E_Pa = 0.0, bar_wave_speed_m_s = 0.0, bar_area_m2 = 0.0;
  double striker_wave_speed_m_s = 0.0;
  double incident_length_m = 0.0;        // to check the pulse fits
};

struct ShpbDesign {
  double striker_velocity_m_s = 0.0, striker_length_m = 0.0;
  double incident_strain = 0.0, transmitted_strain_at_peak = 0.0;
  double equilibrium_time_s = 0.0, pulse_duration_s = 0.0;
  double min_gauge_distance_m = 0.0;
  bool needs_pulse_shaper = false;
  std::vector<std::string> notes;  // what does not fit, in words
};

ShpbDesign design_shpb(const ShpbDesignInput& in);

}  // namespace kolsky
