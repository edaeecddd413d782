#include "accuracy_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

#include "io/scene_reader.hpp"

namespace kolsky {

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string metres(double v) { return num(v) + " m"; }

// A ladder of numbers with the base value added; `finest_smallest` orders it coarse to fine.
std::vector<double> ladder(std::vector<double> v, double base, bool finest_smallest) {
  if (std::none_of(v.begin(), v.end(), [&](double x) { return std::abs(x - base) <= 1e-12 * std::abs(base); }))
    v.push_back(base);
  std::sort(v.begin(), v.end());
  if (finest_smallest) std::reverse(v.begin(), v.end());
  return v;
}

bool same(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

// Values of one numeric key: the base value is the base run (no override); the finest is the reference.
Knob numeric_knob(const std::string& name, const std::string& what, const std::string& key,
                  const std::vector<double>& values, double base, bool finest_smallest,
                  const std::function<std::string(double)>& text = num) {
  Knob k{name, what, {}, ""};
  const auto v = ladder(values, base, finest_smallest);
  for (std::size_t i = 0; i < v.size(); ++i) {
    KnobValue kv{num(v[i]), {}, i + 1 == v.size()};
    if (!same(v[i], base)) kv.overrides.push_back(key + "=" + text(v[i]));
    k.values.push_back(kv);
  }
  return k;
}

std::vector<std::string> resolution_overrides(double factor, const StudyFacts& f) {
  std::vector<std::string> o = {"particles.generate.r_min=" + metres(factor * f.r_min_m),
                                "particles.generate.r_max=" + metres(factor * f.r_max_m)};
  // The same mesostructure: its min_gap defaults to r_max, so it is pinned to the base's value.
  if (f.min_gap_m) o.push_back("mesostructure.min_gap=" + metres(*f.min_gap_m));
  // A depth given in the scene scales with the spheres (the default, the mean diameter, does so itself).
  if (f.depth_m) o.push_back("particles.depth=" + metres(factor * *f.depth_m));
  return o;
}

Knob dt_knob(const StudyFacts& f) {
  if (f.fixed_step) return {"dt", "time-step safety factor", {}, "the scene fixes the step (time_step.fixed or rule = \"paper\")"};
  Knob k = numeric_knob("dt", "time-step safety factor s (dt = s x the stability limit)", "time_step.safety_factor",
                   {0.9, 0.5, 0.2, 0.1}, f.safety_factor, true);
  if (f.prescribed_rate_per_s && *f.prescribed_rate_per_s > 0.0 && f.stable_dt_s > 0.0) {
    const double paper = 1e-8 / *f.prescribed_rate_per_s;
    const double limit = f.stable_dt_s / f.safety_factor;
    const double more_steps = f.stable_dt_s / paper;
    if (paper > limit) {
      k.note = "the paper's dt = 1e-8 s / rate (" + num(paper) + " s) is above the stability limit " + num(limit) + " s";
    } else if (more_steps > 20.0) {
      k.note = "the paper's dt = 1e-8 s / rate would take " + num(more_steps) +
               " x the base run's steps; add it with --vary time_step.rule=paper";
    } else {
      // Between the coarse values and the reference, by its step.
      KnobValue p{"paper", {"time_step.rule=paper"}, false};
      const double s_equiv = paper / limit;
      auto at = k.values.begin();
      while (at + 1 < k.values.end() && std::stod(at->label) > s_equiv) ++at;
      k.values.insert(at, p);
    }
  }
  return k;
}

}  // namespace

std::vector<Knob> default_knobs(const StudyFacts& f, const std::vector<std::string>& only) {
  std::vector<std::string> names = {"dt", "resolution", "damping", "skin"};
  for (const auto& k : f.loading_knobs) names.push_back(k.name);
  names.push_back("samples");
  names.push_back("noise");
  for (const auto& n : only)
    if (std::find(names.begin(), names.end(), n) == names.end()) {
      std::string list;
      for (const auto& m : names) list += (list.empty() ? "" : ", ") + m;
      throw std::invalid_argument("unknown knob \"" + n + "\"; the knobs of this scene are " + list);
    }
  auto wanted = [&](const std::string& n) { return only.empty() || std::find(only.begin(), only.end(), n) != only.end(); };
  std::vector<Knob> k;
  if (wanted("dt")) k.push_back(dt_knob(f));
  if (wanted("resolution")) {
    Knob r{"resolution", "sphere radii x factor (the same mesostructure)", {}, ""};
    if (!f.generated) {
      r.note = "the particles are imported: their size is the file's";
    } else {
      const std::vector<double> factors = {2.0, 1.5, 1.0, 0.7};
      for (std::size_t i = 0; i < factors.size(); ++i)
        r.values.push_back({num(factors[i]), factors[i] == 1.0 ? std::vector<std::string>{} : resolution_overrides(factors[i], f),
                            i + 1 == factors.size()});
    }
    k.push_back(r);
  }
  if (wanted("damping"))
    k.push_back(numeric_knob("damping", "Cundall damping alpha_d (eq. 7)", "damping.alpha", {0.2, 0.1, 0.05, 0.02, 0.0},
                             f.damping_alpha, true));
  if (wanted("skin")) {
    const double mean_r = 0.5 * (f.r_min_m + f.r_max_m);
    const auto skin_text = [mean_r](double m) { return metres(m * mean_r); };
    if (mean_r > 0.0 && f.dimension == 3 && f.skin_m <= 0.0) {
      // The base run's skin is the engine's choice (engine/skin_rule.hpp): the fixed skins beside it.
      Knob skin{"skin", "neighbour skin / mean radius (auto: chosen at every rebuild)", {{"auto", {}, false}}, ""};
      for (const double v : {1.0, 0.6, 0.3, 0.1}) skin.values.push_back({num(v), {"neighbours.skin=" + skin_text(v)}, v == 0.1});
      k.push_back(skin);
    } else if (mean_r > 0.0)
      k.push_back(numeric_knob("skin", "neighbour skin / mean radius", "neighbours.skin", {1.0, 0.6, 0.3, 0.1},
                               f.skin_m > 0.0 ? f.skin_m / mean_r : 0.3, true, skin_text));
    else
      k.push_back({"skin", "neighbour skin / mean radius", {}, "imported particles: mean radius unknown before the run"});
  }
  for (const auto& own : f.loading_knobs)
    if (wanted(own.name)) k.push_back(own);
  if (wanted("samples")) {
    if (f.sample_every_given)
      k.push_back({"samples", "series rows", {}, "the scene fixes output.sample_every"});
    else
      k.push_back(numeric_knob("samples", "series rows (output.samples)", "output.samples", {200, 500, 2000, 10000},
                               static_cast<double>(f.samples), false));
  }
  if (wanted("noise")) {
    Knob n{"noise",
           "noise floor: the base run against steps 1, 2 and 3 ppm longer (round-off amplified by the specimen: a peak "
           "is a near-tie between cracks); the floor is the largest of the three differences",
           {}, ""};
    if (f.fixed_step) {
      n.note = "the scene fixes the step";
    } else {
      for (int ppm = 1; ppm <= 3; ++ppm) {
        char s[40];
        std::snprintf(s, sizeof s, "%.17g", f.safety_factor * (1.0 + 1e-6 * ppm));
        n.values.push_back({"+" + std::to_string(ppm) + " ppm", {std::string("time_step.safety_factor=") + s}, false});
      }
      n.values.push_back({"base", {}, true});
    }
    k.push_back(n);
  }
  return k;
}

std::pair<std::string, std::vector<std::string>> split_vary(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 >= spec.size())
    throw std::invalid_argument("--vary \"" + spec + "\": expected KEY=v1,v2,... (e.g. damping.alpha=0,0.05,0.1)");
  std::string key = spec.substr(0, eq);
  std::vector<std::string> values;
  std::string cur;
  bool quoted = false;
  for (char c : spec.substr(eq + 1)) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) {
      values.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  values.push_back(cur);
  for (auto& v : values) {
    while (!v.empty() && v.front() == ' ') v.erase(v.begin());
    while (!v.empty() && v.back() == ' ') v.pop_back();
    if (v.empty()) throw std::invalid_argument("--vary \"" + spec + "\": an empty value");
  }
  if (values.size() < 2) throw std::invalid_argument("--vary \"" + spec + "\": give at least two values");
  return {key, values};
}

