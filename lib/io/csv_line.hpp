#pragma once
// One line of an input CSV (sphere and bond lists) split at its commas, each cell without the
// spaces, tabs and carriage return around it; a trailing comma ends in an empty cell. The lists
// Kolsky reads hold numbers and names, never quoted commas.
#include <istream>
#include <sstream>
#include <string>
#include <vector>

namespace kolsky {

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// Reads up to the first line that is neither empty nor a '#' comment (a header), counting lines in
// `ln`; false at the end of the input.
inline bool read_header_line(std::istream& in, std::string& line, int& ln) {
  while (std::getline(in, line)) {
    ++ln;
    if (!line.empty() && line[0] != '#') return true;
  }
  return false;
}

}  // namespace kolsky
