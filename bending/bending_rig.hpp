#pragma once
// The bending rig (docs/bending.md): two support rollers under the beam's bottom face at midspan
// +-S/2, one loading roller on its top face at midspan (three-point) or two at +-L/2 (four-point),
// all of one radius, never spinning. The loading rollers move down the height axis (y in 2D, z in 3D)
// at the scene's speed, or at the speed that opens the crack mouth at the scene's rate. Measured:
//   load P            the loading rollers' push on the beam (the sum of both in four-point)
//   deflection        the load point's travel less the beam's sinking into its supports (the mean
//                     displacement of the spheres at mid-height above each support, where a yoke's
//                     pins sit)
//   midspan deflection the beam's mid-height at midspan less the same (no indentation under the
//                     rollers: the beam's own bending, for its E)
//   CMOD              the opening between two bottom-face gauge points either side of the notch mouth
//   crack length      the height above the mouth of the highest broken bond near the notch plane
//   support reactions each support's push, whose sum equals P when the beam is in equilibrium.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bending_spec.hpp"
#include "engine/simulation.hpp"
#include "fracture_mechanics.hpp"
#include "specimen/gauge_point.hpp"
#include "io/scene_reader.hpp"
#include "io/series_recorder.hpp"
#include "io/state_archive.hpp"
#include "run/runner.hpp"
#include "run/snapshot.hpp"
#include "specimen/specimen.hpp"

namespace kolsky {

struct BendingPeak {
  double load_N = 0.0, deflection_m = 0.0, midspan_deflection_m = 0.0, cmod_m = 0.0, time_s = 0.0;
  double reactions_N = 0.0;  // sum of the support reactions at the peak
  std::int64_t step = 0;
};

template <int D>
class BendingRig {
 public:
  BendingRig(const BendingSpec& spec, const SpecimenReport& specimen);
  // Adds the rollers and chooses the gauge points; before Simulation::initialise(). Refuses (through
  // the reader) a beam that does not reach over both supports.
  void add_rollers(Simulation<D>& sim, const SceneReader& reader);
  // The monitor, the curve, the control, the series columns and the stop conditions.
  void attach(Simulation<D>& sim, SeriesRecorder& rec, std::vector<StopCondition>& stops);

  const BeamGeometry& geometry() const { return beam_; }
  double notch_depth_m() const { return notch_depth_m_; }
  double load_N() const;
  double support_reaction_N(int k) const;
  double deflection_m() const;
  double midspan_deflection_m() const;
  double cmod_m() const;
  double cmod_gauge_length_m() const;  // between the CMOD gauge points as built
  double load_point_speed_m_s() const;  // the rollers' speed now (CMOD control changes it)
  double crack_length_m() const { return crack_length_m_; }  // at the last sample
  const BendingPeak& peak() const { return peak_; }
  // Load-deflection (and CMOD, midspan deflection, crack length) at every sample.
  const std::vector<double>& curve_deflection() const { return curve_deflection_; }
  const std::vector<double>& curve_midspan_deflection() const { return curve_midspan_; }
  const std::vector<double>& curve_load() const { return curve_load_; }
  const std::vector<double>& curve_cmod() const { return curve_cmod_; }
  const std::vector<double>& curve_crack_length() const { return curve_crack_; }
  const std::vector<double>& curve_time() const { return curve_time_; }
  const std::vector<double>& curve_reactions() const { return curve_reactions_; }  // sum of both supports
  // The specimen's momentum along the height axis (up), and the impulse of the supports less the load
  // since the start: equal when only the rollers push it (no damping, no gravity), whatever the
  // dynamics; dp/dt is the inertia term of load = reactions - dp/dt.
  const std::vector<double>& curve_momentum() const { return curve_momentum_; }
  const std::vector<double>& curve_net_impulse() const { return curve_net_impulse_; }
  const std::optional<Snapshot>& peak_snapshot() const { return peak_snapshot_; }
  const std::vector<std::pair<std::string, Snapshot>>& deflection_snapshots() const { return deflection_snapshots_; }
  // The work of the load on the deflection (trapezoidal over every step), for G_F.
  double work_J() const { return work_J_; }
  // The beam's mass between the supports (as built, without mass scaling).
  double mass_between_supports_kg() const { return mass_between_supports_kg_; }
  double feedback_time_s() const { return feedback_time_s_; }
  // The incident bar of a Hopkinson-bar bend (control = "hopkinson_bar"), or none.
  const std::optional<StruckBar>& hopkinson_nose() const { return nose_; }
  std::optional<double> expected_steps(double dt_s) const;
  void save_state(StateWriter& out) const;
  void restore_state(StateReader& in);

 private:
  template <class Archive>
  void transfer_state(Archive& a);
  void measure_crack();
  void note_first_crack();
  void set_roller_speed(double v);
  double cmod_target_m(double t_s) const;
  double cmod_target_rate_m_s(double t_s) const;
  double load_point_travel_m() const;

  BendingSpec spec_;
  BeamGeometry beam_;
  double notch_depth_m_ = 0.0, notch_width_m_ = 0.0;
  double crack_plane_m_ = 0.0, mouth_m_ = 0.0, top_m_ = 0.0, centre_m_ = 0.0;
  double mean_diameter_m_ = 0.0;
  int h_ = 1;  // height axis
  Simulation<D>* sim_ = nullptr;
  std::vector<std::size_t> supports_, noses_;  // wall indices
  std::vector<GaugePoint<D>> support_gauges_;
  GaugePoint<D> midspan_gauge_, cmod_left_, cmod_right_;
  std::vector<std::int32_t> gauge_spheres_;  // split over ranks: every gauge's, shared after each leapfrog
  double mass_between_supports_kg_ = 0.0;
  double feedback_time_s_ = 0.0;
  // accumulated
  BendingPeak peak_;
  double work_J_ = 0.0, previous_load_N_ = 0.0, previous_deflection_m_ = 0.0;
  double crack_length_m_ = 0.0;
  bool supported_ = false;  // the supports have carried half the load (the beam is seated)
  bool cracked_ = false;    // a bond broke in the ligament's tension half between the supports
  std::int64_t broken_seen_ = 0;
  bool armed_ = false;      // cracked, and the load rose to 3 times the seating's largest: the post-peak stop may act
  double seating_load_N_ = 0.0;
  std::vector<double> curve_time_, curve_deflection_, curve_midspan_, curve_load_, curve_cmod_, curve_crack_,
      curve_reactions_, curve_momentum_, curve_net_impulse_;
  double net_impulse_Ns_ = 0.0, previous_reactions_N_ = 0.0, previous_dt_s_ = 0.0;
  std::optional<Snapshot> peak_snapshot_;
  double peak_snapshot_load_N_ = 0.0;
  std::vector<std::pair<std::string, Snapshot>> deflection_snapshots_;
  std::optional<StruckBar> nose_;
};

extern template class BendingRig<2>;
extern template class BendingRig<3>;

}  // namespace kolsky
