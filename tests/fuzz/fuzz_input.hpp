#pragma once
// What every fuzz target shares: the fuzzer's bytes as a file (the readers take paths, as the
// command line gives them), and the rule that bad input may only ever be an InputError (exit status
// 2 with a message); anything else thrown, a crash or a sanitizer report is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace kolsky::fuzz {

// DIR/kolsky-fuzz-<pid>/NAME holding the bytes (in /dev/shm when there is one: no disk I/O per input).
inline std::string as_file(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::filesystem::path base = std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
  const auto dir = base / ("kolsky-fuzz-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

}  // namespace kolsky::fuzz
