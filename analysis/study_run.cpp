#include "study_run.hpp"

#include <algorithm>
#include <cmath>

#include "fragment_input.hpp"
#include "fragments.hpp"
#include "run_file_reader.hpp"
#include "run_summary.hpp"
#include "scene_reader.hpp"

namespace kolsky {

std::optional<double> relative_error(const std::optional<double>& a, const std::optional<double>& b) {
  if (!a || !b || *b == 0.0 || !std::isfinite(*a) || !std::isfinite(*b)) return std::nullopt;
  return std::abs(*a - *b) / std::abs(*b);
}

const std::vector<StudyQuantity>& study_quantities() {
  static const std::vector<StudyQuantity> q = {
      {"f_c", "MPa", 1e-6, &StudyRun::strength_Pa},
      {"strain_at_f_c", "%", 100.0, &StudyRun::strain_at_peak},
      {"E", "GPa", 1e-9, &StudyRun::E_Pa},
      {"dif", "", 1.0, &StudyRun::dif},
      {"broken_fraction", "%", 100.0, &StudyRun::broken_fraction},
      {"x50", "mm", 1e3, &StudyRun::x50_m},
      {"plateau_rate", "1/s", 1.0, &StudyRun::plateau_rate_per_s},
  };
  return q;
}

namespace {

// The size below which half the fragment mass lies (fragments by size, cumulative mass).
std::optional<double> mass_median_size(std::vector<Fragment> fragments) {
  double total = 0.0;
  for (const auto& f : fragments) total += f.mass_kg;
  if (fragments.empty() || total <= 0.0) return std::nullopt;
  std::sort(fragments.begin(), fragments.end(), [](const Fragment& a, const Fragment& b) { return a.size_m < b.size_m; });
  double below = 0.0;
  for (const auto& f : fragments) {
    below += f.mass_kg;
    if (below >= 0.5 * total) return f.size_m;
  }
  return fragments.back().size_m;
}

}  // namespace

StudyRun read_study_run(const std::string& path) {
  StudyRun r;
  {
    const RunFileReader f(path);
    r.status = f.text("/meta", "status");
    r.wall_seconds = f.number_if("/meta", "wall_seconds").value_or(0.0);
    r.steps = f.number_if("/meta", "steps").value_or(0.0);
    if (f.has_dataset("/bonds/failure_mode")) {
      const auto mode = f.ints("/bonds/failure_mode");
      if (!mode.empty())
        r.broken_fraction =
            static_cast<double>(std::count_if(mode.begin(), mode.end(), [](std::int64_t m) { return m != 0; })) /
            static_cast<double>(mode.size());
    }
    if (f.has_dataset("/series/energy_balance_error")) {
      const auto e = f.doubles("/series/energy_balance_error");
      if (!e.empty()) r.balance_error = e.back();
    }
  }
  try {
    const RunSummary s = read_run_summary(path);
    r.strength_Pa = s.strength_Pa;
    r.strain_at_peak = s.strain_at_peak;
    r.E_Pa = s.E_Pa;
    if (s.loading == "shpb") r.plateau_rate_per_s = s.rate_per_s;
  } catch (const InputError&) {
    // A run stopped before its loading finished has no strength: the row says so by its status.
  }
  const auto snaps = snapshot_names(path);
  if (std::find(snaps.begin(), snaps.end(), "end") != snaps.end())
    r.x50_m = mass_median_size(find_fragments(read_fragment_input(path, "end")));
  return r;
}

}  // namespace kolsky
