#include "calibrate_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "calibration.hpp"
#include "case_pool.hpp"
#include "csv_field.hpp"
#include "interrupt.hpp"
#include "run_summary.hpp"
#include "scene_run.hpp"

namespace kolsky {

int calibrate_command(const CalibrateOptions& o) {
  namespace fs = std::filesystem;
  try {
    const ParsedScene base = parse_scene(o.scene_path, o.overrides);
    if (!base.platen) throw InputError(o.scene_path + ": calibration needs a [platen] scene (a quasi-static compression test)");
    CalibrationTarget target;
    const auto E = parse_quantity(o.E, Unit::pressure), f = parse_quantity(o.f_c, Unit::pressure);
    if (!E || *E <= 0.0) throw InputError("--E: expected a modulus > 0 such as \"3.5 GPa\", found \"" + o.E + "\"");
    if (!f || *f <= 0.0) throw InputError("--f-c: expected a strength > 0 such as \"5 MPa\", found \"" + o.f_c + "\"");
    if (!(o.tolerance > 0.0 && o.tolerance < 1.0)) throw InputError("--tolerance: expected a fraction in (0, 1)");
    target.E_Pa = *E;
    target.f_c_Pa = *f;
    target.tolerance = o.tolerance;
    target.max_iterations = o.max_iterations;
    const bool concrete = base.engine.concrete.given;
    const std::string out = o.output_dir.empty() ? "out/calibrate-" + fs::path(o.scene_path).stem().string() : o.output_dir;
    fs::create_directories(out);
    install_interrupt_handlers();

    std::ofstream csv(out + "/calibration.csv");
    csv << "iteration,stiffness_factor,strength_factor,E_Pa,f_c_Pa,E_error,f_c_error,wave_dominated,status\n";
    std::printf("calibrate %s: target E %.4g GPa, f_c %.4g MPa within %.3g %%; scaling %s\n", o.scene_path.c_str(),
                target.E_Pa / 1e9, target.f_c_Pa / 1e6, 100.0 * target.tolerance,
                concrete ? "the mortar's E_c, C, T (aggregate and ITZ follow by their factors)"
                         : "every interface's E_c, C, T");
    std::printf("%4s %12s %12s %10s %10s %9s %9s\n", "iter", "E_c factor", "C,T factor", "E[GPa]", "f_c[MPa]", "E err", "f_c err");
    std::fflush(stdout);
    CalibrationStep step, best;
    double best_error = INFINITY;
    std::vector<double> f_errors;
    int status = 3;
    for (int it = 0; it < target.max_iterations && !interrupt_signal().load(); ++it) {
      SweepCase c;
      c.name = "iteration-" + std::to_string(it);
      c.scene = o.scene_path;
      c.overrides = o.overrides;
      for (const auto& s : calibration_overrides(base.engine.interfaces, concrete, step)) c.overrides.push_back(s);
      PoolOptions pool;
      pool.cases_dir = out;
      pool.threads_per_run = o.threads;
      pool.program = o.program;
      pool.tag = "  ";
      std::ostringstream quiet;  // the pool's running/completed lines: the table says it
      auto* old = std::cout.rdbuf(quiet.rdbuf());
      run_case_pool({&c}, pool);
      std::cout.rdbuf(old);
      const std::string h5 = case_dir(out, c) + "/run.h5";
      if (!fs::exists(h5)) throw std::runtime_error("iteration " + std::to_string(it) + " wrote no run.h5: see " + case_dir(out, c) + "/log.txt");
      const RunSummary s = read_run_summary(h5);
      step.E_Pa = s.E_Pa;
      step.f_c_Pa = s.strength_Pa;
      const double eE = step.E_Pa ? *step.E_Pa / target.E_Pa - 1.0 : NAN, ef = *step.f_c_Pa / target.f_c_Pa - 1.0;
      std::printf("%4d %12.6g %12.6g %10.5g %10.5g %8.3g%% %8.3g%%%s\n", it, step.stiffness_factor, step.strength_factor,
                  step.E_Pa.value_or(NAN) / 1e9, *step.f_c_Pa / 1e6, 100.0 * eE, 100.0 * ef,
                  s.apparent() ? "  (wave dominated: not a quasi-static test; lower the rate)" : "");
      std::fflush(stdout);
      csv << it << "," << step.stiffness_factor << "," << step.strength_factor << "," << step.E_Pa.value_or(NAN) << ","
          << *step.f_c_Pa << "," << eE << "," << ef << "," << s.apparent() << "," << csv_field(s.status) << "\n";
      const double worst = std::max(std::abs(eE), std::abs(ef));
      if (std::isfinite(worst) && worst < best_error) {
        best_error = worst;
        best = step;
      }
      f_errors.push_back(ef);
      if (!s.completed()) {
        std::printf("iteration %d stopped (%s): calibration ends here\n", it, s.status.c_str());
        break;
      }
      if (step.converged(target)) {
        status = 0;
        break;
      }
      if (it + 1 < target.max_iterations) step = next_step(step, target);
    }
    csv.close();
    if (status != 0 && f_errors.size() >= 4) {
      // Errors that keep changing sign at the size of the tolerance are the specimen's round-off noise
      // (a peak is a near-tie between cracks): no step of the factors can remove them.
      double spread = 0.0;
      for (std::size_t k = f_errors.size() - 3; k < f_errors.size(); ++k) spread = std::max(spread, std::abs(f_errors[k]));
      std::printf("the last iterations scatter by up to %.3g %% around the target f_c: that is the specimen's noise "
                  "(measure it: kolsky study accuracy SCENE --knobs noise); a tolerance below it cannot be met. Keeping "
                  "the closest iteration.\n", 100.0 * spread);
    }
    if (status != 0 && std::isfinite(best_error)) step = best;
    std::ofstream res(out + "/calibrated.txt");
    const auto sets = calibration_overrides(base.engine.interfaces, concrete, step);
    res << "# " << (status == 0 ? "calibrated" : "NOT converged; the closest iteration's") << " parameters for " << o.scene_path
        << " (E " << step.E_Pa.value_or(NAN) << " Pa, f_c " << step.f_c_Pa.value_or(NAN) << " Pa)\n";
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
  }
}

}  // namespace kolsky
