#pragma once
// A virtual gauge point: a few spheres on the specimen's surface whose mean displacement stands for
// the displacement of that point (as a clip gauge's knife edge or an LVDT's tip glued there). The
// spheres are chosen once, on the specimen as built; slots do not change during a run.
#include <cstdint>
#include <vector>

#include "engine/particles.hpp"

namespace kolsky {

template <int D>
struct GaugePoint {
  using Vec = typename Dim<D>::Vec;
  std::vector<std::int32_t> slots;
  Vec initial_mean = Vec::Zero();

  // The gauge of the given slots, its reference the specimen as built.
  static GaugePoint of(const ParticleStore<D>& p, std::vector<std::int32_t> slots) {
    GaugePoint g;
    g.slots = std::move(slots);
    g.initial_mean = g.mean_position(p);
    return g;
  }
  Vec mean_position(const ParticleStore<D>& p) const {
    Vec m = Vec::Zero();
    for (auto i : slots) m += p.position[i];
    return slots.empty() ? m : Vec(m / static_cast<double>(slots.size()));
  }
  Vec displacement(const ParticleStore<D>& p) const { return mean_position(p) - initial_mean; }
  bool empty() const { return slots.empty(); }
};

// The spheres a gauge between two points reads.
template <int D>
std::vector<std::int32_t> slots_of(const GaugePoint<D>& a, const GaugePoint<D>& b) {
  std::vector<std::int32_t> s = a.slots;
  s.insert(s.end(), b.slots.begin(), b.slots.end());
  return s;
}

}  // namespace kolsky
