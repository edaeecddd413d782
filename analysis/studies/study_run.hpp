#pragma once
// One run of a study as the study compares it: cost (wall time, steps) and the quantities a user reads,
// from the run's run.h5 (its /summary: any loading).
#include <optional>
#include <string>
#include <vector>

namespace kolsky {

// One run's results (nullopt where the run does not define the quantity).
struct StudyRun {
  std::string status;  // "completed", "aborted: ...", "not run"
  double wall_seconds = 0.0;
  double steps = 0.0;
  std::optional<double> strength_Pa, strain_at_peak, E_Pa, broken_fraction, x50_m, plateau_rate_per_s;
  std::optional<double> balance_error, dif;
  bool wave_dominated = false;  // the rising branch is a wave transient (E then is the impact, not a modulus)
  int seeds = 1;                // runs averaged into this one
};

// The mean over runs of the same settings with other seeds: each quantity over the runs that have it,
// wall time and steps per run; completed only if every run completed (else the first other status).
StudyRun mean_of(const std::vector<StudyRun>& runs);

// Error of a mean against the reference's mean, relative, with its standard error: runs k of both
// lists are the same seed, so the uncertainty is that of the paired differences (the scatter between
// specimens cancels); absent with one seed.
struct StudyError {
  std::optional<double> error, standard_error;
};
StudyError compare_means(const std::vector<StudyRun>& runs, const std::vector<StudyRun>& reference,
                         std::optional<double> StudyRun::*field);

// The relative error |a - b| / |b| where both exist (and b != 0).
std::optional<double> relative_error(const std::optional<double>& a, const std::optional<double>& b);

// The quantities a study compares, in table order, with how to read each from a StudyRun.
struct StudyQuantity {
  const char* name;  // column stem: f_c, strain_at_f_c, E, dif, broken_fraction, x50, plateau_rate
  const char* unit;
  double scale;      // SI value x scale = the printed value
  std::optional<double> StudyRun::*field;
};
const std::vector<StudyQuantity>& study_quantities();

// Reads a finished (or stopped) run; throws InputError naming the file if it is not a run.h5. The
// fragment size x_50 is the mass median of the fragments at the end snapshot (50 % of the mass is in
// smaller fragments); broken_fraction is broken bonds / bonds at the end.
StudyRun read_study_run(const std::string& run_h5_path);

}  // namespace kolsky
