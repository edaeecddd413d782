#pragma once
// Reads a TOML scene file with typed, unit-aware getters. Every error names the file, the line, the
// key, what was expected and what was found; keys nobody asked for are errors that suggest the
// nearest valid key. Values are SI inside; a string value may carry a unit ("11.2 GPa", "18 deg").
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "input_error.hpp"

namespace toml {
inline namespace v3 {
class table;
class node;
}  // namespace v3
}  // namespace toml

namespace kolsky {

enum class Unit { none, length, time, pressure, density, velocity, acceleration, rate, angle_deg, mass };

struct Range {
  double min = -1e300, max = 1e300;
  bool min_open = false;  // min itself not allowed (e.g. a stiffness > 0)
};

class SceneReader {
 public:
  // overrides: KEY=VALUE pairs (the command line's --set) applied over the file's values.
  explicit SceneReader(const std::string& path, const std::vector<std::string>& overrides = {});
  ~SceneReader();
  SceneReader(const SceneReader&) = delete;
  SceneReader& operator=(const SceneReader&) = delete;

  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }
  // The file as read, without the --set lines text() adds.
  const std::string& file_text() const { return file_text_; }

  bool has(const std::string& key) const;
  double quantity(const std::string& key, Unit unit, Range range, std::optional<double> fallback = {});
  // A quantity, or nothing where the key is missing or holds `word` (such as "auto": the engine chooses).
  std::optional<double> quantity_or_word(const std::string& key, const std::string& word, Unit unit, Range range);
  std::int64_t integer(const std::string& key, std::int64_t min, std::int64_t max,
                       std::optional<std::int64_t> fallback = {});
  std::string text_value(const std::string& key, const std::vector<std::string>& allowed,
                         std::optional<std::string> fallback = {});
  std::string path_value(const std::string& key);  // a file name, resolved against the scene's folder
  bool boolean(const std::string& key, std::optional<bool> fallback = {});
  static constexpr std::size_t kAnyLength = 0;  // vector(): any non-empty length
  std::vector<double> vector(const std::string& key, Unit unit, std::size_t size, Range range,
                             std::optional<std::vector<double>> fallback = {});
  std::vector<std::string> string_list(const std::string& key, std::size_t size);  // size kAnyLength: any non-empty
  // A non-empty array of strings, numbers or booleans, each as the text of a --set value ("0.1 1/s",
  // "5", "true"); any length unless `size` is given.
  std::vector<std::string> value_texts(const std::string& key, std::size_t size = kAnyLength);
  // Names of the sub-tables of a table ("materials" -> {"mortar", ...}), in file order.
  std::vector<std::string> subtables(const std::string& key);

  // Marks a table as expected even if it is empty (e.g. a sweep case with no overrides).
  void accept(const std::string& key) { known_.insert(key); }
  // Raises for the first key that no getter asked for.
  void finish();
  // Whether a --set gave this key, and removing a key the file gave (a --set choice replacing it).
  bool overridden(const std::string& key) const { return overridden_.count(key) > 0; }
  void drop(const std::string& key);

  // An error about `key` with its line (or the enclosing table's line when the key is missing).
  [[noreturn]] void fail(const std::string& key, const std::string& expected, const std::string& found) const;
  int line_of(const std::string& key) const;

 private:
  const toml::node* find(const std::string& key) const;
  const toml::node& require(const std::string& key, const std::string& expected);
  std::string describe(const toml::node& n) const;
  double quantity_of(const std::string& key, const toml::node& n, Unit unit, Range r, const std::string& expected) const;

  void apply_override(const std::string& key_value);

  std::string path_, text_, file_text_;
  std::unique_ptr<toml::table> root_;  // owned even when the constructor throws (a bad --set)
  std::set<std::string> known_;
  std::set<std::string> overridden_;
};

// Parses "12 MPa", "0.25 mm", "1e-8 s", "18 deg"; returns nullopt if the unit does not fit `unit`.
std::optional<double> parse_quantity(const std::string& s, Unit unit);
std::string unit_name(Unit unit);
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace kolsky
