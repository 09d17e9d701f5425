#pragma once
// Rule checks shared by the validate() functions of every config struct:
// each returns "" when the value is fine, else "path = value: rule".
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>

namespace raisc::rules {

/// The shortest decimal text that reads back as exactly v (std::to_chars):
/// 9.81, not 9.8100000000000005. How raisc writes a number in YAML.
inline std::string shortest(double v) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

/// A number as it appears in messages (shortest round-trip-ish form).
inline std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

/// "" when v is finite and > 0, else "path = v: must be a finite number > 0"
/// (and " unit" when one is given).
inline std::string positive(const char* path, double v, const char* unit = nullptr) {
  if (std::isfinite(v) && v > 0.0) return {};
  std::ostringstream os;
  os << path << " = " << v << ": must be a finite number > 0";
  if (unit) os << ' ' << unit;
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
