#pragma once
// Short decimal text of a number ("0.05", "5.6e-05"), for messages and stage descriptions.
#include <sstream>
#include <string>

namespace kolsky {

inline std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace kolsky
