#include "study_run.hpp"

#include <algorithm>
#include <cmath>

#include "fragment_input.hpp"
#include "fragments.hpp"
#include "io/run_file_reader.hpp"
#include "run/run_summary.hpp"
#include "io/scene_reader.hpp"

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
    if (s.rate_measured) r.plateau_rate_per_s = s.rate_per_s;
    r.wave_dominated = s.E_apparent;
  } catch (const InputError&) {
    // A run stopped before its loading finished has no strength: the row says so by its status.
  }
  const auto snaps = snapshot_names(path);
  if (std::find(snaps.begin(), snaps.end(), "end") != snaps.end())
    r.x50_m = mass_median_size(find_fragments(read_fragment_input(path, "end")));
  return r;
}

namespace {

struct MeanVar {
  double mean = 0.0, var = 0.0;
  std::size_t n = 0;
};

MeanVar mean_var(const std::vector<StudyRun>& runs, std::optional<double> StudyRun::*field) {
  MeanVar m;
  for (const auto& r : runs)
    if (r.*field && std::isfinite(*(r.*field))) {
      m.mean += *(r.*field);
      ++m.n;
    }
  if (m.n == 0) return m;
  m.mean /= static_cast<double>(m.n);
  for (const auto& r : runs)
    if (r.*field && std::isfinite(*(r.*field))) m.var += (*(r.*field) - m.mean) * (*(r.*field) - m.mean);
  if (m.n > 1) m.var /= static_cast<double>(m.n - 1);
  return m;
}

}  // namespace

StudyRun mean_of(const std::vector<StudyRun>& runs) {
  StudyRun m;
  if (runs.empty()) {
    m.status = "not run";
    return m;
  }
  m.status = "completed";
  for (const auto& r : runs)
    if (r.status != "completed") {
      m.status = r.status;
      break;
    }
  for (const auto& r : runs) {
    m.wall_seconds += r.wall_seconds / static_cast<double>(runs.size());
    m.steps += r.steps / static_cast<double>(runs.size());
    m.wave_dominated = m.wave_dominated || r.wave_dominated;
  }
  m.seeds = static_cast<int>(runs.size());
  for (auto field : {&StudyRun::strength_Pa, &StudyRun::strain_at_peak, &StudyRun::E_Pa, &StudyRun::broken_fraction,
                     &StudyRun::x50_m, &StudyRun::plateau_rate_per_s, &StudyRun::balance_error, &StudyRun::dif}) {
    const auto mv = mean_var(runs, field);
    if (mv.n > 0) m.*field = mv.mean;
  }
  return m;
}

StudyError compare_means(const std::vector<StudyRun>& runs, const std::vector<StudyRun>& reference,
                         std::optional<double> StudyRun::*field) {
  StudyError e;
  const auto a = mean_var(runs, field), b = mean_var(reference, field);
  if (a.n == 0 || b.n == 0 || b.mean == 0.0) return e;
  e.error = std::abs(a.mean - b.mean) / std::abs(b.mean);
  // Paired by seed (run k of both is the same specimen): the spread of the differences is the
  // uncertainty of the setting's effect; the specimens' own scatter cancels.
  std::vector<double> d;
  for (std::size_t k = 0; k < runs.size() && k < reference.size(); ++k) {
    const auto& x = runs[k].*field;
    const auto& y = reference[k].*field;
    if (!x || !y || !std::isfinite(*x) || !std::isfinite(*y)) return e;  // unpaired: no standard error
    d.push_back((*x - *y) / std::abs(b.mean));
  }
  if (d.size() < 2 || d.size() != runs.size() || d.size() != reference.size()) return e;
  double mean = 0.0, var = 0.0;
  for (double v : d) mean += v / static_cast<double>(d.size());
  for (double v : d) var += (v - mean) * (v - mean) / static_cast<double>(d.size() - 1);
  e.standard_error = std::sqrt(var / static_cast<double>(d.size()));
  return e;
}

}  // namespace kolsky
