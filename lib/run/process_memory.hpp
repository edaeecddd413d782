#pragma once
// The process's peak resident memory, what a batch system's memory limit is checked against
// (VmHWM of /proc/self/status, Linux): the specimen's build, the run and its output included.
#include <fstream>
#include <limits>
#include <string>

namespace kolsky {

// In bytes; 0 where the system does not say.
inline double peak_resident_bytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kib = 0.0;
      return status >> kib ? kib * 1024.0 : 0.0;
    }
    status.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return 0.0;
}

}  // namespace kolsky
