#include "checkpoint.hpp"

#include <omp.h>

#include <fstream>
#include <iterator>
#include <sstream>

#include "io/checkpoint_file.hpp"
#include "io/input_error.hpp"
#include "io/state_archive.hpp"
#include "run/version.hpp"

namespace kolsky {

namespace {

std::string this_build() {
  return std::string("kolsky ") + kVersion + " (git " + kGitRevision + ", " + kInstructionSet + ", " +
#if defined(__clang__)
         "clang "
#elif defined(__GNUC__)
         "GCC "
#endif
         + __VERSION__ + ")";
}

template <class Archive>
void transfer_identity(Archive& a, CheckpointIdentity& id) {
  typename Archive::Scope scope(a, "identity");
  a.field("build", id.build);
  a.field("dimension", id.dimension);
  a.field("loading", id.loading);
  a.field("scene_path", id.scene_path);
  a.field("scene_text", id.scene_text);
  a.field("overrides", id.overrides);
}

CheckpointIdentity get_identity(StateReader& in) {
  CheckpointIdentity id;
  transfer_identity(in, id);
  return id;
}

template <class Archive>
void transfer_progress(Archive& a, CheckpointProgress& p) {
  typename Archive::Scope scope(a, "progress");
  a.field("step", p.step);
  a.field("time_s", p.time_s);
  a.field("wall_seconds", p.wall_seconds);
  a.field("threads", p.threads);
}

// The first line where two texts differ, as "line N: 'a' here, 'b' there".
std::string first_difference(const std::string& mine, const std::string& theirs) {
  std::istringstream a(mine), b(theirs);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(a, la)), gb = static_cast<bool>(std::getline(b, lb));
    if (!ga && !gb) return "they differ in line endings";
    if (!ga) la = "(end of file)";
    if (!gb) lb = "(end of file)";
    if (!ga || !gb || la != lb) return "line " + std::to_string(line) + " is '" + la + "' in the scene and '" + lb + "' in the checkpoint";
  }
}

std::string joined(const std::vector<std::string>& v) {
  if (v.empty()) return "none";
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + std::string("--set ") + x;
  return s;
}

const char* kStartAgain = "; resume it with the build and scene that wrote it, or start again without --resume";

void check_identity(const std::filesystem::path& path, const CheckpointIdentity& mine, const CheckpointIdentity& theirs) {
  const std::string where = path.string() + ": ";
  if (theirs.build != mine.build)
    throw InputError(where + "written by " + theirs.build + ", and this is " + mine.build +
                     "; another build may round differently, so the run would not go on exactly" + kStartAgain);
  if (theirs.dimension != mine.dimension || theirs.loading != mine.loading)
    throw InputError(where + "a " + std::to_string(theirs.dimension) + "D run with loading [" + theirs.loading + "], and the scene is " +
                     std::to_string(mine.dimension) + "D with [" + mine.loading + "]" + kStartAgain);
  if (theirs.scene_text != mine.scene_text)
    throw InputError(where + "written for another scene text (" + theirs.scene_path + "): " +
                     first_difference(mine.scene_text, theirs.scene_text) + kStartAgain);
  if (theirs.overrides != mine.overrides)
    throw InputError(where + "written with the overrides " + joined(theirs.overrides) + ", and this run has " + joined(mine.overrides) +
                     " (checkpoint.* aside)" + kStartAgain);
}

}  // namespace

CheckpointIdentity checkpoint_identity(const ParsedScene& scene, const std::vector<std::string>& overrides) {
  CheckpointIdentity id;
  id.build = this_build();
  id.dimension = scene.engine.dimension;
  id.loading = scene.loading_name;
  id.scene_path = scene.engine.path;
  id.scene_text = scene.reader->file_text();
  for (const auto& o : overrides)
    if (o.rfind("checkpoint.", 0) != 0) id.overrides.push_back(o);
  return id;
}

std::filesystem::path checkpoint_path(const std::filesystem::path& output_dir) { return output_dir / "checkpoint.kck"; }

