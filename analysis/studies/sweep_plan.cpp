#include "sweep_plan.hpp"

#include <filesystem>
#include <set>

#include "io/scene_reader.hpp"

namespace kolsky {

std::string file_safe(const std::string& text) {
  std::string s;
  for (char c : text) s += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_';
  return s;
}

namespace {

std::string resolve(const std::string& sweep_path, const std::string& p) {
  const std::filesystem::path q(p);
  return q.is_absolute() ? p : (std::filesystem::path(sweep_path).parent_path() / q).lexically_normal().string();
}

// The value a case gives to a key, from its overrides ("" if it does not set it).
std::string value_of(const std::vector<std::string>& overrides, const std::string& key) {
  std::string v;
  for (const auto& o : overrides)
    if (o.compare(0, key.size() + 1, key + "=") == 0) v = o.substr(key.size() + 1);
  return v;
}

}  // namespace

SweepPlan read_sweep_plan(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": cannot open the sweep file");
  SceneReader r(path);
  SweepPlan p;
  p.path = path;
  const std::string base = r.has("sweep.base") ? resolve(path, r.text_value("sweep.base", {})) : "";
  p.output_dir = r.has("sweep.output") ? r.text_value("sweep.output", {})
                                       : (std::filesystem::path("out") / std::filesystem::path(path).stem()).string();
  p.parallel_runs = static_cast<int>(r.integer("sweep.parallel_runs", 1, 256, 1));
  p.threads_per_run = static_cast<int>(r.integer("sweep.threads_per_run", 1, 1024, 1));
  if (r.has("sweep.group_by")) p.group_by = r.value_texts("sweep.group_by");
  if (r.has("sweep.f_cm")) p.f_cm = r.text_value("sweep.f_cm", {});
  p.report = r.boolean("sweep.report", true);
  std::vector<std::string> common;
  if (r.has("sweep.set")) common = r.value_texts("sweep.set");

  // The product of the vary tables over the base scene, in file order (the last varies fastest).
  std::vector<SweepCase> product;
  if (r.has("vary")) {
    if (base.empty()) r.fail("sweep.base", "the base scene that [vary] tables change", "nothing");
    product.push_back({"", base, common, ""});
    for (const auto& v : r.subtables("vary")) {
      const std::string key = r.text_value("vary." + v + ".key", {});
      const auto values = r.value_texts("vary." + v + ".values");
      std::vector<SweepCase> next;
      for (const auto& c : product)
        for (const auto& val : values) {
          SweepCase d = c;
          d.name += (d.name.empty() ? "" : "__") + file_safe(v + "-" + val);
          d.overrides.push_back(key + "=" + val);
          next.push_back(d);
        }
      product = std::move(next);
    }
  }
  p.cases = product;
  if (r.has("cases")) {
    for (const auto& name : r.subtables("cases")) {
      const std::string k = "cases." + name;
      r.accept(k);  // [cases.NAME] alone is the base scene as it is
      SweepCase c;
      c.name = file_safe(name);
      c.scene = r.has(k + ".scene") ? resolve(path, r.text_value(k + ".scene", {})) : base;
      if (c.scene.empty()) r.fail(k + ".scene", "the case's scene (or a [sweep] base)", "nothing");
      c.overrides = common;
      if (r.has(k + ".set"))
        for (const auto& o : r.value_texts(k + ".set")) c.overrides.push_back(o);
      p.cases.push_back(c);
    }
  }
  r.finish();
  if (p.cases.empty()) r.fail("vary", "[vary.NAME] tables or [cases.NAME] tables", "neither");
  std::set<std::string> names;
  for (auto& c : p.cases) {
    if (!names.insert(c.name).second)
      throw InputError(path + ": two cases are both named \"" + c.name + "\"; rename one");
    for (const auto& o : c.overrides)
      if (o.find('=') == std::string::npos)
        throw InputError(path + ": case " + c.name + ": override \"" + o + "\" is not KEY=VALUE");
    for (const auto& g : p.group_by) c.group += (c.group.empty() ? "" : "__") + file_safe(g + "-" + value_of(c.overrides, g));
  }
  return p;
}

}  // namespace kolsky
