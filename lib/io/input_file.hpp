#pragma once
// An input path must be a readable regular file: a directory, a missing file or an unreadable one is
// named as such (reading a directory as a file would otherwise report its empty content: "key
// 'dimension' missing", "signature is missing").
#include <filesystem>
#include <string>
#include <system_error>

#include "input_error.hpp"

namespace kolsky {

// Throws InputError "PATH: WHAT, found a directory" (or: no such file, not a regular file).
inline void require_input_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(path + ": expected " + what + ", found no such file");
  if (std::filesystem::is_directory(status)) throw InputError(path + ": expected " + what + ", found a directory");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(path + ": expected " + what + ", found something that is not a regular file");
}

}  // namespace kolsky
