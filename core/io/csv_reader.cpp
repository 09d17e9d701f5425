#include "core/io/csv_reader.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/config/config_error.hpp"
#include "core/config/work_limits.hpp"
#include "core/io/input_file.hpp"

namespace raisc {
namespace {


}  // namespace

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;  // RFC 4180: "..." holds commas, "" is a quote
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cur.push_back('"'), ++i;
      else if (c == '"') quoted = false;
      else cur.push_back(c);
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur.push_back(c);
    }
  }
  out.push_back(cur);
  for (auto& f : out) {
    const auto b = f.find_first_not_of(" \t");
    const auto e = f.find_last_not_of(" \t");
    f = b == std::string::npos ? std::string() : f.substr(b, e - b + 1);
  }
  return out;
}


bool parse_csv_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* b = s.data();
  const char* e = b + s.size();
  if (*b == '+') ++b;
  auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e;
}

namespace {

std::size_t column_of(const std::string& path, const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  std::string have;
  for (const auto& h : header) have += (have.empty() ? "" : ", ") + h;
  throw ConfigError(path + ": missing column '" + name + "' (columns present: " +
                    (have.empty() ? "none, the file has no header" : have) + ")");
}

}  // namespace

std::size_t NumericCsv::column(const std::string& name) const { return column_of(path, header, name); }

std::size_t TextCsv::column(const std::string& name) const { return column_of(path, header, name); }

const std::string& TextCsv::text(std::size_t r, const std::string& name) const {
  const std::size_t c = column(name);
  if (r >= rows.size() || c >= rows[r].size())
    throw ConfigError(path + (r < line_of_row.size() ? ":" + std::to_string(line_of_row[r]) : std::string()) +
                      ": no field for column '" + name + "' (the row is shorter than the header)");
  return rows[r][c];
}

double TextCsv::number(std::size_t r, const std::string& name) const {
  const std::string& f = text(r, name);
  double v;
  if (!parse_csv_number(f, v))
    throw ConfigError(path + ":" + std::to_string(line_of_row[r]) + ": column " + name + ": " + shown_value(f) +
                      " is not a number");
  return v;
}

namespace {

/// The one header rule: every column named once (a reader by name would
/// take one of two and silently drop the other).
void check_header(const std::string& path, int lineno, const std::vector<std::string>& header) {
  for (std::size_t i = 0; i < header.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (header[i] == header[j])
        throw ConfigError(path + ":" + std::to_string(lineno) + ": column " + shown_value(header[i]) + " appears twice (fields " +
                          std::to_string(j + 1) + " and " + std::to_string(i + 1) + "): every column is named once");
}

/// Calls each(fields, line number) for every line of the file with text on
/// it; with `comments`, a line whose first character is '#' is skipped too.
template <class F>
void for_each_csv_line(const std::string& path, bool comments, F&& each) {
  const std::string text = read_input_file(path, kMaxCsvBytes);
  // Line ends of a '\r' alone (classic Mac OS) would make the file one line.
  if (const auto cr = text.find('\r'); cr != std::string::npos && (cr + 1 == text.size() ? false : text[cr + 1] != '\n'))
    throw ConfigError(path + ":1: line ends are a carriage return alone ('\\r', classic Mac OS): save the file with LF "
                             "or CRLF line ends");
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || (comments && line[first] == '#')) continue;
    each(split_csv_line(line), lineno);
  }
}

}  // namespace

TextCsv read_text_csv(const std::string& path) {
  TextCsv t;
  t.path = path;
  for_each_csv_line(path, false, [&](std::vector<std::string> fields, int lineno) {
    if (t.header.empty()) {
      check_header(path, lineno, fields);
      t.header = std::move(fields);
    } else {
      t.rows.push_back(std::move(fields));
      t.line_of_row.push_back(lineno);
    }
  });
  if (t.header.empty()) throw ConfigError(path + ": no header line (the file is empty)");
  return t;
}

NumericCsv read_numeric_csv(const std::string& path) {
  NumericCsv csv;
  csv.path = path;
  std::size_t ncol = 0;
  for_each_csv_line(path, true, [&](const std::vector<std::string>& fields, int lineno) {
    if (ncol == 0) {
      ncol = fields.size();
      csv.columns.assign(ncol, {});
      double v;
      bool numeric = true;
      for (const auto& f : fields) numeric = numeric && parse_csv_number(f, v);
      if (!numeric) {
        check_header(path, lineno, fields);
        csv.header = fields;
        return;
      }
    }
    if (fields.size() != ncol) {
      std::ostringstream os;
      os << path << ":" << lineno << ": " << fields.size() << " fields, expected " << ncol
         << " (every row must have as many fields as the first)";
      throw ConfigError(os.str());
    }
    for (std::size_t c = 0; c < ncol; ++c) {
      double v;
      if (!parse_csv_number(fields[c], v) || !std::isfinite(v)) {
        std::ostringstream os;
        os << path << ":" << lineno << ":" << (c + 1) << ": " << shown_value(fields[c]);
        if (!csv.header.empty() && c < csv.header.size()) os << " (column " << csv.header[c] << ")";
        os << ": must be a finite number";
        throw ConfigError(os.str());
      }
      csv.columns[c].push_back(v);
    }
    csv.line_of_row.push_back(lineno);
  });
  if (ncol == 0) throw ConfigError(path + ": no data (the file is empty or holds only comments and blank lines)");
  return csv;
}

}  // namespace raisc
