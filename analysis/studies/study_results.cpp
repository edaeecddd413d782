#include "study_results.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "io/csv_field.hpp"
#include "io/run_file.hpp"

namespace kolsky {

namespace {

// The quantities a recommendation is judged on.
constexpr const char* kJudged[] = {"f_c", "strain_at_f_c", "E", "dif", "plateau_rate"};

std::string fmt(const std::optional<double>& v, double scale = 1.0) {
  if (!v) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", *v * scale);
  return b;
}

// The cheapest value of a knob whose errors on f_c, strain at f_c, E, DIF and the plateau rate each
// stay within max(1 %, the noise floor of that quantity, twice its standard error over the seeds):
// what the study recommends. E is not judged where the reference is wave dominated (the secant is
// then the impact, not a modulus).
std::string recommend(const std::vector<const StudyRow*>& rows, const std::map<std::string, double>& noise) {
  const StudyRow* ref = nullptr;
  for (const auto* r : rows)
    if (r->value->reference) ref = r;
  if (!ref || ref->run.status != "completed") return "no completed reference run";
  auto tolerance = [&](const char* q) {
    const auto it = noise.find(q);
    return std::max(0.01, it == noise.end() ? 0.0 : it->second);
  };
  const StudyRow* best = ref;
  for (const auto* r : rows) {
    if (r->run.status != "completed") continue;
    bool ok = true;
    for (const char* q : kJudged) {
      if (std::string(q) == "E" && ref->run.wave_dominated) continue;
      const auto it = r->error.find(q);
      const auto se = r->standard_error.at(q).value_or(0.0);
      if (it != r->error.end() && it->second && *it->second > std::max(tolerance(q), 2.0 * se)) ok = false;
    }
    if (ok && r->run.wall_seconds < best->run.wall_seconds) best = r;
  }
  std::ostringstream o;
  o.precision(3);
  if (best == ref) {
    o << "the reference " << ref->value->label << " itself (" << ref->run.wall_seconds << " s): no cheaper value is within";
  } else {
    double fc_pct = 0.0;
    if (const auto it = best->error.find("f_c"); it != best->error.end() && it->second) fc_pct = *it->second * 100.0;
    o << best->value->label << " (" << best->run.wall_seconds << " s, "
      << ref->run.wall_seconds / std::max(best->run.wall_seconds, 1e-9) << " x less than the reference "
      << ref->value->label << "; f_c error " << fc_pct << " %)";
  }
  return o.str();
}

}  // namespace

int write_study_results(const std::vector<StudyRow>& rows, const std::vector<SweepCase>& cases,
                        const std::vector<Knob>& knobs, const std::vector<std::pair<std::string, std::string>>& rates,
                        bool rate_measured, int seeds, const StudyOptions& o, const std::string& out) {
  std::ofstream csv(out + "/study.csv");
  csv << "rate_per_s,knob,value,reference,case,seeds,status,wall_seconds,steps,balance_error,wave_dominated";
  for (const auto& q : study_quantities())
    csv << "," << q.name << (q.unit[0] ? std::string("_") + q.unit : "") << ",error_" << q.name << ",se_" << q.name;
  csv << ",overrides\n";
  int unfinished = 0;
  for (const auto& r : rows) {
    unfinished += r.run.status != "completed";
    csv << r.rate << "," << csv_field(r.knob->name) << "," << csv_field(r.value->label) << "," << r.value->reference << ","
        << cases[r.case_index.front()].name << "," << r.run.seeds << "," << csv_field(r.run.status) << ","
        << r.run.wall_seconds << "," << r.run.steps << "," << fmt(r.run.balance_error) << "," << r.run.wave_dominated;
    for (const auto& q : study_quantities())
      csv << "," << fmt(r.run.*q.field, q.scale) << "," << fmt(r.error.at(q.name)) << "," << fmt(r.standard_error.at(q.name));
    csv << "," << csv_field(join_overrides(r.value->overrides)) << "\n";
  }
  csv.close();
  if (!csv) throw std::runtime_error("cannot write " + out + "/study.csv");
  {
    RunFile h5;
    h5.create_tables(out + "/study.h5", "accuracy study");
    h5.set_text_attribute("/meta", "scene", o.scene_path);
    h5.set_text_attribute("/meta", "overrides", join_overrides(o.overrides));
    h5.set_number_attribute("/meta", "seeds", seeds);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<std::string> rate, knob, value, status;
    std::vector<double> ref, wall, steps, balance;
    std::map<std::string, std::vector<double>> val, err, se;
    for (const auto& r : rows) {
      rate.push_back(r.rate);
      knob.push_back(r.knob->name);
      value.push_back(r.value->label);
      status.push_back(r.run.status);
      ref.push_back(r.value->reference);
      wall.push_back(r.run.wall_seconds);
      steps.push_back(r.run.steps);
      balance.push_back(r.run.balance_error.value_or(nan));
      for (const auto& q : study_quantities()) {
        val[q.name].push_back((r.run.*q.field).value_or(nan));
        err[q.name].push_back(r.error.at(q.name).value_or(nan));
        se[q.name].push_back(r.standard_error.at(q.name).value_or(nan));
      }
    }
    h5.write_strings("/rows/rate", rate);
    h5.write_strings("/rows/knob", knob);
    h5.write_strings("/rows/value", value);
    h5.write_strings("/rows/status", status);
    h5.write_doubles("/rows/reference", ref, 1, "");
    h5.write_doubles("/rows/wall_seconds", wall, 1, "s");
    h5.write_doubles("/rows/steps", steps, 1, "");
    h5.write_doubles("/rows/balance_error", balance, 1, "");
    for (const auto& q : study_quantities()) {
      h5.write_doubles(std::string("/rows/") + q.name, val[q.name], 1, "SI");
      h5.write_doubles(std::string("/rows/error_") + q.name, err[q.name], 1, "");
      h5.write_doubles(std::string("/rows/se_") + q.name, se[q.name], 1, "");
    }
    h5.close();
  }

  // Console table and recommendations.
  std::ofstream rec(out + "/recommendations.txt");
  for (const auto& [rate, unused] : rates) {
    (void)unused;
    std::printf("\nrate %s%s (errors in %%%s)\n%-13s %-8s %9s %10s %9s %11s %11s %11s %11s %11s\n", rate.c_str(),
                rate_measured ? "" : " 1/s", seeds > 1 ? ", +- the standard error over the seeds" : "", "knob",
                "value", "wall[s]", "steps", "f_c[MPa]", "f_c", "eps at f_c", "E", "DIF",
                rate_measured ? "rate" : "broken");
    // The noise floor of each quantity: the largest difference of the perturbed runs from the base.
    std::map<std::string, double> noise;
    for (const auto& r : rows)
      if (r.rate == rate && r.knob->name == "noise" && !r.value->reference)
        for (const auto& [q, e] : r.error)
          if (e) noise[q] = std::max(noise[q], *e);
    for (const auto& k : knobs) {
      std::vector<const StudyRow*> mine;
      for (const auto& r : rows)
        if (r.rate == rate && r.knob == &k) mine.push_back(&r);
      for (const auto* r : mine) {
        auto pct = [&](const char* q) {
          const auto e = r->error.at(q);
          if (!e) {
            bool has = false;
            for (const auto& sq : study_quantities())
              if (std::string(sq.name) == q) has = (r->run.*sq.field).has_value();
            return std::string(r->value->reference && has ? "ref" : "-");
          }
          char b[48];
          const auto se = r->standard_error.at(q);
          if (se && !r->value->reference) std::snprintf(b, sizeof b, "%.2g+-%.1g", *e * 100.0, *se * 100.0);
          else std::snprintf(b, sizeof b, "%.3g", *e * 100.0);
          return std::string(b);
        };
        std::printf("%-13s %-8s %9.3g %10.0f %9s %11s %11s %11s %11s %11s%s\n", k.name.c_str(), r->value->label.c_str(),
                    r->run.wall_seconds, r->run.steps, fmt(r->run.strength_Pa, 1e-6).c_str(), pct("f_c").c_str(),
                    pct("strain_at_f_c").c_str(), pct("E").c_str(), pct("dif").c_str(),
                    pct(rate_measured ? "plateau_rate" : "broken_fraction").c_str(),
                    r->run.status == "completed" ? "" : ("  " + r->run.status).c_str());
      }
      if (!k.note.empty()) std::printf("%-13s note: %s\n", k.name.c_str(), k.note.c_str());
      if (k.name == "noise" || mine.empty()) continue;
      const std::string line = "rate " + rate + ": " + k.name + ": cheapest within max(1 %, noise, 2 standard errors) of "
                               "the reference on f_c, strain at f_c, E, DIF and plateau rate: " + recommend(mine, noise);
      rec << line << "\n";
      std::printf("  -> %s\n", line.c_str());
    }
    if (!noise.empty()) {
      std::ostringstream n;
      n << "rate " << rate << ": noise floor (steps 1-3 ppm longer):";
      for (const char* q : kJudged)
        if (noise.count(q)) n << " " << q << " " << fmt(noise.at(q) * 100.0) << " %";
      if (noise.count("broken_fraction")) n << " broken_fraction " << fmt(noise.at("broken_fraction") * 100.0) << " %";
      rec << n.str() << "\n";
      std::printf("  %s\n", n.str().c_str());
    }
  }
  rec.close();
  std::printf("\ntables: %s/study.csv, %s/study.h5; recommendations: %s/recommendations.txt\n", out.c_str(), out.c_str(),
              out.c_str());
  return unfinished;
}

}  // namespace kolsky
