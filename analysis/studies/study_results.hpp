#pragma once
// The results of `kolsky study accuracy` (study_command.cpp): one row per rate, knob and value, and
// what is written of them: study.csv, study.h5, the console table and recommendations.txt.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "accuracy_study.hpp"
#include "study_command.hpp"
#include "study_run.hpp"
#include "sweep_plan.hpp"

namespace kolsky {

struct StudyRow {
  std::string rate;  // the prescribed rate's label, or the test's name where the loading measures its rate
  const Knob* knob = nullptr;
  const KnobValue* value = nullptr;
  std::vector<std::size_t> case_index;  // one per seed
  std::vector<StudyRun> runs;           // one per seed
  StudyRun run;                         // their mean
  std::map<std::string, std::optional<double>> error, standard_error;  // by quantity name
};

// Writes the tables and the recommendations, prints the console table; returns the number of rows
// whose runs did not all complete. rate_measured: the loading measures its rate (a column of its own).
int write_study_results(const std::vector<StudyRow>& rows, const std::vector<SweepCase>& cases,
                        const std::vector<Knob>& knobs, const std::vector<std::pair<std::string, std::string>>& rates,
                        bool rate_measured, int seeds, const StudyOptions& options, const std::string& out);

}  // namespace kolsky
