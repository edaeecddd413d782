#pragma once
// Bad input (a scene, a file, a command-line value): the program exits with status 2 and writes
// nothing that looks like a result. The message names the file, the line or key, what was expected
// and what was found.
#include <stdexcept>

namespace kolsky {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace kolsky
