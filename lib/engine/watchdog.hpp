#pragma once
// The engine's watchdog (principle 2: say so instead of writing garbage). On every sample it checks
// that the energies are finite, that no energy appears without work (the ledger's residual), and
// that no overlap exceeds a fraction of a radius; it stops the run with a message naming the likely
// cause before the bad sample is recorded.
#include <cmath>
#include <sstream>

#include "simulation.hpp"

namespace kolsky {

struct WatchdogSettings {
  double energy_created_fraction = 0.1;  // energy out of nowhere, relative to what went through
};

template <int D>
void install_watchdog(Simulation<D>& sim, WatchdogSettings ws = {}) {
  double e_max = sim.interfaces.max_modulus_Pa();
  for (const auto& w : sim.walls) e_max = std::max(e_max, w.max_contact_modulus_Pa());
  // Floor below which an energy is noise: strain ~1e-5 in every sphere.
  double floor = 0.0;
  for (double r : sim.particles.radius) floor += 1e-9 * e_max * r * r * r;
  sim.pipeline.add({"watchdog", "stops on non-finite values, energy created without work, overlaps > " +
                                    num(sim.overlap_limit) + " radius",
                    Hook::sample,
                    [&sim, ws, floor](std::int64_t) {
                      const auto& L = sim.ledger;
                      if (!std::isfinite(L.kinetic_J) || !std::isfinite(L.elastic_normal_J) ||
                          !std::isfinite(L.elastic_shear_J) || !std::isfinite(L.work_walls_J))
                        throw SimulationAborted(sim.describe_instability("non-finite positions, velocities or forces"));
                      const double through = std::max(std::abs(L.input_J()), L.stored_J() + L.dissipated_J());
                      if (-L.residual_J() > ws.energy_created_fraction * through + floor) {
                        std::ostringstream m;
                        m << "energy grows without work (" << L.stored_J() + L.dissipated_J() << " J held or dissipated, "
                          << L.input_J() << " J put in)";
                        throw SimulationAborted(sim.describe_instability(m.str()));
                      }
                      if (sim.max_overlap_ratio > sim.overlap_limit) {
                        std::ostringstream m;
                        m << "an overlap reached " << sim.max_overlap_ratio << " of a radius";
                        throw SimulationAborted(sim.describe_instability(m.str()));
                      }
                    },
                    sim.sample_every});
}

}  // namespace kolsky
