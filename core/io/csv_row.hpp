#pragma once
// One CSV row, written the one way every table of raisc writes it: numbers
// with a fixed number of significant digits, flags as true/false, text with
// the characters that would break a row (',', '"', newline) replaced by ';',
// an undefined number (NaN) as an empty field.
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <sstream>
#include <string>

namespace raisc {

/// Text made safe for one CSV field.
inline std::string csv_field(std::string s) {
  for (auto& c : s)
    if (c == ',' || c == '\n' || c == '"' || c == '\r') c = ';';
  return s;
}

/// A number as a field with `digits` significant digits; "" when it is not
/// defined (NaN, infinite).
inline std::string csv_number(double v, int digits) {
  if (!std::isfinite(v)) return {};
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

class CsvRow {
 public:
  explicit CsvRow(int digits = 9) { os_ << std::setprecision(digits); }
  CsvRow& operator<<(const std::string& s) { return put(csv_field(s)); }
  CsvRow& operator<<(const char* s) { return put(csv_field(s)); }
  CsvRow& operator<<(bool b) { return put(b ? "true" : "false"); }
  /// A number that is not defined (NaN, infinite) is an empty field.
  CsvRow& operator<<(double v) {
    if (!std::isfinite(v)) return blank();
    sep();
    os_ << v;
    return *this;
  }
  template <class T>
  CsvRow& operator<<(T v) {
    sep();
    os_ << v;
    return *this;
  }
  /// An empty field (a value that is not defined, never "nan").
  CsvRow& blank() { return put(""); }
  std::string str() const { return os_.str(); }

 private:
  CsvRow& put(const std::string& s) {
    sep();
    os_ << s;
    return *this;
  }
  void sep() {
    if (!first_) os_ << ',';
    first_ = false;
  }
  std::ostringstream os_;
  bool first_ = true;
};

}  // namespace raisc
