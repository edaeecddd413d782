#include "calibrate_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "calibration.hpp"
#include "case_pool.hpp"
#include "io/csv_field.hpp"
#include "run/interrupt.hpp"
#include "run/run_summary.hpp"
#include "run/scene_run.hpp"

namespace kolsky {

int calibrate_command(const CalibrateOptions& o) {
  namespace fs = std::filesystem;
  try {
    const ParsedScene base = parse_scene(o.scene_path, o.overrides);
    // A compression test that measures E at a rate it prescribes (it can run quasi-statically).
    const auto base_measures = base.loading ? std::optional<Measurement>(base.loading->measures()) : std::nullopt;
    if (!base_measures || base_measures->kind != LoadKind::compression || !base_measures->measures_modulus ||
        !base_measures->reference_candidate)
      throw InputError(o.scene_path + ": calibration needs a quasi-static compression test that measures E and f_c "
                       "(a [platen] scene with test = \"compression\"), found " +
                       (base_measures ? "a " + base_measures->title + " scene" : std::string("no loading")));
    CalibrationTarget target;
    const auto E = parse_quantity(o.E, Unit::pressure), f = parse_quantity(o.f_c, Unit::pressure);
    if (!E || *E <= 0.0) throw InputError("--E: expected a modulus > 0 such as \"3.5 GPa\", found \"" + o.E + "\"");
    if (!f || *f <= 0.0) throw InputError("--f-c: expected a strength > 0 such as \"5 MPa\", found \"" + o.f_c + "\"");
    if (!(o.tolerance > 0.0 && o.tolerance < 1.0)) throw InputError("--tolerance: expected a fraction in (0, 1)");
    target.E_Pa = *E;
    target.f_c_Pa = *f;
    target.tolerance = o.tolerance;
    target.max_iterations = o.max_iterations;
    if (!o.f_t.empty() || !o.tension_scene.empty()) {
      const auto t = parse_quantity(o.f_t, Unit::pressure);
      if (!t || *t <= 0.0) throw InputError("--f-t: expected a strength > 0 such as \"1 MPa\", found \"" + o.f_t + "\"");
      if (o.tension_scene.empty()) throw InputError("--f-t needs --tension-scene: a Brazilian scene of the same material");
      const ParsedScene tension = parse_scene(o.tension_scene, o.overrides);
      const auto tension_measures =
          tension.loading ? std::optional<Measurement>(tension.loading->measures()) : std::nullopt;
      if (!tension_measures || tension_measures->kind != LoadKind::tension)
        throw InputError(o.tension_scene + ": --tension-scene needs a test that measures a tensile strength (a Brazilian "
                         "disc: platen.test = \"brazilian\"), found " +
                         (tension_measures ? "a " + tension_measures->title + " scene" : std::string("no loading")));
      // The factors go to interfaces by name: the tension scene must have the same ones.
      for (const auto& ip : base.engine.interfaces.interfaces()) {
        bool found = false;
        for (const auto& jp : tension.engine.interfaces.interfaces()) found = found || jp.name == ip.name;
        if (!found) throw InputError(o.tension_scene + ": no interface \"" + ip.name + "\" (the compression scene's)");
      }
      if (tension.engine.concrete.given != base.engine.concrete.given)
        throw InputError(o.tension_scene + ": both scenes must use [concrete] or both [interfaces]");
      target.f_t_Pa = *t;
    }
    const bool concrete = base.engine.concrete.given;
    const std::string out = o.output_dir.empty() ? "out/calibrate-" + fs::path(o.scene_path).stem().string() : o.output_dir;
    fs::create_directories(out);
    install_interrupt_handlers();

    std::ofstream csv(out + "/calibration.csv");
    csv << "iteration,stiffness_factor,strength_factor,tension_ratio,E_Pa,f_c_Pa,f_t_Pa,E_error,f_c_error,f_t_error,"
           "apparent,status\n";
    std::printf("calibrate %s: target E %.4g GPa, f_c %.4g MPa", o.scene_path.c_str(), target.E_Pa / 1e9, target.f_c_Pa / 1e6);
    if (target.f_t_Pa) std::printf(", f_t %.4g MPa (%s)", *target.f_t_Pa / 1e6, o.tension_scene.c_str());
    std::printf(" within %.3g %%; scaling %s\n", 100.0 * target.tolerance,
                concrete ? "the mortar's E_c, C, T (aggregate and ITZ follow by their factors)" : "every interface's E_c, C, T");
    std::printf("%4s %11s %11s %9s %9s %9s %9s %8s %8s %8s\n", "iter", "E_c factor", "C factor", "T/C x", "E[GPa]", "f_c[MPa]",
                "f_t[MPa]", "E err", "f_c err", "f_t err");
    std::fflush(stdout);
    // One run of a scene with the step's factors, in OUT/<name>; its summary.
    auto run_one = [&](const std::string& scene, const std::string& name, const CalibrationStep& step) {
      SweepCase c;
      c.name = name;
      c.scene = scene;
      c.overrides = o.overrides;
      for (const auto& s : calibration_overrides(base.engine.interfaces, concrete, step)) c.overrides.push_back(s);
      PoolOptions pool;
      pool.cases_dir = out;
      pool.threads_per_run = o.threads;
      pool.program = o.program;
      std::ostringstream quiet;  // the pool's running/completed lines: the table says it
      auto* old = std::cout.rdbuf(quiet.rdbuf());
      run_case_pool({&c}, pool);
      std::cout.rdbuf(old);
      const std::string h5 = case_dir(out, c) + "/run.h5";
      if (!fs::exists(h5)) throw std::runtime_error(name + " wrote no run.h5: see " + case_dir(out, c) + "/log.txt");
      return read_run_summary(h5);
    };
    std::vector<CalibrationStep> done;
    CalibrationStep step;
    int status = 3;
    for (int it = 0; it < target.max_iterations && !interrupt_signal().load(); ++it) {
      const RunSummary s = run_one(o.scene_path, "iteration-" + std::to_string(it), step);
      step.E_Pa = s.E_Pa;
      step.f_c_Pa = s.strength_Pa;
      std::optional<RunSummary> t;
      if (target.f_t_Pa) {
        t = run_one(o.tension_scene, "iteration-" + std::to_string(it) + "-tension", step);
        step.f_t_Pa = t->strength_Pa;
      }
      // A run that stopped before its peak measured no f_c (or f_t): NaN in the table, and it ends below.
      const double eE = step.E_Pa.value_or(NAN) / target.E_Pa - 1.0, ef = step.f_c_Pa.value_or(NAN) / target.f_c_Pa - 1.0;
      const double et = target.f_t_Pa ? step.f_t_Pa.value_or(NAN) / *target.f_t_Pa - 1.0 : NAN;
      const bool apparent = s.apparent || (t && t->apparent);
      std::printf("%4d %11.6g %11.6g %9.4g %9.5g %9.5g %9.5g %7.3g%% %7.3g%% %7.3g%%%s\n", it, step.stiffness_factor,
                  step.strength_factor, step.tension_ratio, step.E_Pa.value_or(NAN) / 1e9, step.f_c_Pa.value_or(NAN) / 1e6,
                  step.f_t_Pa.value_or(NAN) / 1e6, 100.0 * eE, 100.0 * ef, 100.0 * et,
                  s.apparent   ? ("  (compression " + s.apparent_reason + ": not quasi-static; lower the rate)").c_str()
                  : t && t->apparent ? ("  (tension: " + t->apparent_reason + ", see its log)").c_str()
                                     : "");
      std::fflush(stdout);
      csv << it << "," << step.stiffness_factor << "," << step.strength_factor << "," << step.tension_ratio << ","
          << step.E_Pa.value_or(NAN) << "," << step.f_c_Pa.value_or(NAN) << "," << step.f_t_Pa.value_or(NAN) << "," << eE << "," << ef
          << "," << et << "," << apparent << "," << csv_field(s.status) << "\n";
      done.push_back(step);
      if (!s.completed() || (t && !t->completed())) {
        std::printf("iteration %d stopped (%s): calibration ends here\n", it, (s.completed() ? t->status : s.status).c_str());
        break;
      }
      if (t && t->apparent) {
        std::printf("the tension run's %s is apparent (%s): it is not a tensile strength, calibration ends here\n",
                    t->strength_symbol.c_str(), t->apparent_reason.c_str());
        break;
      }
      if (step.converged(target)) {
        status = 0;
        break;
      }
      if (it + 1 < target.max_iterations) step = next_step(done, target);
    }
    csv.close();
    // Not converged: keep the closest iteration, and name the scatter when it is the specimen's noise.
    if (status != 0 && !done.empty()) {
      const auto best = std::min_element(done.begin(), done.end(), [&](const CalibrationStep& a, const CalibrationStep& b) {
        return a.worst_error(target) < b.worst_error(target);
      });
      if (done.size() >= 4)
        std::printf("the last iterations stay %.3g %% or more from a target: if they change sign from one iteration to "
                    "the next, that is the specimen's noise (measure it: kolsky study accuracy SCENE --knobs noise) and a "
                    "tolerance below it cannot be met. Keeping the closest iteration.\n",
                    100.0 * std::min_element(done.end() - 3, done.end(), [&](const auto& a, const auto& b) {
                              return a.worst_error(target) < b.worst_error(target);
                            })->worst_error(target));
      step = *best;
    }
    std::ofstream res(out + "/calibrated.txt");
    const auto sets = calibration_overrides(base.engine.interfaces, concrete, step);
    res << "# " << (status == 0 ? "calibrated" : "NOT converged; the closest iteration's") << " parameters for " << o.scene_path
        << " (E " << step.E_Pa.value_or(NAN) << " Pa, f_c " << step.f_c_Pa.value_or(NAN) << " Pa";
    if (target.f_t_Pa) res << ", f_t " << step.f_t_Pa.value_or(NAN) << " Pa from " << o.tension_scene;
    res << ")\n";
    std::string cmd = "kolsky run " + o.scene_path;
    for (const auto& s : o.overrides) cmd += " --set '" + s + "'";
    for (const auto& s : sets) {
      res << s << "\n";
      cmd += " --set '" + s + "'";
    }
    res << "# " << cmd << "\n";
    std::printf("%s; parameters in %s/calibrated.txt, iterations in %s/calibration.csv\n",
                status == 0 ? "converged" : "not converged within the tolerance", out.c_str(), out.c_str());
    for (const auto& s : sets) std::printf("  --set '%s'\n", s.c_str());
    return status;
  } catch (const InputError& e) {
    std::cerr << "kolsky: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {  // a run that measured nothing to calibrate on, or wrote no output
    std::cerr << "kolsky calibrate: " << e.what() << " (the iterations so far are in calibration.csv)\n";
    return 3;
  }
}

}  // namespace kolsky
