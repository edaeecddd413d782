#include "run_command.hpp"

#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "brazilian_check.hpp"
#include "io/csv_field.hpp"  // join_overrides: a run names the variant it was
#include "run/interrupt.hpp"
#include "io/run_file.hpp"
#include "scene_run.hpp"
#include "stress_strain.hpp"
#include "wave_reduction.hpp"
#include "version.hpp"

namespace kolsky {

namespace {

// Broken bonds per interface type as percent of that type's initial bonds, tensile and shear apart
// (MODEL.md section 7; the paper's Figs. 10-14).
template <int D>
void print_broken_fractions(const Simulation<D>& sim) {
  const auto& table = sim.interfaces.interfaces();
  std::vector<std::size_t> initial(table.size(), 0);
  for (auto t : sim.bonds.interface_type) ++initial[t];
  std::cout << "  broken bonds by interface (% of its initial bonds, tensile + shear):";
  for (std::size_t k = 0; k < table.size(); ++k) {
    if (initial[k] == 0) continue;
    const double t = 100.0 * sim.broken[k * 2] / initial[k], s = 100.0 * sim.broken[k * 2 + 1] / initial[k];
    std::cout << " " << table[k].name << " " << t + s << " (" << t << " + " << s << ")";
  }
  std::cout << "\n";
}

template <int D>
void write_final_state(RunFile& f, const Simulation<D>& sim) {
  const auto& P = sim.particles;
  const std::size_t n = P.size();
  // Outputs are in specimen order (the id given when built or imported), not memory order.
  std::vector<std::size_t> slot(n);
  for (std::size_t s = 0; s < n; ++s) slot[P.id[s]] = s;
  std::vector<double> pos(3 * n, 0.0), vel(3 * n, 0.0), ang(3 * n, 0.0), rad(n), mass(n);
  std::vector<std::int64_t> phase(n), clump(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto s = slot[k];
    for (int c = 0; c < D; ++c) {
      pos[3 * k + c] = P.position[s][c];
      vel[3 * k + c] = P.velocity[s][c];
    }
    if constexpr (D == 2) ang[3 * k + 2] = P.angular_velocity[s];
    else
      for (int c = 0; c < 3; ++c) ang[3 * k + c] = P.angular_velocity[s][c];
    rad[k] = P.radius[s];
    mass[k] = P.mass[s] / sim.mass_scale;  // unscaled: the specimen's real mass
    phase[k] = P.phase[s];
    clump[k] = P.clump[s];
  }
  f.write_doubles("/particles/position", pos, 3, "m");
  f.write_doubles("/particles/velocity", vel, 3, "m/s");
  f.write_doubles("/particles/angular_velocity", ang, 3, "rad/s");
  f.write_doubles("/particles/radius", rad, 1, "m");
  f.write_doubles("/particles/mass", mass, 1, "kg");  // the sphere's own (a rigid clump's member too), unscaled
  f.set_number_attribute("/meta", "rigid_clumps", static_cast<double>(sim.clumps.size()));
  f.write_ints("/particles/phase", phase);
  f.write_ints("/particles/clump", clump);
  const auto& B = sim.bonds;
  std::vector<std::int64_t> ij(2 * B.size()), iface(B.size()), step(B.size()), mode(B.size());
  for (std::size_t b = 0; b < B.size(); ++b) {
    ij[2 * b] = P.id[B.i[b]];
    ij[2 * b + 1] = P.id[B.j[b]];
    iface[b] = B.interface_type[b];
    step[b] = B.step_broken[b];
    mode[b] = static_cast<std::int64_t>(B.failure[b]);
  }
  f.write_ints("/bonds/particles", ij, 2);
  f.write_ints("/bonds/interface", iface);
  f.write_ints("/bonds/step_broken", step);
  f.write_ints("/bonds/failure_mode", mode);
  f.write_doubles("/bonds/initial_overlap", B.initial_overlap_m, 1, "m");
  std::vector<std::string> names, phases;
  for (const auto& ip : sim.interfaces.interfaces()) names.push_back(ip.name);
  for (const auto& ph : sim.interfaces.phases()) phases.push_back(ph.name);
  f.write_strings("/bonds/interface_names", names);
  f.write_strings("/particles/phase_names", phases);
  std::vector<std::string> stage;
  std::vector<double> seconds;
  for (const auto& s : sim.pipeline.stages()) {
    stage.push_back(s.name);
    seconds.push_back(s.seconds);
  }
  f.write_strings("/pipeline/stage", stage);
  f.write_doubles("/pipeline/seconds", seconds, 1, "s");
}

template <int D>
int run_dimension(const ParsedScene& parsed, const RunOptions& opt) {
  const EngineScene& scene = parsed.engine;
  SceneRun<D> run(parsed);
  auto& sim = run.sim;
  auto& rec = run.recorder;
  auto& runner = run.runner;
  auto& platen = run.platen;
  const auto& rep = run.specimen;
  const double scene_limit = parsed.platen ? parsed.platen->inertial_number_limit : 0.0;
  runner.progress = !opt.quiet;
  if (opt.explain) {
    std::cout << run.header() << sim.pipeline.explain();
    return 0;
  }

  std::filesystem::path out = opt.output_dir;
  if (out.empty()) out = scene.output_directory;
  if (out.empty()) out = std::filesystem::path("out") / std::filesystem::path(scene.path).stem();
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out))
    throw InputError("output directory " + out.string() + ": cannot be created (" + ec.message() + ")");
  const std::string h5 = (out / "run.h5").string(), csv = (out / "series.csv").string();
  RunFile file;
  file.create(h5,
              {{"version", kVersion}, {"git_revision", kGitRevision}, {"instruction_set", kInstructionSet},
               {"scene_path", scene.path},
               {"dimension", std::to_string(D)}, {"loading", parsed.shpb ? "shpb" : parsed.platen ? "platen" : "none"},
               {"overrides", join_overrides(opt.overrides)}},
              {{"seed", static_cast<double>(scene.seed)}, {"threads", static_cast<double>(omp_get_max_threads())},
               {"dt", sim.dt_s}, {"damping_alpha", sim.damping_alpha}, {"sample_every", static_cast<double>(sim.sample_every)},
               {"depth", rep.depth_m}, {"particles", static_cast<double>(rep.particles)},
               {"bonds", static_cast<double>(rep.bonds)}, {"coordination", rep.coordination},
               {"porosity", rep.porosity}},
              scene.text, rec.columns());
  if (parsed.platen) file.set_number_attribute("/meta", "platen_strain_rate_per_s", parsed.platen->strain_rate_per_s);
  rec.open(&file, csv);
  if (!opt.quiet) std::cerr << run.header();

