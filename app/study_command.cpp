#include "study_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

#include "accuracy_study.hpp"
#include "case_pool.hpp"
#include "csv_field.hpp"
#include "interrupt.hpp"
#include "report_command.hpp"
#include "run_file.hpp"
#include "scene_run.hpp"
#include "study_run.hpp"
#include "sweep_plan.hpp"

#ifndef KOLSKY_STUDY_SCRIPT
#error "KOLSKY_STUDY_SCRIPT must name analysis/report/kolsky_study.py"
#endif

namespace kolsky {

namespace {

namespace fs = std::filesystem;

template <int D>
double base_time_step(const ParsedScene& p) {
  SceneRun<D> run(p);
  return run.sim.dt_s;
}

StudyFacts read_facts(const ParsedScene& p) {
  const EngineScene& e = p.engine;
  StudyFacts f;
  f.loading = p.shpb ? "shpb" : p.platen ? "platen" : "";
  f.dimension = e.dimension;
  f.generated = e.particles.kind == "generate";
  f.r_min_m = e.particles.r_min_m;
  f.r_max_m = e.particles.r_max_m;
  f.depth_m = e.particles.depth_m;
  if (e.mesostructure) f.min_gap_m = e.mesostructure->min_gap_m;
  f.damping_alpha = e.damping_alpha;
  f.safety_factor = e.time_step.safety_factor;
  f.fixed_step = e.time_step.fixed_s.has_value() || e.time_step_rule == "paper";
  if (p.platen) f.platen_rate_per_s = p.platen->strain_rate_per_s;
  f.sample_every_given = e.sample_every.has_value();
  f.samples = static_cast<long>(e.samples);
  if (p.shpb) {
    f.bar_max_cell_m = p.shpb->max_cell_m;
    f.bar_wave_speed_m_s = p.shpb->bar.wave_speed();
  }
  return f;
}

// The quantities a recommendation is judged on.
constexpr const char* kJudged[] = {"f_c", "strain_at_f_c", "E", "dif", "plateau_rate"};

struct Row {
  std::string rate;  // label of the rate ("shpb" for an SHPB scene)
  const Knob* knob = nullptr;
  const KnobValue* value = nullptr;
  std::vector<std::size_t> case_index;  // one per seed
  std::vector<StudyRun> runs;           // one per seed
  StudyRun run;                         // their mean
  std::map<std::string, std::optional<double>> error, standard_error;  // by quantity name
};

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
std::string recommend(const std::vector<const Row*>& rows, const std::map<std::string, double>& noise) {
  const Row* ref = nullptr;
  for (const auto* r : rows)
    if (r->value->reference) ref = r;
  if (!ref || ref->run.status != "completed") return "no completed reference run";
  auto tolerance = [&](const char* q) {
    const auto it = noise.find(q);
    return std::max(0.01, it == noise.end() ? 0.0 : it->second);
  };
  const Row* best = ref;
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

int study_command(const StudyOptions& o) {
  try {
    const ParsedScene base = parse_scene(o.scene_path, o.overrides);
    StudyFacts facts = read_facts(base);
    if (facts.loading.empty()) throw InputError(o.scene_path + ": the study needs a [platen] or [shpb] scene");
    if (!o.rates.empty() && facts.loading != "platen")
      throw InputError("--rates: " + o.scene_path + " is an SHPB scene; its rate is the striker's (vary shpb.striker.velocity)");
    // The knobs, and every case they need (one per distinct set of overrides, per rate). Names and
    // ladders are checked before the specimen is built for the base step (which the dt knob needs).
    std::vector<Knob> knobs;
    try {
      default_knobs(facts, o.knobs);
      for (const auto& v : o.vary) knob_from_vary(v, facts);
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
    facts.stable_dt_s = base.engine.dimension == 2 ? base_time_step<2>(base) : base_time_step<3>(base);
    try {
      if (!o.knobs.empty() || o.vary.empty()) knobs = default_knobs(facts, o.knobs);
      for (const auto& v : o.vary) knobs.push_back(knob_from_vary(v, facts));
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
    // With several seeds the standard error is the yardstick; the round-off floor only if asked for.
    if (o.seeds > 1 && std::find(o.knobs.begin(), o.knobs.end(), "noise") == o.knobs.end())
      knobs.erase(std::remove_if(knobs.begin(), knobs.end(), [](const Knob& k) { return k.name == "noise"; }), knobs.end());
    std::vector<std::pair<std::string, std::string>> rates;  // (label, override or "")
    if (o.rates.empty()) {
      char b[32];
      std::snprintf(b, sizeof b, "%g", facts.platen_rate_per_s);
      rates.push_back({facts.loading == "platen" ? b : "shpb", ""});
    }
    for (const auto& r : o.rates) {
      const auto v = parse_quantity(r, Unit::rate);
      if (!v || *v <= 0.0) throw InputError("--rates: \"" + r + "\" is not a strain rate > 0 (e.g. 100 or \"100 1/s\")");
      char b[32];
      std::snprintf(b, sizeof b, "%g", *v);
      rates.push_back({b, std::string("platen.strain_rate=") + b + " 1/s"});
    }
    const std::string out = o.output_dir.empty() ? "out/study-" + fs::path(o.scene_path).stem().string() : o.output_dir;
    std::vector<SweepCase> cases;
    std::map<std::string, std::size_t> by_overrides;
    std::vector<Row> rows;
    const int seeds = std::max(1, o.seeds);
    auto overrides_of = [&](const std::string& rate_override, const KnobValue& v, int seed) {
      std::vector<std::string> ov = o.overrides;
      if (!rate_override.empty()) ov.push_back(rate_override);
      ov.insert(ov.end(), v.overrides.begin(), v.overrides.end());
      if (seed > 0) ov.push_back("seed=" + std::to_string(base.engine.seed + static_cast<std::uint64_t>(seed)));
      return ov;
    };
    for (const auto& [rate, rate_override] : rates)
      for (auto& k : knobs)
        for (auto it = k.values.begin(); it != k.values.end();) {
          bool refused = false;
          for (int seed = 0; seed < seeds && !refused; ++seed) {
            const auto ov = overrides_of(rate_override, *it, seed);
            const std::string key = join_overrides(ov);
            if (by_overrides.count(key)) continue;
            try {
              parse_scene(o.scene_path, ov);
            } catch (const InputError& e) {
              // A ladder value the scene cannot take (e.g. spheres too big for the box) is left out.
              if (it->reference) throw InputError("the reference " + k.name + " = " + it->label + " is refused: " + e.what());
              k.note += (k.note.empty() ? "" : "; ") + std::string("value ") + it->label + " refused: " + e.what();
              refused = true;
              break;
            }
            SweepCase c;
            c.name = file_safe("r" + rate + "__" + (it->overrides.empty() ? std::string("base") : k.name + "-" + it->label) +
                               (seed > 0 ? "__seed+" + std::to_string(seed) : ""));
            c.scene = o.scene_path;
            c.overrides = ov;
            by_overrides.emplace(key, cases.size());
            cases.push_back(c);
          }
          if (refused) it = k.values.erase(it);
          else ++it;
        }
    // Rows after all erasures, so that the pointers into the knobs stay valid.
    for (const auto& [rate, rate_override] : rates)
      for (const auto& k : knobs)
        for (const auto& v : k.values) {
          Row r;
          r.rate = rate;
          r.knob = &k;
          r.value = &v;
          for (int seed = 0; seed < seeds; ++seed)
            r.case_index.push_back(by_overrides.at(join_overrides(overrides_of(rate_override, v, seed))));
          rows.push_back(r);
        }

    install_interrupt_handlers();
    fs::create_directories(out);
    std::cout << "study accuracy " << o.scene_path << ": " << knobs.size() << " knobs x " << rates.size() << " rate(s), "
              << seeds << " seed(s), " << cases.size() << " runs, " << o.parallel_runs << " at once x " << o.threads_per_run << " thread(s); output "
              << out << "\n"
              << std::flush;
    std::vector<const SweepCase*> todo;
    for (const auto& c : cases) todo.push_back(&c);
    PoolOptions pool;
    pool.cases_dir = out + "/cases";
    pool.parallel = o.parallel_runs;
    pool.threads_per_run = o.threads_per_run;
    pool.program = o.program;
    run_case_pool(todo, pool);

    // Results, DIF against the slowest rate with the same knob value, errors against each knob's reference.
    std::vector<StudyRun> results(cases.size());
    for (std::size_t c = 0; c < cases.size(); ++c) {
      const std::string h5 = case_dir(pool.cases_dir, cases[c]) + "/run.h5";
      results[c].status = "not run";
      if (fs::exists(h5)) {
        try {
          results[c] = read_study_run(h5);
        } catch (const InputError& e) {
          results[c].status = std::string("unreadable: ") + e.what();
        }
      }
    }
    for (auto& r : rows)
      for (auto c : r.case_index) r.runs.push_back(results[c]);
    // DIF per seed against the first (slowest) rate's run with the same knob value and seed.
    if (rates.size() > 1)
      for (auto& r : rows)
        for (const auto& s : rows)
          if (s.rate == rates.front().first && r.rate != s.rate && s.knob == r.knob && s.value == r.value)
            for (std::size_t k = 0; k < r.runs.size(); ++k)
              if (r.runs[k].strength_Pa && s.runs[k].strength_Pa && s.runs[k].status == "completed")
                r.runs[k].dif = *r.runs[k].strength_Pa / *s.runs[k].strength_Pa;
    for (auto& r : rows) r.run = mean_of(r.runs);
    for (auto& r : rows) {
      const Row* ref = nullptr;
      for (const auto& s : rows)
        if (s.rate == r.rate && s.knob == r.knob && s.value->reference) ref = &s;
      const bool both = ref && r.run.status == "completed" && ref->run.status == "completed";
      for (const auto& q : study_quantities()) {
        const auto e = both ? compare_means(r.runs, ref->runs, q.field) : StudyError{};
        r.error[q.name] = e.error;
        r.standard_error[q.name] = e.standard_error;
      }
    }

    // Tables.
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
                  facts.loading == "platen" ? " 1/s" : "", seeds > 1 ? ", +- the standard error over the seeds" : "", "knob",
                  "value", "wall[s]", "steps", "f_c[MPa]", "f_c", "eps at f_c", "E", "DIF",
                  facts.loading == "shpb" ? "rate" : "broken");
      // The noise floor of each quantity: the largest difference of the perturbed runs from the base.
      std::map<std::string, double> noise;
      for (const auto& r : rows)
        if (r.rate == rate && r.knob->name == "noise" && !r.value->reference)
          for (const auto& [q, e] : r.error)
            if (e) noise[q] = std::max(noise[q], *e);
      for (const auto& k : knobs) {
        std::vector<const Row*> mine;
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
                      pct(facts.loading == "shpb" ? "plateau_rate" : "broken_fraction").c_str(),
                      r->run.status == "completed" ? "" : ("  " + r->run.status).c_str());
        }
        if (!k.note.empty()) std::printf("%-13s note: %s\n", k.name.c_str(), k.note.c_str());
        if (k.name == "noise" || mine.empty()) continue;
        const std::string line = "rate " + rate + ": " + k.name + ": cheapest within max(1 %, noise floor) of the " +
                                 "reference on f_c, strain at f_c, E, DIF and plateau rate: " + recommend(mine, noise);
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

    std::fflush(stdout);
    if (o.figures) {
      const std::string python = find_figure_python();
      if (python.empty()) {
        std::cerr << "kolsky study: the figures need Debian's python3-matplotlib (apt-get install python3-matplotlib)\n";
      } else {
        const std::string cmd = python + " '" + std::string(KOLSKY_STUDY_SCRIPT) + "' '" + out + "/study.csv' '" +
                                fs::path(o.scene_path).stem().string() + "'";
        if (std::system(cmd.c_str()) != 0) std::cerr << "kolsky study: drawing the figures failed (" << cmd << ")\n";
      }
    }
    return interrupt_signal().load() || unfinished > 0 ? 3 : 0;
  } catch (const InputError& e) {
    std::cerr << "kolsky: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace kolsky
