#pragma once
// Shared rule checks for parameter validate() functions.
#include <cmath>
#include <sstream>
#include <string>

namespace raisc::detail {

/// "" when v is finite and > 0, else "path = v: must be a finite number > 0".
inline std::string positive(const char* path, double v) {
  if (std::isfinite(v) && v > 0.0) return {};
  std::ostringstream os;
  os << path << " = " << v << ": must be a finite number > 0";
  return os.str();
}

/// "" when v is finite and >= 0.
inline std::string non_negative(const char* path, double v) {
  if (std::isfinite(v) && v >= 0.0) return {};
  std::ostringstream os;
  os << path << " = " << v << ": must be a finite number >= 0";
  return os.str();
}

}  // namespace raisc::detail