  // The state before loading, kept in memory (the file is in series mode until the end): the
  // reference for displacement fields and the first frame of a ParaView series.
  const Snapshot initial = take_snapshot(sim);
  const RunResult res = runner.run();
  rec.close(res.status);
  file.close_series();
  // A state with non-finite values is not written: it could pass for a result.
  bool finite = true;
  for (std::size_t i = 0; i < sim.particles.size() && finite; ++i)
    finite = sim.particles.position[i].allFinite() && sim.particles.velocity[i].allFinite();
  if (finite) {
    write_final_state(file, sim);
    Snapshot end = take_snapshot(sim);
    if (platen) end.attributes = {{"strain", platen->strain()}, {"stress_Pa", platen->stress_Pa()}};
    write_snapshot(file, "initial", initial);
    write_snapshot(file, "end", end);
    if (platen && platen->peak_snapshot()) write_snapshot(file, "peak", *platen->peak_snapshot());
    if (platen)
      for (const auto& [name, snap] : platen->strain_snapshots()) write_snapshot(file, name, snap);
  }
  else file.set_text_attribute("/meta", "final_state", "not written: non-finite positions or velocities");
  file.set_text_attribute("/meta", "stop_reason", res.stop_reason);
  file.set_number_attribute("/meta", "wall_seconds", res.wall_seconds);
  file.set_number_attribute("/meta", "steps", static_cast<double>(sim.step));
  std::optional<StressStrainMetrics> metrics;
  std::optional<InertiaIndicators> inertia;
  std::optional<SplitCheck> split;  // a Brazilian test: did the disc split through its centre?
  if (platen && parsed.platen->test == "brazilian" && platen->peak_snapshot()) {
    const int load = parsed.platen->axis, cyl = rep.cylinder_axis;
    const int across = D == 2 ? 1 - load : 3 - load - cyl;
    std::vector<double> centre(3, 0.0);
    for (int k = 0; k < D; ++k) centre[k] = 0.5 * (rep.box_min[k] + rep.box_max[k]);
    split = check_split(*platen->peak_snapshot(), sim.bonds, sim.particles.id, centre, rep.cylinder_radius_m, load, across);
  }
  if (platen) {
    metrics = stress_strain_metrics(platen->curve_strain(), platen->curve_stress_Pa(), 0.1, 0.4,
                                    platen->curve_arrival_index());
    inertia = platen->inertia();
    const auto& in = *inertia;
    file.set_number_attribute("/meta", "peak_stress_Pa", platen->peak().stress_Pa);
    file.set_text_attribute("/meta", "test", parsed.platen->test);
    if (parsed.platen->test == "brazilian") {
      file.set_number_attribute("/meta", "splitting_tensile_strength_Pa", platen->splitting_tensile_strength_Pa());
      if (split) {
        file.set_number_attribute("/meta", "brazilian_bonds_broken_at_peak", static_cast<double>(split->broken));
        file.set_number_attribute("/meta", "brazilian_bonds_in_band", static_cast<double>(split->in_band));
        file.set_number_attribute("/meta", "brazilian_split_through_centre", split->valid() ? 1.0 : 0.0);
      }
    }
    file.set_number_attribute("/meta", "strain_at_peak", platen->peak().strain);
    file.set_number_attribute("/meta", "transient_peak_stress_Pa", platen->transient_peak().stress_Pa);
    if (metrics->E_Pa) file.set_number_attribute("/meta", "E_secant_10_40_Pa", *metrics->E_Pa);
    file.set_number_attribute("/meta", "post_peak_energy_J_m3", metrics->post_peak_energy_J_m3);
    if (metrics->softening_slope_Pa) file.set_number_attribute("/meta", "softening_slope_Pa", *metrics->softening_slope_Pa);
    file.set_number_attribute("/meta", "density_kg_m3", in.density_kg_m3);
    file.set_number_attribute("/meta", "wave_speed_m_s", in.wave_speed_m_s);
    file.set_number_attribute("/meta", "wave_stress_ratio", in.wave_stress_ratio);
    file.set_number_attribute("/meta", "transits_before_peak", in.transits_before_peak);
    file.set_number_attribute("/meta", "inertial_number_at_peak", in.inertial_number);
    file.set_number_attribute("/meta", "mass_scale", sim.mass_scale);
  }
  // SHPB: the lab's data reduction on the emulated gauge signals.
  std::optional<ReducedCurves> shpb_reduced;
  std::string shpb_reduction_problem;
  if (run.shpb) {
    const auto& b = *run.shpb;
    const BarSignals sig = b.recorded_signals();
    const ReductionSetup setup = b.reduction_setup();
    try {
      shpb_reduced = reduce_shpb(sig, setup);
    } catch (const std::invalid_argument& e) {
      shpb_reduction_problem = e.what();
    }
  }
  if (run.shpb) {
    const auto& b = *run.shpb;
    const GaugeRecord g = b.recorded_gauges();  // as a real (dispersive) gauge would show them, if emulated
    if (b.emulates_dispersion()) {
      file.write_doubles("/shpb/gauges_nondispersive/incident_strain", b.gauges().incident_strain, 1, "");
      file.write_doubles("/shpb/gauges_nondispersive/transmitted_strain", b.gauges().transmitted_strain, 1, "");
    }
    file.write_doubles("/shpb/gauges/time", g.time_s, 1, "s");
    file.write_doubles("/shpb/gauges/incident_strain", g.incident_strain, 1, "");
    file.write_doubles("/shpb/gauges/transmitted_strain", g.transmitted_strain, 1, "");
    file.set_number_attribute("/shpb/gauges/time", "incident_gauge_from_face_m", b.incident_gauge_m());
    file.set_number_attribute("/shpb/gauges/time", "transmitted_gauge_from_face_m", b.transmitted_gauge_m());
    file.set_number_attribute("/meta", "shpb_bar_wave_speed_m_s", b.incident().wave_speed());
    file.set_number_attribute("/meta", "shpb_bar_area_m2", b.bar_area_m2());
    file.set_number_attribute("/meta", "shpb_bar_E_Pa", b.incident().material().E_Pa);
    file.set_number_attribute("/meta", "shpb_specimen_area_m2", b.specimen_area_m2());
    file.set_number_attribute("/meta", "shpb_specimen_length_m", b.specimen_length_m());
    file.set_number_attribute("/meta", "shpb_time_offset_s", b.time_offset_s());
    file.set_number_attribute("/meta", "shpb_bar_diameter_m", b.bar_diameter_m());
    file.set_number_attribute("/meta", "shpb_bar_poisson", b.incident().material().poisson);
    file.set_number_attribute("/meta", "shpb_gauges_dispersive", b.emulates_dispersion() ? 1.0 : 0.0);
    if (shpb_reduced) {
      const auto& r = *shpb_reduced;
      file.write_doubles("/shpb/reduced/time", r.time_s, 1, "s");
      file.write_doubles("/shpb/reduced/eps_i", r.eps_i, 1, "");
      file.write_doubles("/shpb/reduced/eps_r", r.eps_r, 1, "");
      file.write_doubles("/shpb/reduced/eps_t", r.eps_t, 1, "");
      file.write_doubles("/shpb/reduced/stress_1wave", r.stress_1wave_Pa, 1, "Pa");
      file.write_doubles("/shpb/reduced/stress_2wave", r.stress_2wave_Pa, 1, "Pa");
      file.write_doubles("/shpb/reduced/rate_1wave", r.rate_1wave, 1, "1/s");
      file.write_doubles("/shpb/reduced/rate_3wave", r.rate_3wave, 1, "1/s");
      file.write_doubles("/shpb/reduced/strain_1wave", r.strain_1wave, 1, "");
      file.write_doubles("/shpb/reduced/strain_3wave", r.strain_3wave, 1, "");
      file.write_doubles("/shpb/reduced/R", r.R, 1, "");
      file.set_number_attribute("/meta", "shpb_plateau_rate_per_s", r.plateau_rate);
      file.set_number_attribute("/meta", "shpb_peak_stress_Pa", r.peak_stress_Pa);
      file.set_number_attribute("/meta", "shpb_R_at_peak", r.R_at_peak);
    }
  }
  file.set_text_attribute("/meta", "status", res.status);
  file.close();

