#pragma once
// What the fracture tests between the bars share (shpb_brazilian.hpp, shpb_nscb.hpp): a strain gauge
// on the specimen sampled with the series (the disc's centre gauge, the notch mouth's clip gauge),
// the state at the largest transmitted force kept as /snapshots/peak, both checkpointed; and the
// face clock the lab's reduction uses (t = 0 when the incident pulse reached the incident face), on
// which the run reports when bonds broke.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "run/time_record.hpp"
#include "shpb_loading.hpp"

namespace kolsky {

template <int D>
class ShpbGaugedLoading : public ShpbLoading<D> {
 public:
  typename Loading<D>::SampleReads sample_reads() const override { return {false, gauge_spheres()}; }  // the specimen's own gauge
  std::vector<std::pair<std::string, const Snapshot*>> snapshots() const override {
    if (!peak_snapshot_) return {};
    return {{"peak", &*peak_snapshot_}};
  }

  void save_state(StateWriter& out) const override {
    ShpbLoading<D>::save_state(out);
    const_cast<ShpbGaugedLoading&>(*this).transfer_state(out);  // the writer only reads the fields
  }
  void restore_state(StateReader& in) override {
    ShpbLoading<D>::restore_state(in);
    transfer_state(in);
  }

  // The specimen gauge's strain now (tension positive), and the spheres it reads.
  virtual double gauge_strain() const = 0;
  virtual std::vector<std::int32_t> gauge_spheres() const = 0;

 protected:
  // `scope` names the checkpoint's fields (kept as the loadings had them).
  ShpbGaugedLoading(const ShpbSpec& spec, const LoadingContext& c, std::string scope)
      : ShpbLoading<D>(spec, c), scope_(std::move(scope)) {}

  // Adds the sampling stage (`stage`, described as `what`) and the series column of the gauge.
  void watch_gauge(Simulation<D>& sim, SeriesRecorder& recorder, const std::string& stage, const std::string& what,
                   const SeriesColumn& column) {
    sim.pipeline.add({stage, what + " and the state at the largest transmitted force", Hook::sample,
                      [this](std::int64_t) {
                        gauge_time_s_.push_back(this->bar_.time_offset_s() + this->sim_->time_s);
                        gauge_strain_.push_back(gauge_strain());
                        const double F = this->bar_.transmitted_face_force_N();
                        if (F > peak_force_N_) {
                          peak_force_N_ = F;
                          peak_snapshot_ = take_snapshot(*this->sim_);
                          peak_snapshot_->attributes = {{"transmitted_force_N", F}};
                        }
                      },
                      sim.sample_every});
    recorder.add(column, [this] { return gauge_strain(); });
  }

  // The face clock of a reduction: its zero on the bar clock, and a DEM step's time on it.
  double face_clock_zero_s(const ReducedCurves& r) const {
    const auto& b = this->bar_;
    return r.incident_arrival_at_gauge_s + b.incident_gauge_m() / b.incident().wave_speed();
  }
  double face_time_s(const ReducedCurves& r, std::int64_t step) const {
    return this->bar_.time_offset_s() + static_cast<double>(step) * this->sim_->dt_s - face_clock_zero_s(r);
  }
  // The DEM step at a face-clock time (the last one at or before it).
  std::int64_t step_at_s(const ReducedCurves& r, double t_s) const {
    return static_cast<std::int64_t>(std::floor((t_s + face_clock_zero_s(r) - this->bar_.time_offset_s()) / this->sim_->dt_s));
  }
  // The gauge's strain at each time of the reduction (face clock).
  std::vector<double> gauge_on(const ReducedCurves& r) const {
    std::vector<double> strain(r.time_s.size(), 0.0);
    const double t0 = face_clock_zero_s(r);
    if (!gauge_time_s_.empty())
      for (std::size_t k = 0; k < r.time_s.size(); ++k) strain[k] = record_at(gauge_time_s_, gauge_strain_, r.time_s[k] + t0);
    return strain;
  }

 private:
  template <class Archive>
  void transfer_state(Archive& a) {
    typename Archive::Scope scope(a, scope_);
    a.field("gauge_time_s", gauge_time_s_);
    a.field("gauge_strain", gauge_strain_, gauge_time_s_.size());
    a.field("peak_force_N", peak_force_N_);
    transfer_snapshot(a, "peak_snapshot", peak_snapshot_);
  }

  std::string scope_;
  std::vector<double> gauge_time_s_, gauge_strain_;
  double peak_force_N_ = 0.0;
  std::optional<Snapshot> peak_snapshot_;
};

}  // namespace kolsky
