#pragma once
// The [spall] loading (docs/tension.md, "Spalling"): the specimen on the end of a struck Hopkinson
// bar (lib/bars/struck_bar.hpp), its far end free. The face is a wall that moves with the bar's end
// and loads the bar with the specimen's force; a virtual vibrometer reads the free end's velocity
// (the mean of the spheres within a mean diameter of it). At the end: the pullback and the spall
// strength from it (spall_analysis.hpp), the wave speeds of the pulse's body and front, the spall
// plane where most bonds broke in tension and the 1D tension the free end's record gives there.
#include <optional>
#include <string>
#include <vector>

#include "bars/struck_bar.hpp"
#include "run/loading.hpp"
#include "spall_analysis.hpp"
#include "spall_spec.hpp"
#include "specimen/gauge_point.hpp"

namespace kolsky {

// What the records gave (finish(), and tests).
struct SpallResult {
  double length_m = 0.0, density_kg_m3 = 0.0;
  // L / the pulse's transit: of its body (face force and free-end velocity cross-correlated), and of
  // its front (the time of flight between the two records' feet, at 10 % of their tops).
  std::optional<double> wave_speed_m_s, front_speed_m_s;
  std::optional<Pullback> pullback;
  // The acoustic approximation rho c dv / 2 with the body's speed, the rate (dv / dt) / (2 c), and
  // Novikov's two-speed form with the front's speed for the spall signal's front.
  std::optional<double> pullback_stress_Pa, strain_rate_per_s, two_speed_stress_Pa;
  // Where most bonds broke in tension once the reflection reached them, when the first of them broke,
  // and the 1D tension the free end's record gives there until then.
  std::optional<double> spall_plane_from_free_end_m, spall_time_s, plane_stress_Pa;
  std::size_t tensile_breaks = 0, reflected_tensile_breaks = 0;  // all, and those once the reflection reached them
};

template <int D>
class SpallLoading final : public Loading<D> {
 public:
  SpallLoading(const SpallSpec& spec, const LoadingContext& c);

  void add_to(Simulation<D>& sim) override;
  void attach(Simulation<D>& sim, SeriesRecorder& recorder, std::vector<StopCondition>& stops) override;
  std::string header() const override;
  // The face and the bar; the free end's spheres are shared at every step by the bar's stage.
  typename Loading<D>::SampleReads sample_reads() const override { return {false, {}}; }
  std::vector<std::pair<std::string, double>> start_attributes() const override;
  void save_state(StateWriter& out) const override;
  void restore_state(StateReader& in) override;
  Measurement finish(RunFile& file, const RunEnd& end, std::vector<std::string>& lines) override;
  static Measurement measures();

  // The records' analysis, now.
  SpallResult evaluate() const;
  double face_force_N() const;  // on the specimen, compression positive
  double free_end_velocity_m_s() const;  // away from the bar positive
  const StruckBar& bar() const { return *bar_; }
  // The record every DEM step: DEM time and free-end velocity.
  const std::vector<double>& record_time_s() const { return time_; }
  const std::vector<double>& record_free_end_velocity_m_s() const { return free_end_; }

 private:
  template <class Archive>
  void transfer_state(Archive& a);
  SpallSpec spec_;
  double lo_m_ = 0.0, hi_m_ = 0.0, area_m2_ = 0.0, bar_area_m2_ = 0.0, mass_kg_ = 0.0, mean_diameter_m_ = 0.0;
  Simulation<D>* sim_ = nullptr;
  std::size_t face_ = 0, seated_ = 0;
  std::optional<StruckBar> bar_;
  GaugePoint<D> free_end_gauge_;
  std::vector<double> built_position_;  // each slot's coordinate along the axis, as built
  std::vector<double> time_, face_force_, free_end_;
};

extern template class SpallLoading<2>;
extern template class SpallLoading<3>;

}  // namespace kolsky
