#include "run.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "checkpoint.hpp"
#include "interrupt.hpp"
#include "io/run_file_reader.hpp"
#include "output_lock.hpp"
#include "process_memory.hpp"
#include "parallel/mpi_ranks.hpp"
#include "io/csv_field.hpp"  // join_overrides: a run names the variant it was
#include "io/output_error.hpp"
#include "io/run_file.hpp"
#include "run_output.hpp"
#include "run_summary.hpp"
#include "scene_run.hpp"
#include "specimen/particle_budget.hpp"
#include "run/version.hpp"

namespace kolsky {

namespace {

// The step count of a completed run in `path`, or nullopt (not completed, or not readable).
std::optional<std::int64_t> completed_run_step(const std::string& path) {
  try {
    const RunFileReader f(path);
    if (f.text_or("/meta", "status", "") != "completed") return std::nullopt;
    return static_cast<std::int64_t>(f.number_if("/meta", "steps").value_or(0.0));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// A run split over ranks (engine/rank_layout.hpp) runs this on every rank: each builds the scene and
// steps it, the collective steps (sharing the state for a snapshot, a checkpoint, the end) are taken
// by all, and rank 0 alone writes the output directory and speaks.
template <int D>
int run_dimension(const ParsedScene& parsed, const RunRequest& request, RankExchange* ranks, std::ostream& out,
                  std::ostream& err) {
  const bool writer = !ranks || ranks->rank() == 0;
  const EngineScene& scene = parsed.engine;
  // A large specimen takes a while to generate: say so before it starts.
  if (!request.quiet && scene.particles.kind == "generate" && scene.particles.estimated_spheres > 2e5)
    err << "generating about " << std::lround(scene.particles.estimated_spheres) << " spheres (about "
        << std::lround(scene.particles.estimated_spheres * bytes_per_sphere(D) / 1e6) << " MB)...\n"
        << std::flush;
  SceneRun<D> run(parsed, ranks);
  auto& sim = run.sim;
  auto& rec = run.recorder;
  const auto& rep = run.specimen;
  Loading<D>* loading = run.loading.get();
  run.runner.progress = !request.quiet;
  run.runner.adapt_threads = !request.fixed_threads;
  if (request.explain) {
    out << run.header() << sim.pipeline.explain();
    return 0;
  }

  std::filesystem::path dir = request.output_dir;
  if (dir.empty()) dir = scene.output_directory;
  if (dir.empty()) dir = std::filesystem::path("out") / std::filesystem::path(scene.path).stem();
  std::error_code ec;
  if (writer) std::filesystem::create_directories(dir, ec);
  if (ec || (writer && !std::filesystem::is_directory(dir)))
    throw InputError("output directory " + dir.string() + ": cannot be created (" + ec.message() + ")");
  // One writer per directory, from before anything is read or written there until the end.
  std::optional<OutputLock> lock;
  if (writer) lock.emplace(dir);
  std::vector<std::string> notes;
  if (lock && !lock->takeover().empty())
    notes.push_back("took over " + dir.string() + " from a writer that ended without releasing it (" + lock->takeover() + ")");
  if (ranks) {  // rank 0 holds the directory: the others may read it from here on
    ranks->max(0.0);
    if (!std::filesystem::is_directory(dir))
      throw InputError("output directory " + dir.string() + ": not seen from rank " + std::to_string(ranks->rank()) +
                       " (a split run's ranks read checkpoints there: it must be on a file system they share)");
  }
  const std::string h5 = (dir / "run.h5").string(), csv = (dir / "series.csv").string();

  // A resumed run is rebuilt from the scene, then given the checkpoint's state; the initial state,
  // written like any run's, is the rebuilt one (taken before the checkpoint's state replaces it; a
  // run from the start takes it when it writes it, not beside the specimen's arrays).
  const CheckpointIdentity identity = checkpoint_identity(parsed, request.overrides);
  std::optional<Snapshot> initial;
  if (request.resume) {
    initial = take_snapshot(sim);
    complete_snapshot(sim, *initial);  // on every rank: a collective step on a split run
  }
  std::optional<CheckpointProgress> resumed;
  if (request.resume) {
    resumed = resume_from_checkpoint(dir, run, identity, notes);
    if (!resumed) {
      if (const auto done = std::filesystem::exists(h5, ec) ? completed_run_step(h5) : std::nullopt) {
        out << "run already completed: " << h5 << " (step " << *done << "); nothing to resume\n";
        return 0;
      }
      notes.push_back("no checkpoint in " + dir.string() + ": starting from step 0");
    }
  } else if (writer) {
    remove_checkpoints(dir);  // of an earlier run there: they are not of this one
  }
  const std::int64_t first_step = sim.step;
  const double wall_before = resumed ? resumed->wall_seconds : 0.0;
  if (!request.quiet)
    for (const auto& n : notes) err << "kolsky: " << n << "\n";
  if (resumed && !request.quiet)
    err << "resuming at step " << resumed->step << " (t = " << resumed->time_s << " s) from " << checkpoint_path(dir).string()
        << (resumed->threads != omp_get_max_threads()
                ? " (written on " + std::to_string(resumed->threads) + " threads; results do not depend on the count)"
                : std::string())
        << "\n";

  if (!initial) {
    initial = take_snapshot(sim);
    complete_snapshot(sim, *initial);  // on every rank: a collective step on a split run
  }
  if (!writer) initial.reset();
  // A split run's loading holds its snapshots in parts (take_snapshot): whole before they are
  // checkpointed or written, on every rank.
  const auto complete_loading_snapshots = [&] {
    if (loading)
      for (const auto& [name, snap] : loading->snapshots())  // the loading's own objects, made whole
        complete_snapshot(sim, const_cast<Snapshot&>(*snap));
  };
  RunFile file;
  std::vector<std::pair<std::string, double>> numbers = {
      {"seed", static_cast<double>(scene.seed)}, {"threads", static_cast<double>(omp_get_max_threads())},
      {"dt", sim.dt_s}, {"damping_alpha", sim.damping_alpha}, {"sample_every", static_cast<double>(sim.sample_every)},
      {"depth", rep.depth_m}, {"particles", static_cast<double>(rep.particles)},
      {"bonds", static_cast<double>(rep.bonds)}, {"coordination", rep.coordination}, {"porosity", rep.porosity}};
  if (resumed) numbers.push_back({"resumed_from_step", static_cast<double>(resumed->step)});
  if (loading)
    for (const auto& a : loading->start_attributes()) numbers.push_back(a);
  if (writer) file.create(h5,
              {{"version", kVersion}, {"git_revision", kGitRevision}, {"instruction_set", kInstructionSet},
               {"scene_path", scene.path}, {"dimension", std::to_string(D)}, {"loading", parsed.loading_name},
               {"overrides", join_overrides(request.overrides)}},
              numbers, scene.text, rec.columns());
  // What does not change, and the state before loading (the reference for displacement fields, the
  // first frame of a ParaView series), before the series: a killed run has them too. Room for them
  // and for what the end will write is reserved first; a disk without it gets no run file at all.
  rec.run_file_reserve_bytes = final_output_bytes(sim);
  if (run.reinforcement) rec.run_file_reserve_bytes += run.reinforcement->expected_bytes(2 * scene.samples);
  try {
    if (writer) {
      file.reserve(rec.run_file_reserve_bytes);
      write_specimen(file, sim);
      write_snapshot(file, "initial", *initial);
    }
    initial.reset();  // written: a large specimen's copy need not stay for the whole run
    if (writer) {
      file.start_series();
      rec.open(&file, csv);
    }
  } catch (const OutputError& e) {
    try {
      file.close();
    } catch (const OutputError&) {
    }
    std::filesystem::remove(h5, ec);
    std::filesystem::remove(csv, ec);
    throw OutputError(std::string(e.what()) + "; the run's output needs about " +
                      std::to_string(rec.run_file_reserve_bytes / (1 << 20) + 1) + " MiB there, and nothing was written");
  }
  const auto& cp = scene.checkpoint;
  run.runner.checkpoints = {cp.every_steps, cp.interval_wall_s, cp.on_signal,
                            [&, path = checkpoint_path(dir)](double wall_s) {
                              sim.share_state();
                              sim.gather_to_first_rank();
                              complete_loading_snapshots();
                              if (writer) write_checkpoint(path, run, identity, wall_before + wall_s);
                            }};
  if (!request.quiet) {
    err << run.header();
    if (ranks) err << "split over " << ranks->size() << " ranks: " << sim.rank_blocks().last - sim.rank_blocks().first
                   << " of the force blocks on rank 0 (engine/rank_layout.hpp)\n";
    err << std::flush;
  }

  RunResult res = run.runner.run();
  const double part_seconds = res.wall_seconds;
  res.wall_seconds += wall_before;
  // An interrupted run keeps its checkpoints to resume from, and so does one whose output failed
  // (free the space, then resume); a finished one, or one the watchdog stopped, needs none.
  const bool resumable = res.status.rfind("aborted: interrupted", 0) == 0 || !res.output_error.empty();
  if (!resumable && writer) remove_checkpoints(dir);
  // Split over ranks, the output failed on rank 0 while the others stepped on: rank 0 keeps what it
  // wrote (the series so far, as any run whose output failed) and ends them all.
  if (ranks && !res.output_error.empty()) {
    if (writer) {
      try {
        rec.close(res.status);
        file.close_series();
        file.set_text_attribute("/meta", "status", res.status);
        file.close();
      } catch (const OutputError&) {
      }
      err << "kolsky: " << res.output_error << " (the run stopped at step " << sim.step << "; what was written before is kept)\n"
          << std::flush;
    }
    ranks->abort(1);
  }
  sim.share_state();  // every rank's part of the final state, for rank 0 to write
  complete_loading_snapshots();
  // What the exchanges took per step: on the rank that waited least (the slowest: what they cost
  // it) and on the one that waited most (that, and the wait for the slowest).
  struct ExchangeSpread {
    double least = 0.0, most = 0.0;
  };
  std::array<ExchangeSpread, 3> spread{};
  double most_rank_bytes = 0.0;  // split over ranks: the engine memory of the rank that holds most
  double most_resident_bytes = peak_resident_bytes();  // and the largest peak of any rank's process
  if (ranks) {
    most_rank_bytes = ranks->max(static_cast<double>(sim.memory_bytes()));
    most_resident_bytes = ranks->max(most_resident_bytes);
    const auto& x = sim.exchange_seconds();
    const double mine[3] = {x.halo, x.block_sums, x.shared_state};
    for (int k = 0; k < 3; ++k) spread[k] = {-ranks->max(-mine[k]), ranks->max(mine[k])};
  }
  // From here every write is attempted even when one fails (a full disk: what was reserved must
  // do); the first failure is the run's output error.
  std::string output_error = res.output_error;
  auto attempt = [&](auto&& write) {
    try {
      write();
    } catch (const OutputError& e) {
      if (output_error.empty()) output_error = e.what();
    }
  };
  if (!writer) return res.aborted() ? 3 : 0;
  attempt([&] { rec.close(res.status); });
  attempt([&] { file.close_series(); });
  attempt([&] { file.reserve(rec.run_file_reserve_bytes); });
  // A state with non-finite values is not written: it could pass for a result.
  bool finite = true;
  for (std::size_t i = 0; i < sim.particles.size() && finite; ++i)
    finite = sim.particles.position[i].allFinite() && sim.particles.velocity[i].allFinite();
  attempt([&] {
    if (finite) {
      write_final_state(file, sim);
      link_final_state_snapshot(file, "end", sim.time_s, sim.step,
                                loading ? loading->end_attributes() : std::vector<std::pair<std::string, double>>{});
      if (loading)
        for (const auto& [name, snap] : loading->snapshots()) write_snapshot(file, name, *snap);
    } else {
      file.set_text_attribute("/meta", "final_state", "not written: non-finite positions or velocities");
    }
  });
  std::vector<std::string> lines;
  attempt([&] {
    file.set_text_attribute("/meta", "stop_reason", res.stop_reason);
    file.set_number_attribute("/meta", "wall_seconds", res.wall_seconds);
    file.set_number_attribute("/meta", "steps", static_cast<double>(sim.step));
    file.set_number_attribute("/meta", "pair_list_rebuilds", static_cast<double>(sim.rebuilds));
    file.set_number_attribute("/meta", "pair_list_skin_m", sim.skin_m);  // the last, when the engine chose it
    file.set_number_attribute("/meta", "peak_resident_bytes", std::max(most_resident_bytes, peak_resident_bytes()));
    if (loading) write_summary(file, loading->finish(file, RunEnd{res.aborted(), res.wall_seconds}, lines));
  });
  attempt([&] {
    if (run.reinforcement) run.reinforcement->write(file);
  });
  attempt([&] { file.set_text_attribute("/meta", "status", res.status); });
  attempt([&] { file.close(); });

  out << (res.aborted() ? "run STOPPED: " + res.status.substr(9) : "run completed: " + res.stop_reason) << "\n";
  const double part_steps = static_cast<double>(sim.step - first_step);
  out << "  " << sim.step << " steps in " << res.wall_seconds << " s";
  if (resumed) out << " (" << part_steps << " of them in " << part_seconds << " s after resuming at step " << first_step << ")";
  out << " (" << (part_seconds > 0 ? part_steps * static_cast<double>(sim.particles.size()) / part_seconds / 1e6 : 0.0)
      << " M particle-steps/s, " << res.threads << "), simulated time " << sim.time_s << " s\n";
  const double engine_bytes = static_cast<double>(sim.memory_bytes());
  out << "  engine memory " << engine_bytes / 1e6 << " MB ("
      << (sim.particles.size() ? engine_bytes / static_cast<double>(sim.particles.size()) : 0.0) << " bytes per sphere";
  if (ranks) out << " on rank 0, " << most_rank_bytes / 1e6 << " MB on the rank that holds most";
  out << ")\n";
  // Rank 0's peak may have come with the output it has just written.
  if (const double resident = std::max(most_resident_bytes, peak_resident_bytes()); resident > 0.0)
    out << "  peak resident memory " << resident / 1e6 << " MB (" << (ranks ? "the largest of the ranks' processes" : "the process")
        << ", the specimen's build included)\n";
  out << "  pair list built " << sim.rebuilds << " times (skin ";
  if (sim.skin_is_chosen() && sim.least_skin_m() < sim.most_skin_m())
    out << "chosen at each build, " << sim.least_skin_m() << " to " << sim.most_skin_m() << " m, " << sim.skin_m << " m last";
  else
    out << sim.skin_m << " m" << (sim.skin_is_chosen() ? ", chosen" : "");
  out << ": rebuilt when a sphere has moved half of it, or a sphere and a wall together all of it)\n";
  if (ranks && part_steps > 0) {
    const auto ms = [&](const ExchangeSpread& s) {
      std::ostringstream t;
      t << 1e3 * s.least / part_steps << "-" << 1e3 * s.most / part_steps << " ms";
      return t.str();
    };
    out << "  split over " << ranks->size() << " ranks; exchanges per step, least-most of any rank (the difference: waiting "
        << "for a slower one): halo " << ms(spread[0]) << ", block sums " << ms(spread[1]) << ", shared state " << ms(spread[2])
        << "; the cuts moved at " << sim.cut_moves() << " of " << sim.rebuilds << " pair-list rebuilds\n";
  }
  for (const auto& l : lines) out << l << "\n";
  out << broken_fractions_line(sim) << "\n";
  std::int64_t nb = 0;
  for (auto b : sim.broken) nb += b;
  std::size_t bonds = 0;
  for (auto m : sim.bonds.failure) bonds += m != FailureMode::cut;
  out << "  broken bonds " << nb << " of " << bonds << ", energy balance error " << sim.ledger.sampled_error
      << " (relative, at the last sample, step " << sim.ledger.sampled_step << ")\n";
  out << "  output: " << h5 << " and " << csv << "\n";
  out << sim.pipeline.timing_table(part_seconds);
  if (!output_error.empty()) {
    err << "kolsky: " << output_error << " (the run stopped at step " << sim.step
        << "; what was written before is kept)\n";
    return 1;
  }
  return res.aborted() ? 3 : 0;
}

}  // namespace

int run_scene(const RunRequest& request, std::ostream& out, std::ostream& err) {
  // Launched on several MPI ranks, the run is split over them: rank 0 writes and speaks, and a rank
  // that cannot go on ends them all (the others would wait for it) with its exit status.
  std::unique_ptr<RankExchange> ranks;
  std::ostream silent(nullptr);
  const auto speaking = [&](std::ostream& s) -> std::ostream& { return !ranks || ranks->rank() == 0 ? s : silent; };
  const auto end = [&](int status) {
    if (ranks && status != 0) {
      out << std::flush;
      err << std::flush;
      ranks->abort(status);
    }
    return status;
  };
  try {
    if (request.threads > 0) omp_set_num_threads(request.threads);
    install_interrupt_handlers();  // Ctrl-C or a batch system's SIGTERM ends the run with its output kept
    try {
      ranks = start_launched_ranks();
    } catch (const std::runtime_error& e) {
      throw InputError(e.what());
    }
    const ParsedScene parsed = parse_scene(request.scene_path, request.overrides);
    const int status = parsed.engine.dimension == 2
                           ? run_dimension<2>(parsed, request, ranks.get(), speaking(out), speaking(err))
                           : run_dimension<3>(parsed, request, ranks.get(), speaking(out), speaking(err));
    // A run the watchdog or a signal stopped stopped on every rank at the same step: no abort.
    return status == 3 ? status : end(status);
  } catch (const InputError& e) {
    speaking(err) << "kolsky: " << e.what() << "\n";
    return end(2);
  } catch (const SimulationAborted& e) {
    // Stopped while setting up (e.g. the SHPB bars' run before the pulse reaches the specimen):
    // nothing was recorded yet, so nothing is written.
    speaking(out) << "run STOPPED before the specimen was loaded: " << e.what() << "\n";
    return end(3);
  } catch (const std::exception& e) {
    // Output failures (disk full, file removed): what was flushed stays readable.
    err << "kolsky: run failed" << (ranks ? " on rank " + std::to_string(ranks->rank()) : std::string()) << ": " << e.what()
        << "\n";
    return end(1);
  }
}

}  // namespace kolsky
