#pragma once
// The file a checkpoint lives in: "KOLSKYCK", a format number, the length of the state, the state
// (state_archive.hpp) and its CRC-32. Written atomically: into NAME.tmp, fsync'ed, the previous
// checkpoint renamed to NAME.prev, NAME.tmp renamed to NAME, the directory fsync'ed, so that a run
// killed at any moment leaves a whole latest checkpoint, or a whole previous one.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace kolsky {

// A checkpoint that cannot be read: missing, cut short, damaged (its CRC), or not a checkpoint.
struct CheckpointUnreadable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr std::uint32_t kCheckpointFormat = 1;

// Throws OutputError (the path and the system's reason) when a write fails; the previous checkpoint
// is then untouched.
void write_checkpoint_file(const std::filesystem::path& path, const std::string& state);
// The state of the checkpoint at `path`, its length and CRC checked.
std::string read_checkpoint_file(const std::filesystem::path& path);
// NAME.prev for NAME.
std::filesystem::path previous_checkpoint_path(const std::filesystem::path& path);

}  // namespace kolsky
