#include "shpb_design_command.hpp"

#include <iostream>

#include "run/scene_run.hpp"
#include "shpb_design.hpp"
#include "shpb_loading.hpp"

namespace kolsky {

int design_command(const DesignOptions& o) {
  try {
    const auto strength = parse_quantity(o.strength, Unit::pressure);
    if (!strength || *strength <= 0.0)
      throw InputError("--strength: expected a positive pressure such as \"20 MPa\", found \"" + o.strength + "\"");
    const auto c_s = parse_quantity(o.wave_speed, Unit::velocity);
    if (!c_s || *c_s <= 0.0)
      throw InputError("--wave-speed: expected a positive velocity such as \"2000 m/s\", found \"" + o.wave_speed + "\"");
    if (!(o.rate_per_s > 0.0) || !(o.failure_strain > 0.0))
      throw InputError("--rate and --failure-strain: expected positive numbers");
    const auto parsed = parse_scene(o.scene_path, o.overrides);
    if (parsed.loading_name != "shpb") throw InputError(o.scene_path + ": the scene has no [shpb] section (bars) to design for");
    const auto& e = parsed.engine;
    auto run = [&](auto dim) {
      constexpr int D = decltype(dim)::value;
      SceneRun<D> r(parsed);
      const auto& b = r.template loading_as<ShpbLoading<D>>()->bar();
      ShpbDesignInput in = b.design_input();
      in.target_rate_per_s = o.rate_per_s;
      in.specimen_wave_speed_m_s = *c_s;
      in.strength_Pa = *strength;
      in.failure_strain = o.failure_strain;
      const auto d = design_shpb(in);
      std::cout << "SHPB design for " << o.rate_per_s << " 1/s (1D estimates; specimen " << in.specimen_length_m * 1e3
                << " mm long, c_s " << *c_s << " m/s, strength " << *strength / 1e6 << " MPa at strain " << o.failure_strain
                << "):\n  striker velocity " << d.striker_velocity_m_s << " m/s (incident strain " << d.incident_strain
                << ", transmitted at the peak " << d.transmitted_strain_at_peak << ")\n  striker length "
                << d.striker_length_m << " m (pulse " << d.pulse_duration_s * 1e6 << " us = equilibrium "
                << d.equilibrium_time_s * 1e6 << " us + loading to failure)\n  gauges at least " << d.min_gauge_distance_m
                << " m from the faces\n  pulse shaper: " << (d.needs_pulse_shaper ? "needed" : "not needed (if wanted:)")
                << " a disc " << d.shaper.diameter_m * 1e3 << " mm across, " << d.shaper.thickness_m * 1e3 << " mm thick ("
                << (b.pulse_shaper() ? "the scene's material" : "annealed copper, E 117 GPa, yield 90 MPa, H 550 MPa")
                << "): 90 % of the force after " << d.shaper.rise_time_90_s * 1e6 << " us, a step of "
                << 100.0 * d.shaper.yield_step_fraction << " % at yield, strain " << d.shaper.final_strain
                << " by the end of a long pulse\n";
      for (const auto& n : d.notes) std::cout << "  note: " << n << "\n";
      std::cout << "run it with: kolsky run " << o.scene_path << " --set shpb.striker.velocity=\"" << d.striker_velocity_m_s
                << " m/s\" --set shpb.striker.length=\"" << d.striker_length_m << " m\"";
      if (d.needs_pulse_shaper)
        std::cout << " --set shpb.pulse_shaper.diameter=\"" << d.shaper.diameter_m << " m\" --set shpb.pulse_shaper.thickness=\""
                  << d.shaper.thickness_m << " m\"";
      std::cout << "; the run reports the plateau rate it got\n";
    };
    if (e.dimension == 2) run(std::integral_constant<int, 2>{});
    else run(std::integral_constant<int, 3>{});
    return 0;
  } catch (const InputError& err) {
    std::cerr << "kolsky: " << err.what() << "\n";
    return 2;
  } catch (const SimulationAborted& err) {
    // The bars run alone when the run is built: a scene whose striker crushes its own shaper stops there.
    std::cerr << "kolsky: " << o.scene_path << ": the scene's bars cannot run as given (" << err.what()
              << "); design from a scene that runs, e.g. with --set shpb.striker.velocity=... or without the shaper\n";
    return 2;
  }
}

}  // namespace kolsky
