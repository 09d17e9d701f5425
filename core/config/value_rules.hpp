#pragma once
// Rule checks shared by the validate() functions of every config struct:
// each returns "" when the value is fine, else "path = value: rule".
#include <cmath>
#include <sstream>
#include <string>

namespace raisc::rules {

/// A number as it appears in messages (shortest round-trip-ish form).
inline std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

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

}  // namespace raisc::rules
