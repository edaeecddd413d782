#pragma once
// The step pipeline: a list of stages assembled from what the scene needs (as LAMMPS' fixes declare theirs).
// Each stage names the point of the step it hooks into and why it is there, so `kolsky run --explain`
// can print the list, and each is timed so the end of a run can say where the time went.
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "number_text.hpp"

namespace kolsky {

enum class Hook { neighbours, forces, after_forces, damping, sample, integrate, after_integrate };

using StageRun = std::function<void(std::int64_t step)>;

struct Stage {
  std::string name;
  std::string reason;
  Hook hook = Hook::forces;
  StageRun run;
  std::int64_t every = 1;  // runs on steps that are multiples of this
  bool runs_at(std::int64_t step) const { return every <= 1 || step % every == 0; }
  double seconds = 0.0;
  std::int64_t calls = 0;
};

class Pipeline {
 public:
  void add(Stage s);
  // As add, but ahead of the stages already in its hook (one whose results they read).
  void add_ahead(Stage s);
  // Records an effect the scene does not call for, and why, for --explain.
  void skip(const std::string& name, const std::string& reason) { skipped_.push_back({name, reason}); }
  void run_step(std::int64_t step);
  const std::vector<Stage>& stages() const { return stages_; }
  bool has(const std::string& name) const;
  // Whether the stage of that name runs at `step` (false if there is none).
  bool runs_at(const std::string& name, std::int64_t step) const;
  Stage* find(const std::string& name);
  std::string explain() const;
  std::string timing_table(double wall_seconds) const;

 private:
  std::vector<Stage> stages_;
  std::vector<std::pair<std::string, std::string>> skipped_;
};

}  // namespace kolsky
