#include "scene_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <charconv>
#include <sstream>
#include <toml++/toml.h>

#include "input_file.hpp"

namespace kolsky {

namespace {

std::string fmt_number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

void collect_keys(const toml::table& t, const std::string& prefix, std::vector<std::pair<std::string, int>>& out) {
  for (auto&& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    out.emplace_back(key, static_cast<int>(v.source().begin.line));
    if (const auto* sub = v.as_table()) collect_keys(*sub, key, out);
  }
}

}  // namespace

std::string unit_name(Unit unit) {
  switch (unit) {
    case Unit::none: return "a plain number";
    case Unit::length: return "a length (number in m, or a string like \"0.25 mm\")";
    case Unit::time: return "a time (number in s, or a string like \"10 us\")";
    case Unit::pressure: return "a pressure (number in Pa, or a string like \"11.2 GPa\")";
    case Unit::density: return "a density (number in kg/m^3, or a string like \"2400 kg/m^3\")";
    case Unit::velocity: return "a velocity (number in m/s, or a string like \"50 mm/s\")";
    case Unit::acceleration: return "an acceleration (number in m/s^2)";
    case Unit::rate: return "a rate (number in 1/s, or a string like \"100 1/s\")";
    case Unit::angle_deg: return "an angle (number in degrees, or a string like \"18 deg\" or \"0.3 rad\")";
    case Unit::mass: return "a mass (number in kg, or a string like \"50 g\")";
  }
  return "a number";
}

std::optional<double> parse_quantity(const std::string& s, Unit unit) {
  std::istringstream in(s);
  double v;
  if (!(in >> v)) return std::nullopt;
  std::string u;
  in >> u;
  std::string rest;
  if (in >> rest) return std::nullopt;
  static const std::map<Unit, std::map<std::string, double>> table = {
      {Unit::length, {{"m", 1.0}, {"cm", 1e-2}, {"mm", 1e-3}, {"um", 1e-6}}},
      {Unit::time, {{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}, {"ns", 1e-9}, {"min", 60.0}, {"h", 3600.0}}},
      {Unit::pressure, {{"Pa", 1.0}, {"kPa", 1e3}, {"MPa", 1e6}, {"GPa", 1e9}}},
      {Unit::density, {{"kg/m^3", 1.0}, {"kg/m3", 1.0}, {"g/cm^3", 1e3}, {"g/cm3", 1e3}}},
      {Unit::velocity, {{"m/s", 1.0}, {"mm/s", 1e-3}, {"mm/ms", 1.0}}},
      {Unit::acceleration, {{"m/s^2", 1.0}, {"m/s2", 1.0}}},
      {Unit::rate, {{"1/s", 1.0}, {"/s", 1.0}, {"Hz", 1.0}, {"kHz", 1e3}, {"MHz", 1e6}}},
      {Unit::angle_deg, {{"deg", 1.0}, {"rad", 180.0 / M_PI}}},
      {Unit::mass, {{"kg", 1.0}, {"g", 1e-3}}},
      {Unit::none, {}},
  };
  if (u.empty()) return v;  // a bare number in a string: SI
  const auto& units = table.at(unit);
  auto it = units.find(u);
  if (it == units.end()) return std::nullopt;
  return v * it->second;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

SceneReader::SceneReader(const std::string& path, const std::vector<std::string>& overrides) : path_(path) {
  require_input_file(path, "a scene file (TOML)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the scene file");
  std::ostringstream ss;
  ss << in.rdbuf();
  text_ = ss.str();
  file_text_ = text_;
  if (const auto nul = text_.find('\0'); nul != std::string::npos) {
    const auto line = 1 + std::count(text_.begin(), text_.begin() + static_cast<long>(nul), '\n');
    throw InputError(path + ":" + std::to_string(line) + ": expected a TOML text file, found binary data (a NUL byte)");
  }
  try {
    root_ = std::make_unique<toml::table>(toml::parse(text_, path));
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << path << ":" << e.source().begin.line << ": not valid TOML: " << e.description();
    throw InputError(m.str());
  }
  for (const auto& o : overrides) apply_override(o);
}

void SceneReader::apply_override(const std::string& o) {
  // KEY=VALUE with VALUE in TOML (100, true, "a b", [1, 2]); a value that is not TOML is taken as
  // a string, so the shell's quotes may be dropped: --set concrete.aggregates=rigid.
  const auto eq = o.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + o + ": expected KEY=VALUE, e.g. --set platen.strain_rate=\"100 1/s\"");
  const std::string key = o.substr(0, eq), value = o.substr(eq + 1);
  // One value: a newline (which could add tables, "10\n[evil]\nx = 1") is refused, not half-read.
  if (value.find_first_of("\n\r") != std::string::npos)
    throw InputError("--set " + key + ": expected one value (a number, string, boolean or array), found a value with a "
                     "line break");
  toml::table parsed;
  try {
    const std::string source = "v = " + value;
    parsed = toml::parse(std::string_view(source), std::string("--set"));
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}};
  }
  if (parsed.size() != 1 || !parsed.contains("v"))
    throw InputError("--set " + key + ": expected one value (a number, string, boolean or array), found \"" + value + "\"");
  toml::table* t = root_.get();
  std::size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw InputError("--set " + o + ": the key has an empty part");
    if (dot == std::string::npos) {
      t->insert_or_assign(part, *parsed["v"].node());
      break;
    }
    auto* node = t->get(part);
    if (!node) node = &t->insert(part, toml::table{}).first->second;
    if (!node->is_table())
      throw InputError("--set " + o + ": '" + key.substr(0, dot) + "' is a value in " + path_ + ", not a table");
    t = node->as_table();
    start = dot + 1;
  }
  overridden_.insert(key);
  text_ += "\n# --set " + o;  // the scene text kept with the results says what was overridden
}

