#include "reinforcement_record.hpp"

#include <algorithm>
#include <cmath>

#include "engine/pair_force.hpp"
#include "engine/sums_in_blocks.hpp"

namespace kolsky {

template <int D>
ReinforcementRecord<D>::ReinforcementRecord(const Simulation<D>& sim, const std::vector<BarReport>& bars)
    : sim_(sim), bar_of_slot_(sim.particles.size(), -1) {
  const auto& P = sim.particles;
  for (std::size_t k = 0; k < bars.size(); ++k) {
    Bar b;
    b.report = bars[k];
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.id[i] >= bars[k].first_id && P.id[i] < bars[k].first_id + static_cast<std::int32_t>(bars[k].spheres)) {
        b.slots.push_back(static_cast<std::int32_t>(i));
        bar_of_slot_[i] = static_cast<std::int16_t>(k);
      }
    // Stations every ds from the start, none closer to an end than a sphere diameter (N = 0 there).
    const double ds = bars[k].station_spacing_m, margin = 2.0 * bars[k].r_max_m;
    for (double s = bars[k].start_m + ds; s <= bars[k].end_m - margin; s += ds)
      if (s >= bars[k].start_m + margin) b.stations_m.push_back(s);
    bars_.push_back(std::move(b));
  }
}

template <int D>
void ReinforcementRecord<D>::add_axial_forces(std::size_t k, std::size_t begin, std::size_t end, double* N) const {
  const auto& P = sim_.particles;
  const auto& pairs = sim_.pairs;
  const auto& b = bars_[k];
  const int a = b.report.axis;
  const auto stations = static_cast<long>(b.stations_m.size());
  if (stations == 0) return;
  const double s0 = b.stations_m.front(), ds = b.report.station_spacing_m;
  for (auto it = std::lower_bound(b.slots.begin(), b.slots.end(), static_cast<std::int32_t>(begin));
       it != b.slots.end() && *it < static_cast<std::int32_t>(end); ++it) {
    const auto i = *it;
    for (auto p = pairs.row_start[i]; p < pairs.row_start[i + 1]; ++p) {
      const auto j = pairs.j[p];
      if (bar_of_slot_[j] != static_cast<std::int16_t>(k)) continue;
      const double xi = P.position[i][a], xj = P.position[j][a];
      const double lo = std::min(xi, xj), hi = std::max(xi, xj);
      // Stations s0 + m ds with lo < s < hi.
      const auto m_first = static_cast<long>(std::floor((lo - s0) / ds)) + 1;
      const auto m_last = static_cast<long>(std::ceil((hi - s0) / ds)) - 1;
      if (m_last < 0 || m_first >= stations || m_first > m_last) continue;
      const double f = pair_force_on_j<D>(sim_, static_cast<std::size_t>(i), p)[a];
      // Tension pulls the right-hand sphere back: N = -(force on the right-hand sphere).
      const double tension = xj > xi ? -f : f;
      for (long m = std::max(0L, m_first); m <= std::min(m_last, stations - 1); ++m) N[m] += tension;
    }
  }
}

template <int D>
std::vector<std::vector<double>> ReinforcementRecord<D>::axial_forces() const {
  // Every bar's stations side by side, summed in force blocks: split over ranks, each rank adds the
  // pairs of its own rows (their state is current there) and the blocks' sums are added in block
  // order, as one rank adds them.
  std::vector<std::size_t> first_station(bars_.size() + 1, 0);
  for (std::size_t k = 0; k < bars_.size(); ++k) first_station[k + 1] = first_station[k] + bars_[k].stations_m.size();
  const std::vector<double> all = sim_.block_sums(first_station.back(), [&](std::size_t begin, std::size_t end, double* acc) {
    for (std::size_t k = 0; k < bars_.size(); ++k) add_axial_forces(k, begin, end, acc + first_station[k]);
  });
  std::vector<std::vector<double>> out;
  for (std::size_t k = 0; k < bars_.size(); ++k)
    out.emplace_back(all.begin() + static_cast<long>(first_station[k]), all.begin() + static_cast<long>(first_station[k + 1]));
  return out;
}

template <int D>
void ReinforcementRecord<D>::sample() {
  const auto all = axial_forces();
  for (std::size_t k = 0; k < bars_.size(); ++k) {
    auto& b = bars_[k];
    const auto& N = all[k];
    b.time_s.push_back(sim_.time_s);
    b.force_N.insert(b.force_N.end(), N.begin(), N.end());
  }
}

