#pragma once
// One writer per output directory. OUT/.kolsky-lock is locked (flock) for as long as a run writes
// there, and holds the writer's pid, host and start time for the message another run gets. The
// kernel drops the lock when its holder ends, however it ends (SIGKILL, a crash), so a lock left
// by a dead writer is taken over without asking; one held by a live writer is refused.
#include <filesystem>
#include <string>

namespace kolsky {

class OutputLock {
 public:
  // Takes OUT's lock or throws InputError naming the writer that holds it. `takeover` is set to what
  // a stale lock said of its writer (empty when there was none).
  explicit OutputLock(const std::filesystem::path& output_dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  const std::string& takeover() const { return takeover_; }

 private:
  int fd_ = -1;
  std::string takeover_;
};

}  // namespace kolsky