SceneReader::~SceneReader() = default;

void SceneReader::drop(const std::string& key) {
  const auto dot = key.rfind('.');
  toml::table* t = root_.get();
  if (dot != std::string::npos) {
    auto* parent = root_->at_path(key.substr(0, dot)).as_table();
    if (!parent) return;
    t = parent;
  }
  t->erase(key.substr(dot == std::string::npos ? 0 : dot + 1));
}

const toml::node* SceneReader::find(const std::string& key) const {
  return root_->at_path(key).node();
}

bool SceneReader::has(const std::string& key) const { return find(key) != nullptr; }

int SceneReader::line_of(const std::string& key) const {
  std::string k = key;
  for (;;) {
    if (const auto* n = find(k)) return static_cast<int>(n->source().begin.line);
    const auto dot = k.rfind('.');
    if (dot == std::string::npos) return 1;
    k = k.substr(0, dot);
  }
}

void SceneReader::fail(const std::string& key, const std::string& expected, const std::string& found) const {
  std::ostringstream m;
  const int line = line_of(key);
  if (overridden_.count(key)) {
    m << path_ << ": --set " << key;  // no line: it came from the command line
  } else if (line == 0) {
    // A key in a table that only a --set made (the file has no line for it): name that --set.
    std::string made_by;
    std::size_t longest = 0;
    for (const auto& o : overridden_) {
      const auto dot = o.rfind('.');
      if (dot == std::string::npos) continue;
      const std::string table = o.substr(0, dot + 1);
      if (key.rfind(table, 0) == 0 && table.size() > longest) {
        longest = table.size();
        made_by = o;
      }
    }
    m << path_ << ": in the table made by --set " << (made_by.empty() ? std::string("...") : made_by);
  } else {
    m << path_ << ":" << line;
  }
  m << ": key '" << key << "': expected " << expected << ", found " << found;
  throw InputError(m.str());
}

std::string SceneReader::describe(const toml::node& n) const {
  if (n.is_string()) {
    std::string q(1, '"');  // built by appending: GCC 12 warns falsely (-Wrestrict) on a + chain
    q.append(n.as_string()->get());
    q.push_back('"');
    return q;
  }
  if (n.is_integer()) return std::to_string(n.as_integer()->get());
  if (n.is_floating_point()) return fmt_number(n.as_floating_point()->get());
  if (n.is_boolean()) return n.as_boolean()->get() ? "true" : "false";
  if (n.is_array()) return "an array";
  if (n.is_table()) return "a table";
  return "a date or time";
}

const toml::node& SceneReader::require(const std::string& key, const std::string& expected) {
  known_.insert(key);
  const auto* n = find(key);
  if (!n) {
    // A missing key is often a misspelt one: look for a close unknown neighbour.
    std::vector<std::pair<std::string, int>> all;
    collect_keys(*root_, "", all);
    std::string hint;
    for (const auto& [k, line] : all)
      if (!known_.count(k) && edit_distance(k, key) <= 2) {
        hint = " (there is '" + k + "' at line " + std::to_string(line) + ": misspelt?)";
        break;
      }
    fail(key, expected, std::string("nothing: the key is missing") + hint);
  }
  return *n;
}

