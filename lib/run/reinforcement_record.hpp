#pragma once
// The axial force along each reinforcing bar (reinforcement.hpp), recorded at every sample at
// stations along it: N(s) is the sum of the axial components of the forces of the bar's own pairs
// (bonds and contacts between two of its spheres) whose centre-to-centre segment crosses the plane
// at s, tension positive: the force the steel carries through that section. The bond stress between
// two stations is tau = (N_k+1 - N_k) / (ds perimeter): what the matrix transmits to the bar there.
// Recorded for every loading; written to /reinforcement/NAME in run.h5.
#include <span>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "io/run_file.hpp"
#include "io/series_recorder.hpp"
#include "io/state_archive.hpp"
#include "specimen/reinforcement.hpp"

namespace kolsky {

template <int D>
class ReinforcementRecord {
 public:
  ReinforcementRecord(const Simulation<D>& sim, const std::vector<BarReport>& bars);
  // A sample-stage step that computes the profiles, and per bar the series columns of the largest
  // axial force along it and of the force at its middle station.
  void attach(Simulation<D>& sim, SeriesRecorder& recorder);
  // N(s) of every bar now, at its stations (for tests and the sample stage).
  std::vector<std::vector<double>> axial_forces() const;
  const std::vector<double>& stations(std::size_t bar) const { return bars_[bar].stations_m; }
  // /reinforcement/NAME: stations, sample times, N(s, t), sigma = N / A, tau between stations.
  void write(RunFile& file) const;
  // What write() needs for this many samples (the run file reserves it ahead).
  std::uint64_t expected_bytes(std::int64_t samples) const;
  void save_state(StateWriter& out) const;
  void restore_state(StateReader& in);

 private:
  // Bar k's terms of N at its stations from the pairs of its spheres in [begin, end), added to N.
  void add_axial_forces(std::size_t k, std::size_t begin, std::size_t end, double* N) const;
  struct Bar {
    BarReport report;
    std::vector<std::int32_t> slots;  // its spheres
    std::vector<double> stations_m;
    std::vector<double> time_s, force_N;  // samples x stations, row by row
    // N(s) of the last sample (the series columns read it after this sample's stage).
    std::span<const double> last_sample() const {
      const std::size_t S = stations_m.size();
      return time_s.empty() ? std::span<const double>() : std::span<const double>(force_N).subspan(force_N.size() - S, S);
    }
  };
  void sample();
  const Simulation<D>& sim_;
  std::vector<Bar> bars_;
  std::vector<std::int16_t> bar_of_slot_;  // -1: not a bar's
};

extern template class ReinforcementRecord<2>;
extern template class ReinforcementRecord<3>;

}  // namespace kolsky
