#include "checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "output_error.hpp"

namespace kolsky {

namespace {

constexpr char kMagic[8] = {'K', 'O', 'L', 'S', 'K', 'Y', 'C', 'K'};

std::uint32_t crc_of(const std::string& s) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes lengths as uInt: feed it in pieces.
  for (std::size_t at = 0; at < s.size();) {
    const std::size_t n = std::min<std::size_t>(s.size() - at, 1u << 30);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(s.data() + at), static_cast<uInt>(n));
    at += n;
  }
  return static_cast<std::uint32_t>(crc);
}

void write_all(int fd, const char* data, std::size_t size, const std::string& path) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = errno;
      ::close(fd);
      ::unlink(path.c_str());
      if (out_of_space(e)) throw OutputFull(output_failure(path, "writing the checkpoint", e));
      throw OutputError(output_failure(path, "writing the checkpoint", e));
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

void sync_directory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;  // the rename is done; a directory that cannot be opened is only less durable
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::filesystem::path previous_checkpoint_path(const std::filesystem::path& path) { return path.string() + ".prev"; }

void write_checkpoint_file(const std::filesystem::path& path, const std::string& state) {
  const std::string tmp = path.string() + ".tmp";
  errno = 0;
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError(output_failure(tmp, "creating the checkpoint", errno));
  std::string head(kMagic, sizeof kMagic);
  const std::uint32_t format = kCheckpointFormat;
  const std::uint64_t length = state.size();
  head.append(reinterpret_cast<const char*>(&format), sizeof format);
  head.append(reinterpret_cast<const char*>(&length), sizeof length);
  const std::uint32_t crc = crc_of(state);
  write_all(fd, head.data(), head.size(), tmp);
  write_all(fd, state.data(), state.size(), tmp);
  write_all(fd, reinterpret_cast<const char*>(&crc), sizeof crc, tmp);
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw OutputError(output_failure(tmp, "syncing the checkpoint", e));
  }
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) std::filesystem::rename(path, previous_checkpoint_path(path), ec);
  if (ec) throw OutputError(path.string() + ": keeping the previous checkpoint failed: " + ec.message());
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw OutputError(path.string() + ": putting the new checkpoint in place failed: " + ec.message());
  sync_directory(path.parent_path());
}

std::string read_checkpoint_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw CheckpointUnreadable(path.string() + ": a directory, not a checkpoint");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointUnreadable(path.string() + ": cannot be opened (" + std::strerror(errno) + ")");
  std::ostringstream all;
  all << in.rdbuf();
  const std::string bytes = all.str();
  const std::size_t head = sizeof kMagic + sizeof(std::uint32_t) + sizeof(std::uint64_t);
  if (bytes.size() < head || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw CheckpointUnreadable(path.string() + ": not a Kolsky checkpoint (no KOLSKYCK signature)");
  std::uint32_t format = 0;
  std::uint64_t length = 0;
  std::memcpy(&format, bytes.data() + sizeof kMagic, sizeof format);
  std::memcpy(&length, bytes.data() + sizeof kMagic + sizeof format, sizeof length);
  if (format != kCheckpointFormat)
    throw CheckpointUnreadable(path.string() + ": checkpoint format " + std::to_string(format) + ", this build reads format " +
                               std::to_string(kCheckpointFormat));
  if (length > bytes.size() - head || bytes.size() - head - length != sizeof(std::uint32_t))
    throw CheckpointUnreadable(path.string() + ": cut short or padded (" + std::to_string(bytes.size()) + " bytes for a state of " +
                               std::to_string(length) + ")");
  std::string state = bytes.substr(head, length);
  std::uint32_t crc = 0;
  std::memcpy(&crc, bytes.data() + head + length, sizeof crc);
  if (crc != crc_of(state)) throw CheckpointUnreadable(path.string() + ": damaged (its CRC-32 does not match its contents)");
  return state;
}

}  // namespace kolsky