double SceneReader::quantity(const std::string& key, Unit unit, Range r, std::optional<double> fallback) {
  known_.insert(key);
  if (!find(key) && fallback) return *fallback;
  return quantity_of(key, require(key, unit_name(unit)), unit, r, unit_name(unit));
}

std::optional<double> SceneReader::quantity_or_word(const std::string& key, const std::string& word, Unit unit, Range r) {
  known_.insert(key);
  const toml::node* n = find(key);
  if (!n || (n->is_string() && n->as_string()->get() == word)) return std::nullopt;
  return quantity_of(key, *n, unit, r, unit_name(unit) + " or \"" + word + "\"");
}

double SceneReader::quantity_of(const std::string& key, const toml::node& n, Unit unit, Range r, const std::string& expected) const {
  double v;
  if (n.is_number()) {
    v = n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get();
  } else if (n.is_string()) {
    auto q = parse_quantity(std::string(n.as_string()->get()), unit);
    if (!q) fail(key, expected, describe(n));
    v = *q;
  } else {
    fail(key, expected, describe(n));
  }
  if (!std::isfinite(v)) fail(key, "a finite number", describe(n));
  const bool low = r.min_open ? v <= r.min : v < r.min;
  if (low || v > r.max) {
    std::ostringstream e;
    e << "a value " << (r.min_open ? "> " : ">= ") << r.min << " and <= " << r.max << " (SI)";
    fail(key, e.str(), describe(n));
  }
  return v;
}

std::int64_t SceneReader::integer(const std::string& key, std::int64_t min, std::int64_t max,
                                  std::optional<std::int64_t> fallback) {
  known_.insert(key);
  if (!find(key) && fallback) return *fallback;
  const auto& n = require(key, "an integer");
  if (!n.is_integer()) fail(key, "an integer", describe(n));
  const auto v = n.as_integer()->get();
  if (v < min || v > max)
    fail(key, "an integer from " + std::to_string(min) + " to " + std::to_string(max), describe(n));
  return v;
}

std::string SceneReader::text_value(const std::string& key, const std::vector<std::string>& allowed,
                                    std::optional<std::string> fallback) {
  known_.insert(key);
  if (!find(key) && fallback) return *fallback;
  std::string choices;
  for (const auto& a : allowed) choices += (choices.empty() ? "" : ", ") + ("\"" + a + "\"");
  const std::string expected = allowed.empty() ? "a string" : "one of " + choices;
  const auto& n = require(key, expected);
  if (!n.is_string()) fail(key, expected, describe(n));
  std::string v(n.as_string()->get());
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::string best;
    std::size_t bd = 99;
    for (const auto& a : allowed)
      if (auto d = edit_distance(a, v); d < bd) bd = d, best = a;
    fail(key, expected + (bd <= 3 ? " (did you mean \"" + best + "\"?)" : ""), describe(n));
  }
  return v;
}

std::string SceneReader::path_value(const std::string& key) {
  const std::string v = text_value(key, {});
  std::filesystem::path p(v);
  if (p.is_relative()) p = std::filesystem::path(path_).parent_path() / p;
  return p.string();
}

bool SceneReader::boolean(const std::string& key, std::optional<bool> fallback) {
  known_.insert(key);
  if (!find(key) && fallback) return *fallback;
  const auto& n = require(key, "true or false");
  if (!n.is_boolean()) fail(key, "true or false", describe(n));
  return n.as_boolean()->get();
}

std::vector<double> SceneReader::vector(const std::string& key, Unit unit, std::size_t size, Range r,
                                        std::optional<std::vector<double>> fallback) {
  known_.insert(key);
  if (!find(key) && fallback) return *fallback;
  const std::string expected = (size == kAnyLength ? std::string("a non-empty array of values")
                                                   : "an array of " + std::to_string(size) + " values") +
                               ", each " + unit_name(unit);
  const auto& n = require(key, expected);
  const auto* a = n.as_array();
  if (!a || (size == kAnyLength ? a->empty() : a->size() != size))
    fail(key, expected, a ? "an array of " + std::to_string(a->size()) : describe(n));
  std::vector<double> out;
  for (std::size_t k = 0; k < a->size(); ++k) {
    const auto& e = *a->get(k);
    std::optional<double> v;
    if (e.is_integer()) v = static_cast<double>(e.as_integer()->get());
    else if (e.is_floating_point()) v = e.as_floating_point()->get();
    else if (e.is_string()) v = parse_quantity(std::string(e.as_string()->get()), unit);
    if (!v || !std::isfinite(*v)) fail(key + "[" + std::to_string(k) + "]", unit_name(unit), describe(e));
    const bool low = r.min_open ? *v <= r.min : *v < r.min;
    if (low || *v > r.max) {
      std::ostringstream ex;
      ex << "a value " << (r.min_open ? "> " : ">= ") << r.min << " and <= " << r.max;
      fail(key + "[" + std::to_string(k) + "]", ex.str(), describe(e));
    }
    out.push_back(*v);
  }
  return out;
}

