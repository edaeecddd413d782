#include "pipeline.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace kolsky {

void Pipeline::add(Stage s) {
  // Keep hook order; stages of one hook run in the order they were added.
  auto it = std::find_if(stages_.begin(), stages_.end(),
                         [&](const Stage& t) { return static_cast<int>(t.hook) > static_cast<int>(s.hook); });
  stages_.insert(it, std::move(s));
}

void Pipeline::add_ahead(Stage s) {
  auto it = std::find_if(stages_.begin(), stages_.end(),
                         [&](const Stage& t) { return static_cast<int>(t.hook) >= static_cast<int>(s.hook); });
  stages_.insert(it, std::move(s));
}

void Pipeline::run_step(std::int64_t step) {
  for (auto& s : stages_) {
    if (!s.runs_at(step)) continue;
    const auto t0 = std::chrono::steady_clock::now();
    s.run(step);
    s.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++s.calls;
  }
}

bool Pipeline::has(const std::string& name) const {
  return std::any_of(stages_.begin(), stages_.end(), [&](const Stage& s) { return s.name == name; });
}

bool Pipeline::runs_at(const std::string& name, std::int64_t step) const {
  return std::any_of(stages_.begin(), stages_.end(), [&](const Stage& s) { return s.name == name && s.runs_at(step); });
}

Stage* Pipeline::find(const std::string& name) {
  for (auto& s : stages_)
    if (s.name == name) return &s;
  return nullptr;
}

std::string Pipeline::explain() const {
  std::ostringstream o;
  o << "pipeline (" << stages_.size() << " stages, in step order):\n";
  int k = 1;
  for (const auto& s : stages_) {
    char head[96];
    std::snprintf(head, sizeof head, "  %2d. %-22s", k++, s.name.c_str());
    o << head << s.reason;
    if (s.every > 1) o << " [every " << s.every << " steps]";
    o << "\n";
  }
  if (!skipped_.empty()) {
    o << "not in the pipeline (the scene does not call for them):\n";
    for (const auto& [name, why] : skipped_) {
      char head[96];
      std::snprintf(head, sizeof head, "      %-22s", name.c_str());
      o << head << why << "\n";
    }
  }
  return o.str();
}

std::string Pipeline::timing_table(double wall_seconds) const {
  std::ostringstream o;
  double total = 0.0;
  for (const auto& s : stages_) total += s.seconds;
  o << "time per stage:\n";
  for (const auto& s : stages_) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-22s %9.3f s  %5.1f %%  (%lld calls)\n", s.name.c_str(), s.seconds,
                  total > 0 ? 100.0 * s.seconds / total : 0.0, static_cast<long long>(s.calls));
    o << line;
  }
  char tail[128];
  std::snprintf(tail, sizeof tail, "  %-22s %9.3f s  (wall clock %.3f s)\n", "all stages", total, wall_seconds);
  o << tail;
  return o.str();
}

}  // namespace kolsky
