#pragma once
// The loading of the [bending] section: three- and four-point bending of a beam on rollers
// (bending_rig.hpp), with what it measured written to /meta and /bending (docs/output.md) and its
// strength for tables and DIF curves: the modulus of rupture of an unnotched beam, or the nominal
// stress at the peak of a notched one (proportional to K_IC for a given geometry, so that its DIF is
// K_IC's). Registered under [bending] by bending_loading.cpp.
#include <sstream>
#include <string>
#include <vector>

#include "bending_results.hpp"
#include "bending_rig.hpp"
#include "run/loading.hpp"

namespace kolsky {

template <int D>
class BendingLoading final : public Loading<D> {
 public:
  BendingLoading(const BendingSpec& spec, const LoadingContext& c)
      : spec_(spec), rig_(spec, c.specimen), specimen_(c.specimen), reader_(&c.reader) {}

  void add_to(Simulation<D>& sim) override { rig_.add_rollers(sim, *reader_); }
  void attach(Simulation<D>& sim, SeriesRecorder& recorder, std::vector<StopCondition>& stops) override {
    sim_ = &sim;
    rig_.attach(sim, recorder, stops);
  }
  std::optional<double> expected_steps(double dt_s) const override { return rig_.expected_steps(dt_s); }
  std::string header() const override;
  // The rollers and supports; the gauges (shared after each leapfrog), the crack length (from each
  // rank's own rows) and the momentum (summed in force blocks) need no state of other ranks.
  typename Loading<D>::SampleReads sample_reads() const override { return {false, {}}; }
  std::vector<std::pair<std::string, double>> start_attributes() const override {
    return {{"bending_span_m", spec_.span_m}, {"bending_speed_m_s", spec_.speed_m_s}};
  }
  std::vector<std::pair<std::string, double>> end_attributes() const override {
    return {{"load_N", rig_.load_N()}, {"deflection_m", rig_.deflection_m()}, {"cmod_m", rig_.cmod_m()}};
  }
  std::vector<std::pair<std::string, const Snapshot*>> snapshots() const override {
    std::vector<std::pair<std::string, const Snapshot*>> s;
    if (rig_.peak_snapshot()) s.emplace_back("peak", &*rig_.peak_snapshot());
    for (const auto& [name, snap] : rig_.deflection_snapshots()) s.emplace_back(name, &snap);
    return s;
  }
  void save_state(StateWriter& out) const override { rig_.save_state(out); }
  void restore_state(StateReader& in) override { rig_.restore_state(in); }
  Measurement finish(RunFile& file, const RunEnd& end, std::vector<std::string>& lines) override;

  const BendingRig<D>& rig() const { return rig_; }
  // What the curves so far give (finish() writes these).
  BendingResults evaluate() const { return bending_results(inputs()); }
  static Measurement measures(const BendingSpec& spec, bool notched);

 private:
  BendingInputs inputs() const;
  BendingSpec spec_;
  BendingRig<D> rig_;
  SpecimenReport specimen_;
  const SceneReader* reader_;  // used while the run is built (add_to) only
  Simulation<D>* sim_ = nullptr;
};

extern template class BendingLoading<2>;
extern template class BendingLoading<3>;

}  // namespace kolsky