std::vector<std::string> SceneReader::string_list(const std::string& key, std::size_t size) {
  const std::string expected = size == kAnyLength ? "a non-empty array of strings" : "an array of " + std::to_string(size) + " strings";
  const auto& n = require(key, expected);
  const auto* a = n.as_array();
  if (!a || (size == kAnyLength ? a->empty() : a->size() != size))
    fail(key, expected, a ? "an array of " + std::to_string(a->size()) : describe(n));
  std::vector<std::string> out;
  for (std::size_t k = 0; k < a->size(); ++k) {
    const auto* s = a->get(k)->as_string();
    if (!s) fail(key + "[" + std::to_string(k) + "]", "a string", describe(*a->get(k)));
    out.emplace_back(s->get());
  }
  return out;
}

std::vector<std::string> SceneReader::value_texts(const std::string& key, std::size_t size) {
  const std::string expected =
      "an array of " + (size == kAnyLength ? std::string("values") : std::to_string(size) + " values") +
      " (strings, numbers or booleans)";
  const auto& n = require(key, expected);
  const auto* a = n.as_array();
  if (!a || a->empty() || (size != kAnyLength && a->size() != size))
    fail(key, expected, a ? "an array of " + std::to_string(a->size()) : describe(n));
  std::vector<std::string> out;
  for (std::size_t k = 0; k < a->size(); ++k) {
    const toml::node* v = a->get(k);
    if (const auto* s = v->as_string()) out.emplace_back(s->get());
    else if (const auto* i = v->as_integer()) out.emplace_back(std::to_string(i->get()));
    else if (const auto* d = v->as_floating_point()) {
      char buf[32];  // the shortest text that reads back as the same double: 0.05, not 0.05000000000000000277
      const auto res = std::to_chars(buf, buf + sizeof buf, d->get());
      out.emplace_back(buf, res.ptr);
    } else if (const auto* b = v->as_boolean()) out.emplace_back(b->get() ? "true" : "false");
    else fail(key + "[" + std::to_string(k) + "]", "a string, number or boolean", describe(*v));
  }
  return out;
}

std::vector<std::string> SceneReader::subtables(const std::string& key) {
  known_.insert(key);
  std::vector<std::string> out;
  const auto& n = require(key, "a table");
  const auto* t = n.as_table();
  if (!t) fail(key, "a table", describe(n));
  for (auto&& [k, v] : *t) {
    if (!v.is_table()) fail(key + "." + std::string(k.str()), "a table", describe(v));
    out.emplace_back(k.str());
  }
  // TOML tables have no order; sort by line so numbering follows the file.
  std::sort(out.begin(), out.end(), [&](const std::string& a, const std::string& b) {
    return line_of(key + "." + a) < line_of(key + "." + b);
  });
  return out;
}

void SceneReader::finish() {
  std::vector<std::pair<std::string, int>> all;
  collect_keys(*root_, "", all);
  for (const auto& [k, line] : all) {
    if (known_.count(k)) continue;
    // A table is known if any key below it is known.
    const auto below = known_.lower_bound(k + ".");
    if (below != known_.end() && below->rfind(k + ".", 0) == 0) continue;
    std::string best;
    std::size_t bd = 99;
    for (const auto& c : known_)
      if (auto d = edit_distance(c, k); d < bd) bd = d, best = c;
    std::ostringstream m;
    if (overridden_.count(k)) m << path_ << ": --set " << k << ": unknown key '" << k << "'";
    else m << path_ << ":" << line << ": unknown key '" << k << "'";
    if (bd <= std::max<std::size_t>(3, k.size() / 3)) m << "; did you mean '" << best << "'?";
    else m << "; see docs/scene.md for the scene keys";
    throw InputError(m.str());
  }
}

}  // namespace kolsky
