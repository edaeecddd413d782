#pragma once
// Space reserved ahead of the writes that will need it: blocks allocated beyond a file's end
// (fallocate with FALLOC_FL_KEEP_SIZE: the file's size does not change). A run reserves what its
// next rows and its final state will take, so a full disk stops it before a write is cut short,
// and the final state, the last complete row and an abort line still fit.
#include <fcntl.h>  // fallocate (g++ defines _GNU_SOURCE)
#include <linux/falloc.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <string>

#include "output_error.hpp"

namespace kolsky {

// Reserves `bytes` beyond the current end of the file `fd` (named `path` in messages). Throws
// OutputFull when the file system has no room for them, or when they would take the file past the
// process's file-size limit (ulimit -f: fallocate does not check it, a write past it fails half-way);
// a file system without fallocate (some network ones) is reserved nothing, and its writes are
// checked as they happen.
inline void reserve_beyond_end(int fd, const std::string& path, std::uint64_t bytes) {
  struct stat st {};
  if (fd < 0 || fstat(fd, &st) != 0 || bytes == 0) return;
  rlimit limit{};
  if (getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      static_cast<std::uint64_t>(st.st_size) + bytes > limit.rlim_cur)
    throw OutputFull(output_failure(path, "reserving " + std::to_string(bytes / 1024) + " KiB", EFBIG) +
                     " (the file-size limit, ulimit -f, is " + std::to_string(limit.rlim_cur / 1024) + " KiB)");
  const int r = fallocate(fd, FALLOC_FL_KEEP_SIZE, st.st_size, static_cast<off_t>(bytes)) == 0 ? 0 : errno;
  if (r == 0 || r == EOPNOTSUPP || r == ENOSYS || r == EINVAL) return;
  if (out_of_space(r)) throw OutputFull(output_failure(path, "reserving " + std::to_string(bytes / 1024) + " KiB", r));
  throw OutputError(output_failure(path, "reserving space", r));
}

}  // namespace kolsky
