#pragma once
// Whole-text number parsing that refuses what does not fit instead of wrapping or saturating
// silently (std::from_chars reports an integer beyond int64 as out of range; strtol would return
// LONG_MAX and a cast would wrap it).
#include <charconv>
#include <cstdint>
#include <optional>
#include <string_view>

namespace kolsky {

// The integer the whole text is, or nullopt (empty, trailing characters, beyond int64).
inline std::optional<std::int64_t> parse_integer(std::string_view text) {
  std::int64_t v = 0;
  const auto* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || p != end) return std::nullopt;
  return v;
}

}  // namespace kolsky