template <int D>
void ReinforcementRecord<D>::attach(Simulation<D>& sim, SeriesRecorder& recorder) {
  if (bars_.empty()) return;
  std::string names;
  for (const auto& b : bars_) names += (names.empty() ? "" : ", ") + b.report.name;
  // Before the recorder's own stage (Runner::install_recorder comes later): its columns read this sample.
  sim.pipeline.add({"reinforcement_forces", "axial force along the bars (" + names + ") at their stations", Hook::sample,
                    [this](std::int64_t) { sample(); }, sim.sample_every});
  for (std::size_t k = 0; k < bars_.size(); ++k) {
    const auto& name = bars_[k].report.name;
    recorder.add({name + "_axial_force_max", "N", "largest axial force (tension +) along bar " + name},
                 [this, k] {
                   const auto N = bars_[k].last_sample();
                   return N.empty() ? 0.0 : *std::max_element(N.begin(), N.end());
                 });
    recorder.add({name + "_axial_force_middle", "N", "axial force at the middle station of bar " + name},
                 [this, k] {
                   const auto N = bars_[k].last_sample();
                   return N.empty() ? 0.0 : N[N.size() / 2];
                 });
  }
}

template <int D>
void ReinforcementRecord<D>::write(RunFile& file) const {
  if (bars_.empty()) return;
  file.create_group("/reinforcement");
  for (const auto& b : bars_) {
    const std::string g = "/reinforcement/" + b.report.name;
    file.create_group(g);
    const std::size_t S = b.stations_m.size();
    file.write_doubles(g + "/station", b.stations_m, 1, "m");
    file.write_doubles(g + "/time", b.time_s, 1, "s");
    file.write_doubles(g + "/axial_force", b.force_N, S ? S : 1, "N");
    std::vector<double> sigma(b.force_N.size()), tau;
    for (std::size_t q = 0; q < b.force_N.size(); ++q) sigma[q] = b.force_N[q] / b.report.section_m2;
    file.write_doubles(g + "/axial_stress", sigma, S ? S : 1, "Pa");
    if (S >= 2) {
      const double ds = b.report.station_spacing_m;
      for (std::size_t t = 0; t < b.time_s.size(); ++t)
        for (std::size_t m = 0; m + 1 < S; ++m)
          tau.push_back((b.force_N[t * S + m + 1] - b.force_N[t * S + m]) / (ds * b.report.perimeter_m));
      file.write_doubles(g + "/bond_stress", tau, S - 1, "Pa");
    }
    file.set_number_attribute(g, "diameter", b.report.diameter_m);
    file.set_number_attribute(g, "section", b.report.section_m2);
    file.set_number_attribute(g, "perimeter", b.report.perimeter_m);
    file.set_number_attribute(g, "axis", b.report.axis);
    file.set_number_attribute(g, "start", b.report.start_m);
    file.set_number_attribute(g, "end", b.report.end_m);
    file.set_number_attribute(g, "ribs", static_cast<double>(b.report.ribs));
    file.set_number_attribute(g, "spheres", static_cast<double>(b.report.spheres));
    file.set_number_attribute(g, "first_particle", b.report.first_id);
  }
}

template <int D>
std::uint64_t ReinforcementRecord<D>::expected_bytes(std::int64_t samples) const {
  std::uint64_t bytes = 0;
  for (const auto& b : bars_)  // N, sigma and tau per station and sample, the times, the attributes
    bytes += static_cast<std::uint64_t>(samples) * (3 * b.stations_m.size() + 1) * sizeof(double) + 4096;
  return bytes;
}

template <int D>
void ReinforcementRecord<D>::save_state(StateWriter& out) const {
  StateWriter::Scope scope(out, "reinforcement");
  for (const auto& b : bars_) {
    StateWriter::Scope bar(out, b.report.name);
    out.put("time_s", b.time_s);
    out.put("force_N", b.force_N);
  }
}

template <int D>
void ReinforcementRecord<D>::restore_state(StateReader& in) {
  StateReader::Scope scope(in, "reinforcement");
  for (auto& b : bars_) {
    StateReader::Scope bar(in, b.report.name);
    in.get("time_s", b.time_s);
    in.get("force_N", b.force_N);
  }
}

template class ReinforcementRecord<2>;
template class ReinforcementRecord<3>;

}  // namespace kolsky
