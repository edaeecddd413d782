#pragma once
// Output that could not be written: the run stops, keeps what it has written, and the program exits
// with status 1 naming the file and the system's reason ("No space left on device").
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace kolsky {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A write that would have needed space the file system does not have (ENOSPC, EDQUOT, EFBIG), found
// before anything was half-written, so the files can still be closed in a readable state.
struct OutputFull : OutputError {
  using OutputError::OutputError;
};

// "PATH: WHAT failed: <the system's reason>" for the errno a write left.
inline std::string output_failure(const std::string& path, const std::string& what, int error_number) {
  return path + ": " + what + " failed" + (error_number != 0 ? std::string(": ") + std::strerror(error_number) : std::string());
}

inline bool out_of_space(int error_number) {
  return error_number == ENOSPC || error_number == EDQUOT || error_number == EFBIG;
}

}  // namespace kolsky
