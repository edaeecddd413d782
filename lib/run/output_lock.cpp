#include "output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include "io/input_error.hpp"

namespace kolsky {

namespace {

std::string read_all(int fd) {
  std::string s;
  char buf[256];
  if (lseek(fd, 0, SEEK_SET) < 0) return s;
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0 && s.size() < 4096;) s.append(buf, static_cast<std::size_t>(n));
  while (!s.empty() && (s.back() == '\n' || s.back() == '\0')) s.pop_back();
  return s;
}

}  // namespace

OutputLock::OutputLock(const std::filesystem::path& output_dir) {
  const std::string path = (output_dir / ".kolsky-lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(path + ": the output directory's lock cannot be opened (" + std::strerror(errno) + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    const std::string holder = read_all(fd_);
    ::close(fd_);
    fd_ = -1;
    if (e == EWOULDBLOCK)
      throw InputError(output_dir.string() + ": another run is writing there (" + (holder.empty() ? "a writer starting" : holder) +
                       "); wait for it to end, stop it, or give this run another output directory (-o)");
    throw InputError(path + ": the output directory cannot be locked (" + std::strerror(e) + ")");
  }
  takeover_ = read_all(fd_);
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char when[64] = "";
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  const std::string me = "kolsky pid " + std::to_string(getpid()) + " on host " + host + ", since " + when + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
    // The lock holds without its text: another run is refused all the same, only less informatively.
  }
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  if (::ftruncate(fd_, 0) != 0) {
    // A stale text is harmless: it is read only while the lock is held.
  }
  ::close(fd_);
}

}  // namespace kolsky
