#pragma once
// Checkpoints of a run: OUT/checkpoint.kck holds everything the next step needs (the engine's
// state, the loading's, the series so far) with what it belongs to: the build that wrote it and the
// scene text and overrides. `kolsky run --resume` rebuilds the run from the scene (the specimen is
// generated again, bit for bit, from its seed), checks that the checkpoint is of this build and this
// scene, and restores it; the run then goes on as if it had never stopped. The thread count may
// differ: results do not depend on it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scene_run.hpp"

namespace kolsky {

// What a checkpoint must match to be resumed exactly.
struct CheckpointIdentity {
  std::string build;  // version, git revision, instruction set, compiler
  int dimension = 0;
  std::string loading;
  std::string scene_path, scene_text;
  std::vector<std::string> overrides;  // --set, without checkpoint.* (they do not change the results)
};

CheckpointIdentity checkpoint_identity(const ParsedScene& scene, const std::vector<std::string>& overrides);

struct CheckpointProgress {
  std::int64_t step = 0;
  double time_s = 0.0;
  double wall_seconds = 0.0;  // of the run so far, every part before this one
  int threads = 0;            // of the run that wrote it
};

std::filesystem::path checkpoint_path(const std::filesystem::path& output_dir);

template <int D>
void write_checkpoint(const std::filesystem::path& path, const SceneRun<D>& run, const CheckpointIdentity& id,
                      double wall_seconds);

// The run restored from OUT's latest whole checkpoint (or the one before it, if the latest is
// damaged: `notes` says so), or nullopt when OUT has none. Throws InputError, naming the checkpoint
// and what differs, when it is of another build or scene, or when no checkpoint there can be read.
template <int D>
std::optional<CheckpointProgress> resume_from_checkpoint(const std::filesystem::path& output_dir, SceneRun<D>& run,
                                                         const CheckpointIdentity& id, std::vector<std::string>& notes);

// Where OUT's latest checkpoint is, if it has a whole one.
std::optional<CheckpointProgress> checkpoint_progress(const std::filesystem::path& output_dir);

// Whether OUT holds a checkpoint that `kolsky run SCENE --resume` with these overrides (this
// build) would accept: what a sweep asks before resuming a case rather than starting it again.
bool checkpoint_resumable(const std::filesystem::path& output_dir, const std::string& scene_path,
                          const std::vector<std::string>& overrides);

// Removes OUT's checkpoints (a completed run needs none).
void remove_checkpoints(const std::filesystem::path& output_dir);

}  // namespace kolsky
