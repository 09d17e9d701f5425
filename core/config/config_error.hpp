#pragma once
// The error thrown for bad user input: YAML, CSV, flags, parameter values.
//
// Its message always names where (file:line:column when there is a file),
// what (the dotted key path) and the rule that was broken, so a user can fix
// the input without reading the source.
#include <stdexcept>
#include <string>
#include <vector>

namespace raisc {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Location of a value in an input file; line and column are 1-based.
struct SourceMark {
  std::string file;  ///< file name, or "--set" / "command line"
  int line = 0;      ///< 0 when unknown
  int column = 0;

  std::string str() const {
    if (line <= 0) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

/// A user's value as quoted in a message: at most 60 characters, so that a
/// 10 MB field is not echoed back ("'abc...' (10485760 characters)").
inline std::string shown_value(const std::string& v) {
  if (v.size() <= 60) return "'" + v + "'";
  return "'" + v.substr(0, 40) + "...' (" + std::to_string(v.size()) + " characters)";
}

/// Names as a message lists them: "a, b, c".
inline std::string joined(const std::vector<std::string>& names, const std::string& sep = ", ") {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : sep) + n;
  return s;
}

}  // namespace raisc
