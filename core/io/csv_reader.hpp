#pragma once
// Strict reader for numeric CSV files (road profiles, bench data, recorded
// signals). Errors are ConfigError with "file:line: rule".
#include <string>
#include <vector>

namespace raisc {

/// The fields of one CSV line (RFC 4180: a field in double quotes may hold
/// commas, "" inside it is a quote; a '\r' is dropped; fields are trimmed).
std::vector<std::string> split_csv_line(const std::string& line);

struct NumericCsv {
  std::string path;
  std::vector<std::string> header;         ///< empty when the file has none
  std::vector<std::vector<double>> columns;  ///< columns[c][row]
  std::vector<int> line_of_row;            ///< 1-based file line of each row

  std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  /// Index of a header column; throws ConfigError naming the file, the
  /// missing column and the columns present.
  std::size_t column(const std::string& name) const;
};

/// A CSV of text fields under a header line: a table raisc wrote, read back
/// by the columns' names (a stage's rows for the paper tables, a compare_to
/// reference). Blank lines are skipped.
struct TextCsv {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> line_of_row;  ///< 1-based file line of each row

  /// Index of a header column; ConfigError naming the file and the columns present.
  std::size_t column(const std::string& name) const;
  /// Row r's field of a column; ConfigError when the row is shorter.
  const std::string& text(std::size_t r, const std::string& name) const;
  /// The same as a number; ConfigError "file:line: column: 'x' is not a number".
  double number(std::size_t r, const std::string& name) const;
};

/// Reads a header and its rows; ConfigError when the file cannot be read or
/// has no header line.
TextCsv read_text_csv(const std::string& path);

/// Parses a whole CSV field as a number (an optional leading '+'); false
/// when any character is left over. NaN and inf parse: callers that need
/// finite values check them.
bool parse_csv_number(const std::string& field, double& v);

/// Reads a CSV of finite numbers. A first line whose fields are not all
/// numbers is the header. Blank lines and lines starting with '#' are
/// skipped. Every row must have the same number of fields; NaN, inf and
/// non-numbers are rejected with their line and column.
NumericCsv read_numeric_csv(const std::string& path);

}  // namespace raisc