template <int D>
void write_checkpoint(const std::filesystem::path& path, const SceneRun<D>& run, const CheckpointIdentity& id,
                      double wall_seconds) {
  StateWriter out;
  CheckpointIdentity written = id;
  transfer_identity(out, written);
  CheckpointProgress p{run.sim.step, run.sim.time_s, wall_seconds, omp_get_max_threads()};
  transfer_progress(out, p);
  run.save_state(out);
  write_checkpoint_file(path, out.bytes());
}

template <int D>
std::optional<CheckpointProgress> resume_from_checkpoint(const std::filesystem::path& output_dir, SceneRun<D>& run,
                                                         const CheckpointIdentity& id, std::vector<std::string>& notes) {
  const auto latest = checkpoint_path(output_dir), previous = previous_checkpoint_path(latest);
  std::error_code ec;
  const bool have_latest = std::filesystem::exists(latest, ec), have_previous = std::filesystem::exists(previous, ec);
  if (!have_latest && !have_previous) return std::nullopt;
  std::string state;
  std::filesystem::path used = latest;
  try {
    if (!have_latest) throw CheckpointUnreadable(latest.string() + ": missing (the run stopped while replacing it)");
    state = read_checkpoint_file(latest);
  } catch (const CheckpointUnreadable& e) {
    if (!have_previous) throw InputError(std::string(e.what()) + "; there is no previous checkpoint to resume from");
    try {
      state = read_checkpoint_file(previous);
    } catch (const CheckpointUnreadable& e2) {
      throw InputError(std::string(e.what()) + "; and the previous one: " + e2.what());
    }
    used = previous;
    notes.push_back(std::string(e.what()) + "; resuming from the previous checkpoint");
  }
  StateReader in(state);
  CheckpointProgress p;
  try {
    check_identity(used, id, get_identity(in));
    transfer_progress(in, p);
    run.restore_state(in);
  } catch (const StateMismatch& e) {
    throw InputError(used.string() + ": does not fit the run this scene builds (" + e.what() + ")" + kStartAgain);
  }
  return p;
}

std::optional<CheckpointProgress> checkpoint_progress(const std::filesystem::path& output_dir) {
  try {
    const std::string state = read_checkpoint_file(checkpoint_path(output_dir));
    StateReader in(state);
    get_identity(in);
    CheckpointProgress p;
    transfer_progress(in, p);
    return p;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

bool checkpoint_resumable(const std::filesystem::path& output_dir, const std::string& scene_path,
                          const std::vector<std::string>& overrides) {
  try {
    const std::string state = read_checkpoint_file(checkpoint_path(output_dir));
    StateReader in(state);
    const CheckpointIdentity theirs = get_identity(in);
    std::ifstream file(scene_path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    std::vector<std::string> mine;
    for (const auto& o : overrides)
      if (o.rfind("checkpoint.", 0) != 0) mine.push_back(o);
    return theirs.build == this_build() && theirs.scene_text == text && theirs.overrides == mine;
  } catch (const std::exception&) {
    return false;  // none, or unreadable: the case starts again
  }
}

void remove_checkpoints(const std::filesystem::path& output_dir) {
  std::error_code ec;
  const auto latest = checkpoint_path(output_dir);
  std::filesystem::remove(latest, ec);
  std::filesystem::remove(previous_checkpoint_path(latest), ec);
  std::filesystem::remove(latest.string() + ".tmp", ec);
}

template void write_checkpoint<2>(const std::filesystem::path&, const SceneRun<2>&, const CheckpointIdentity&, double);
template void write_checkpoint<3>(const std::filesystem::path&, const SceneRun<3>&, const CheckpointIdentity&, double);
template std::optional<CheckpointProgress> resume_from_checkpoint<2>(const std::filesystem::path&, SceneRun<2>&,
                                                                     const CheckpointIdentity&, std::vector<std::string>&);
template std::optional<CheckpointProgress> resume_from_checkpoint<3>(const std::filesystem::path&, SceneRun<3>&,
                                                                     const CheckpointIdentity&, std::vector<std::string>&);

}  // namespace kolsky