  std::cout << (res.aborted() ? "run STOPPED: " + res.status.substr(9) : "run completed: " + res.stop_reason) << "\n";
  std::cout << "  " << sim.step << " steps in " << res.wall_seconds << " s ("
            << (res.wall_seconds > 0 ? sim.step * static_cast<double>(sim.particles.size()) / res.wall_seconds / 1e6 : 0.0)
            << " M particle-steps/s, " << omp_get_max_threads() << " threads), simulated time " << sim.time_s << " s\n";
  if (platen) {
    // A stopped run may not have reached its peak: its highest stress is not shown as an f_c.
    std::cout << (res.aborted() ? "  highest stress before the stop (not a confirmed f_c) = " : "  peak stress f_c = ")
              << platen->peak().stress_Pa / 1e6 << " MPa at strain " << platen->peak().strain
              << " (alpha_d = " << sim.damping_alpha << ")\n";
    if (parsed.platen->test == "brazilian")
      std::cout << "  Brazilian test: splitting tensile strength f_t = k 2 P / (pi D t) = "
                << platen->splitting_tensile_strength_Pa() / 1e6 << " MPa (the peak stress above is P / (D t)); "
                << (split && split->valid()
                        ? "the disc split through its centre"
                        : "NOT a splitting failure: the bonds broken by the peak are not along the loaded diameter "
                          "(a contact failure under a platen; soften the platens, platen.E_c, or widen the flats)")
                << " (" << (split ? split->in_band : 0) << " of " << (split ? split->broken : 0)
                << " bonds broken by the peak within R/4 of the loaded diameter, " << (split ? split->in_centre : 0)
                << " of them within R/2 of the centre)\n";
    const auto& tp = platen->transient_peak();
    if (platen->arrival_time_s() && tp.stress_Pa > 0.5 * platen->peak().stress_Pa)
      std::cout << "  impact transient before the load reached the bottom platen: mean stress " << tp.stress_Pa / 1e6
                << " MPa at strain " << tp.strain << " (not counted as f_c)\n";
    const bool quasi_static_branch = inertia->wave_speed_m_s > 0.0 && inertia->transits_before_peak >= 2.0;
    std::cout << "  E = " << (metrics->E_Pa ? std::to_string(*metrics->E_Pa / 1e9) + " GPa" : std::string("n/a"))
              << " (secant of the rising branch between 10 % and 40 % of f_c)";
    if (metrics->E_Pa && !quasi_static_branch)
      std::cout << " -- apparent: fewer than 2 wave transits before the peak, the branch is a wave transient";
    std::cout << "\n  after the peak: " << metrics->post_peak_energy_J_m3 / 1e3 << " kJ/m^3 to the end of the curve; softening slope "
              << (metrics->softening_slope_Pa ? std::to_string(*metrics->softening_slope_Pa / 1e9) + " GPa" : std::string("n/a"))
              << " (secant from the peak to 70 % of it)\n";
    const auto& in = *inertia;
    std::cout << "  inertia: rho c v / f_c = " << in.wave_stress_ratio << ", " << in.transits_before_peak
              << " wave transits before the peak (c = " << in.wave_speed_m_s << " m/s measured from the load's arrival"
              << " at the bottom platen, rho = " << in.density_kg_m3 << " kg/m^3)";
    if (in.wave_speed_m_s == 0.0) std::cout << " -- the load never reached the bottom platen";
    else if (in.transits_before_peak < 2.0 || in.wave_stress_ratio > 0.5)
      std::cout << " -- wave dominated (REFERENCES.md 6.2: N_tr < 2 or rho c v > f_c / 2): f_c is apparent";
    std::cout << "\n  inertial number at the peak I = " << in.inertial_number << " (rate d sqrt(rho / f_c)";
    if (sim.mass_scale != 1.0) {
      std::cout << ", masses x " << sim.mass_scale << ")";
      if (in.inertial_number > scene_limit) std::cout << " -- above the limit " << scene_limit << ": not quasi-static";
    } else {
      std::cout << ")";
    }
    std::cout << "\n";
  }
  if (run.shpb) {
    const auto& b = *run.shpb;
    const double through = b.striker_energy_J();
    const double err = (through - b.bar_energy_J() - b.pulse_shaper_work_J() - sim.ledger.work_walls_J) / through;
    std::cout << "  shpb: specimen strain " << b.specimen_strain() << ", " << b.gauges().time_s.size()
              << " gauge samples; striker energy " << through << " J = bars " << b.bar_energy_J() << " J + work on the specimen "
              << sim.ledger.work_walls_J << " J" << (b.pulse_shaper() ? " + pulse shaper " + num(b.pulse_shaper_work_J()) + " J" : std::string())
              << " (coupling error " << err << "); bars took " << b.bar_seconds() << " s ("
              << 100.0 * b.bar_seconds() / std::max(res.wall_seconds, 1e-9) << " % of the run)\n";
    if (shpb_reduced) {
      const auto& r = *shpb_reduced;
      std::cout << "  shpb reduction (gauges shifted to the faces): plateau strain rate " << r.plateau_rate
                << " 1/s (3-wave), dynamic strength " << r.peak_stress_Pa / 1e6 << " MPa (1-wave) at " << r.peak_time_s * 1e6
                << " us, R = " << r.R_at_peak << " at the peak"
                << (r.R_at_peak > 0.05 ? " -- not in equilibrium (R > 0.05)" : "") << "\n";
      std::cout << "  gauge signals: " << h5 << " /shpb/gauges; reduced curves: /shpb/reduced\n";
    } else {
      std::cout << "  shpb reduction not possible: " << shpb_reduction_problem << "\n";
    }
  }
  print_broken_fractions(sim);
  std::int64_t nb = 0;
  for (auto b : sim.broken) nb += b;
  std::cout << "  broken bonds " << nb << " of " << sim.bonds.size() << ", energy balance error "
            << sim.ledger.sampled_error << " (relative, at the last sample, step " << sim.ledger.sampled_step << ")\n";
  std::cout << "  output: " << h5 << " and " << csv << "\n";
  std::cout << sim.pipeline.timing_table(res.wall_seconds);
  return res.aborted() ? 3 : 0;
}

}  // namespace

int run_command(const RunOptions& opt) {
  try {
    if (opt.threads > 0) omp_set_num_threads(opt.threads);
    install_interrupt_handlers();  // Ctrl-C or a batch system's SIGTERM ends the run with its output kept
    const ParsedScene parsed = parse_scene(opt.scene_path, opt.overrides);
    return parsed.engine.dimension == 2 ? run_dimension<2>(parsed, opt) : run_dimension<3>(parsed, opt);
  } catch (const InputError& e) {
    std::cerr << "kolsky: " << e.what() << "\n";
    return 2;
  } catch (const SimulationAborted& e) {
    // Stopped while setting up (e.g. the SHPB bars' run before the pulse reaches the specimen):
    // nothing was recorded yet, so nothing is written.
    std::cout << "run STOPPED before the specimen was loaded: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    // Output failures (disk full, file removed): what was flushed stays readable.
    std::cerr << "kolsky: run failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace kolsky
