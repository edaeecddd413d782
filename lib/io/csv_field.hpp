#pragma once
// Text for the CSV tables of analysis/ and the sweep: a field in double quotes (it may hold commas),
// quotes doubled (RFC 4180); and the --set overrides of a run as one "KEY=VALUE; KEY=VALUE" line.
#include <string>
#include <vector>

namespace kolsky {

inline std::string csv_field(const std::string& text) {
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

inline std::string join_overrides(const std::vector<std::string>& overrides) {
  std::string s;
  for (const auto& o : overrides) s += (s.empty() ? "" : "; ") + o;
  return s;
}

}  // namespace kolsky
