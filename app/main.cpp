// kolsky: the command-line program. `kolsky --help` lists the commands.
#include <CLI/CLI.hpp>
#include <hdf5.h>
#include <iostream>

#include "calibrate_command.hpp"
#include "dif_command.hpp"
#include "export_command.hpp"
#include "fragments_command.hpp"
#include "reduce_command.hpp"
#include "report_command.hpp"
#include "run/mesostructure_command.hpp"
#include "run/run.hpp"
#include "run/specimen_command.hpp"
#include "run/version.hpp"
#include "shpb_design_command.hpp"
#include "study_command.hpp"
#include "sweep_command.hpp"

int main(int argc, char** argv) {
  // Every HDF5 file is closed by its owner; HDF5's own closing at exit would crash on a file whose
  // last write failed (an I/O error), after the run has already said so and kept what it could.
  H5dont_atexit();
  CLI::App app{"Kolsky: strain-rate dynamic fracture of concrete with DEM and a split Hopkinson bar emulation"};
  app.set_version_flag("--version", std::string("kolsky ") + kolsky::kVersion + " (" + kolsky::kGitRevision + ", instruction set " +
                                        kolsky::kInstructionSet + ")");
  app.require_subcommand(1);

  kolsky::RunRequest run;
  auto* cmd = app.add_subcommand("run", "run a scene file: writes OUT/run.h5 and OUT/series.csv");
  cmd->add_option("scene", run.scene_path, "scene file (TOML, docs/scene.md)")->required();
  cmd->add_option("--set", run.overrides, "KEY=VALUE over the scene's value (repeatable), e.g. --set platen.strain_rate=\"100 1/s\"")
      ->allow_extra_args(false);
  cmd->add_option("-o,--output", run.output_dir, "output directory (default: [output] directory, else out/<scene name>)");
  cmd->add_option("--threads", run.threads,
                  "the most OpenMP threads (results are identical for any number); fewer while a busy core makes that faster")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--fixed-threads", run.fixed_threads, "always --threads threads, even when fewer would be faster");
  cmd->add_flag("--explain", run.explain, "print the specimen, time step and step pipeline with the reason for each stage, and stop");
  cmd->add_flag("-q,--quiet", run.quiet, "no progress line");
  cmd->add_flag("--resume", run.resume,
                "continue from the output directory's latest checkpoint (bit for bit); without one, start from step 0");

  kolsky::MesostructureOptions meso;
  auto* mcmd = app.add_subcommand("mesostructure", "write a scene's generated mesostructure as a labelled image (2D .png, 3D .nrrd)");
  mcmd->add_option("scene", meso.scene_path, "scene file with a [mesostructure] grading")->required();
  mcmd->add_option("-o,--output", meso.output_path, "image file: .png (2D) or .nrrd (2D or 3D)")->required();
  mcmd->add_option("--pixel-size", meso.pixel_size, "pixel size, a length such as \"0.1 mm\" (default: half the smallest sphere radius)");

  kolsky::SpecimenOptions specimen;
  auto* specimen_cmd = app.add_subcommand(
      "specimen", "build a scene's specimen and write it as text: spheres.csv, bonds.csv (with each bond's law values), phases.csv; "
      "or YADE's sphere text, or a LAMMPS data file");
  specimen_cmd->add_option("scene", specimen.scene_path, "scene file (TOML, docs/scene.md)")->required();
  specimen_cmd->add_option("--set", specimen.overrides, "KEY=VALUE over the scene's value (repeatable)")->allow_extra_args(false);
  specimen_cmd->add_option("-o,--output", specimen.output_dir, "output directory (default: out/<scene name>-specimen)");
  specimen_cmd
      ->add_option("--format", specimen.formats,
                   "csv (spheres.csv, bonds.csv, phases.csv), yade (spheres.yade.txt for ymport.textExt, and the CSV files), "
                   "lammps (specimen.data for read_data, atom_style bpm/sphere); repeatable (default csv)")
      ->check(CLI::IsMember({"csv", "yade", "lammps"}))
      ->delimiter(',');

  kolsky::ReduceOptions reduce;
  auto* rcmd = app.add_subcommand("reduce", "SHPB data reduction of recorded signals: a kolsky run.h5, or a .toml describing a lab's CSV");
  rcmd->add_option("input", reduce.input, "run.h5 of an SHPB run, or a .toml describing a lab's CSV (docs/scene.md)")->required();
  rcmd->add_option("-o,--output", reduce.output, "CSV of the reduced curves (default: INPUT-reduced.csv)");
  rcmd->add_flag("--allow-overlap", reduce.allow_overlap,
                 "reduce even when the incident and reflected pulses overlap at the incident gauge (a warning, not an error)");
  rcmd->add_option("--figures", reduce.figures_dir,
                   "draw the reduction's figure page (raw and conditioned signals with windows, face pulses and forces, "
                   "stress-strain, rate) into this directory");

  kolsky::DesignOptions design;
  auto* dcmd = app.add_subcommand("shpb-design", "suggest striker velocity and length (and pulse shaper) for a target strain rate");
  dcmd->add_option("scene", design.scene_path, "an SHPB scene (bars and specimen)")->required();
  dcmd->add_option("--rate", design.rate_per_s, "target strain rate, 1/s")->required();
  dcmd->add_option("--strength", design.strength, "expected dynamic strength, e.g. \"20 MPa\"")->required();
  dcmd->add_option("--failure-strain", design.failure_strain, "expected strain at the peak, e.g. 0.003")->required();
  dcmd->add_option("--wave-speed", design.wave_speed, "specimen wave speed, e.g. \"2000 m/s\" (a platen run prints c)")->required();
  dcmd->add_option("--set", design.overrides, "KEY=VALUE over the scene's value (repeatable)")->allow_extra_args(false);

  kolsky::DifCommandOptions dif;
  auto* fcmd = app.add_subcommand("dif", "DIF table of finished runs against CEB-FIP MC1990 and fib MC2010 (CSV and HDF5)");
  fcmd->add_option("runs", dif.inputs, "run.h5 files, or directories searched for run.h5")->required();
  fcmd->add_option("--reference", dif.reference, "run.h5 whose strength is DIF = 1 (default: the slowest completed platen run)");
  fcmd->add_option("--f-cm", dif.f_cm, "mean compressive strength for MC1990, e.g. \"45 MPa\" (default 45 MPa, the paper's)");
  fcmd->add_option("--normalise", dif.normalisation,
                   "code values: reference (divided by the code at the reference rate, default) or raw (the code's own DIF)");
  fcmd->add_option("--band", dif.band, "flag rows whose ratio to a code is outside [1/(1+band), 1+band] (default 0.25)");
  fcmd->add_option("-o,--output", dif.output, "output path without extension: writes OUTPUT.csv and OUTPUT.h5 (default: dif)");

  kolsky::FragmentsOptions frag;
  auto* gcmd = app.add_subcommand("fragments", "fragments and aggregate pieces of a run's snapshot: sizes, sieve curves, Rosin-Rammler, Grady");
  gcmd->add_option("run", frag.run, "run.h5 of a finished run")->required();
  gcmd->add_option("--snapshot", frag.snapshot, "end (default), peak, initial or strain-<value> ([platen] snapshot_strains)");
  gcmd->add_option("--toughness", frag.toughness_MPa_sqrt_m, "K_IC in MPa m^0.5 for Grady's size (default 1.0)");
  gcmd->add_option("-o,--output", frag.output, "output prefix (default: <run dir>/fragments-<snapshot>)");

  kolsky::ReportOptions report;
  auto* pcmd = app.add_subcommand("report", "tables and figures (PNG, SVG) of a set of runs: DIF, stress-strain, cracks, fragments, SHPB signals");
  pcmd->add_option("runs", report.inputs, "run.h5 files, or directories searched for run.h5")->required();
  pcmd->add_option("-o,--output", report.output_dir, "directory for the tables and figures (default: report)");
  pcmd->add_option("--reference", report.reference, "run.h5 whose strength is DIF = 1 (default: the slowest completed platen run)");
  pcmd->add_option("--f-cm", report.f_cm, "mean compressive strength for MC1990 (default 45 MPa)");
  pcmd->add_option("--snapshot", report.snapshot, "snapshot for crack maps and fragments: end (default), peak, initial or strain-<value>");

  kolsky::SweepOptions sweep;
  auto* scmd = app.add_subcommand("sweep", "run every case of a sweep file (resumable; under mpirun spread over the ranks) and write its tables");
  scmd->add_option("sweep", sweep.sweep_path, "sweep file (TOML, docs/scene.md)")->required();
  scmd->add_option("--parallel", sweep.parallel_runs, "runs at once on this machine (per MPI rank); default: the sweep file's")
      ->check(CLI::Range(1, 256));
  scmd->add_option("--threads-per-run", sweep.threads_per_run, "OpenMP threads of each run; default: the sweep file's")
      ->check(CLI::Range(1, 1024));

  kolsky::StudyOptions study;
  auto* ycmd = app.add_subcommand("study", "studies of a case: `kolsky study accuracy SCENE` (what accuracy costs in time)");
  ycmd->require_subcommand(1);
  auto* acmd = ycmd->add_subcommand("accuracy", "run a scene over ladders of numerical settings: wall time and steps against the "
                                                "error of f_c, strain at f_c, E, DIF, broken bonds, fragment x50, SHPB rate");
  acmd->add_option("scene", study.scene_path, "a platen or SHPB scene")->required();
  acmd->add_option("--knobs", study.knobs, "default knobs to run: dt, resolution, damping, skin, bars, mass_scaling, samples, noise "
                                           "(default: all that apply, unless --vary is given)")
      ->delimiter(',');
  acmd->add_option("--vary", study.vary, "KEY=v1,v2,... a ladder of one scene key, or resolution=factors on the radii (repeatable)")
      ->allow_extra_args(false);
  acmd->add_option("--rates", study.rates, "platen strain rates in 1/s, comma separated (default: the scene's); DIF against the first")
      ->delimiter(',');
  acmd->add_option("--seeds", study.seeds, "runs per setting with the scene's seed and the next ones (other packings and "
                                           "mesostructures): errors of the means +- their standard error (default 1)")
      ->check(CLI::Range(1, 100));
  acmd->add_option("--set", study.overrides, "KEY=VALUE over the scene's value for every run (repeatable)")->allow_extra_args(false);
  acmd->add_option("-o,--output", study.output_dir, "output directory (default: out/study-<scene name>)");
  acmd->add_option("--parallel", study.parallel_runs, "runs at once (default 1)")->check(CLI::Range(1, 256));
  acmd->add_option("--threads-per-run", study.threads_per_run, "OpenMP threads of each run (default 1)")->check(CLI::Range(1, 1024));
  acmd->add_flag("!--no-figures", study.figures, "tables only");

  kolsky::CalibrateOptions cal;
  auto* ccmd = app.add_subcommand("calibrate", "scale a platen scene's contact moduli and bond strengths (phase ratios kept) "
                                               "until it gives a target E and f_c (and, with a Brazilian scene, f_t)");
  ccmd->add_option("scene", cal.scene_path, "a platen scene at a quasi-static rate")->required();
  ccmd->add_option("--E", cal.E, "target Young's modulus (secant 10-40 % of f_c), e.g. \"30 GPa\"")->required();
  ccmd->add_option("--f-c", cal.f_c, "target compressive strength, e.g. \"40 MPa\"")->required();
  ccmd->add_option("--f-t", cal.f_t, "target splitting tensile strength, e.g. \"4 MPa\" (with --tension-scene)");
  ccmd->add_option("--tension-scene", cal.tension_scene, "a Brazilian scene of the same material (platen.test = \"brazilian\")");
  ccmd->add_option("--tolerance", cal.tolerance, "relative, on each target (default 0.02)");
  ccmd->add_option("--max-iterations", cal.max_iterations, "runs at most (default 8)")->check(CLI::Range(1, 100));
  ccmd->add_option("--set", cal.overrides, "KEY=VALUE over the scene's value for every run (repeatable)")->allow_extra_args(false);
  ccmd->add_option("-o,--output", cal.output_dir, "output directory (default: out/calibrate-<scene name>)");
  ccmd->add_option("--threads", cal.threads, "OpenMP threads of each run (default 1)")->check(CLI::Range(1, 1024));

  kolsky::ExportOptions exp;
  auto* ecmd = app.add_subcommand("export", "a run's snapshots as ParaView files (.vtu spheres and bonds, .pvd series)");
  ecmd->add_option("run", exp.run, "run.h5 of a finished run")->required();
  ecmd->add_option("-o,--output", exp.output_dir, "directory (default: <run dir>/paraview)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // bad command line is bad input
  }
  if (cmd->parsed()) return kolsky::run_scene(run, std::cout, std::cerr);
  if (mcmd->parsed()) return kolsky::mesostructure_command(meso);
  if (specimen_cmd->parsed()) return kolsky::specimen_command(specimen);
  if (rcmd->parsed()) return kolsky::reduce_command(reduce);
  if (dcmd->parsed()) return kolsky::design_command(design);
  if (fcmd->parsed()) return kolsky::dif_command(dif);
  if (gcmd->parsed()) return kolsky::fragments_command(frag);
  if (pcmd->parsed()) return kolsky::report_command(report);
  if (scmd->parsed()) return kolsky::sweep_command(sweep);
  if (ecmd->parsed()) return kolsky::export_command(exp);
  if (acmd->parsed()) return kolsky::study_command(study);
  if (ccmd->parsed()) return kolsky::calibrate_command(cal);
  return 0;
}