Knob knob_from_vary(const std::string& spec, const StudyFacts& f) {
  const auto [key, texts] = split_vary(spec);
  // The engine's keys with a known reference, then the loading's.
  std::vector<VaryKey> known = {{"time_step.safety_factor", Unit::none, true, {}}, {"damping.alpha", Unit::none, true, {}},
                                {"neighbours.skin", Unit::length, true, {}},       {"resolution", Unit::none, true, {}},
                                {"output.samples", Unit::none, false, {}}};
  known.insert(known.end(), f.loading_vary_keys.begin(), f.loading_vary_keys.end());
  const VaryKey* k = nullptr;
  for (const auto& c : known)
    if (key == c.key) k = &c;
  if (key == "resolution" && !f.generated)
    throw std::invalid_argument("--vary resolution: the scene imports its particles; their size is the file's");
  Knob out{key, k ? "" : "the first value is the reference", {}, ""};
  std::vector<std::pair<double, std::string>> order;  // (value, text) for the known keys
  for (const auto& t : texts) {
    double v = 0.0;
    if (k) {
      const auto q = parse_quantity(t, k->unit);
      if (!q) throw std::invalid_argument("--vary " + key + ": \"" + t + "\" is not a " + (k->unit == Unit::length ? "length" : "number"));
      v = *q;
    }
    order.push_back({v, t});
  }
  if (k)
    std::stable_sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
      return k->finest_smallest ? a.first > b.first : a.first < b.first;  // coarse first, finest last
    });
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto& [v, t] = order[i];
    KnobValue kv{t, {}, k ? i + 1 == order.size() : i == 0};
    if (key == "resolution") {
      if (v != 1.0) kv.overrides = resolution_overrides(v, f);
    } else if (k && k->overrides) {
      kv.overrides = k->overrides(v, t);
    } else {
      kv.overrides = {key + "=" + t};
    }
    out.values.push_back(kv);
  }
  return out;
}

}  // namespace kolsky
