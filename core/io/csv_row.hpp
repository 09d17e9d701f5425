#pragma once
// One CSV row, written the one way every table of raisc writes it: numbers
// with a fixed number of significant digits, flags as true/false, text with
// quoted by RFC 4180 where it holds ',' or '"', seeds as hex text, an
// undefined number (NaN) as an empty field.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <string>

namespace raisc {

/// Text as one CSV field (RFC 4180): quoted, with quotes doubled, when it
/// holds a comma or a quote; a line break becomes a space (every row is one
/// line: journals and readers are line based).
inline std::string csv_field(std::string s) {
  for (auto& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

/// A 64-bit seed as text that every CSV reader keeps exact (pandas and
/// MATLAB read 0x... as text, not as a rounded double): 0x and 16 hex digits.
inline std::string seed_text(std::uint64_t s) {
  char b[19];
  std::snprintf(b, sizeof b, "0x%016llx", static_cast<unsigned long long>(s));
  return b;
}

/// A dotted key path as a column name (pandas and MATLAB want no dots):
/// "road.class" -> "road_class".
inline std::string column_name(std::string path) {
  for (auto& c : path)
    if (c == '.') c = '_';
  return path;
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
