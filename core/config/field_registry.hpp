#pragma once
// The one list of configuration keys. Each Field binds a dotted path
// ("vehicle.sprung_mass") to a member of a config struct, with its type,
// unit and meaning. The YAML loader, `--set path=value`, `raisc keys` and
// the resolved-config dump all go through it, so a key has exactly one
// spelling everywhere.
//
// A Field's setter checks only the YAML type (number, integer, text ...);
// the rules on values live in each struct's validate(), which names the
// same dotted path.
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace raisc {

struct Field {
  std::string path;  ///< dotted key path
  std::string type;  ///< number | integer | seed | text | flag | list
  std::string unit;  ///< SI unit, "-" for dimensionless, "" for none
  std::string doc;   ///< one line: symbol and meaning (paper equation)
  /// Sets the bound member from a YAML node; throws ConfigError with the
  /// rule (no location: the caller adds it).
  std::function<void(const YAML::Node&)> set;
  std::function<YAML::Node()> get;
  /// The command-line flag of an option key ("" for configuration keys;
  /// see cli_flag()).
  std::string cli = {};
};

/// The flag a front end gives a key: f.cli, else "--" + the last path
/// component with '_' as '-'.
std::string cli_flag(const Field& f);

class FieldRegistry {
 public:
  void number(const std::string& path, double& ref, const std::string& unit, const std::string& doc);
  void integer(const std::string& path, int& ref, const std::string& unit, const std::string& doc);
  void seed(const std::string& path, std::uint64_t& ref, const std::string& doc);
  void text(const std::string& path, std::string& ref, const std::string& doc,
            std::vector<std::string> choices = {});
  void flag(const std::string& path, bool& ref, const std::string& doc);
  /// A long integer (evaluation budgets).
  void count(const std::string& path, long& ref, const std::string& unit, const std::string& doc);
  /// A list of text values (a YAML sequence; on a command line,
  /// comma-separated), each one of `choices` when given, none twice;
  /// non-empty unless the default (the bound value now) is empty.
  void list(const std::string& path, std::vector<std::string>& ref, const std::string& doc,
            std::vector<std::string> choices = {});
  /// A list of finite numbers (type "list": comma-separated on a command
  /// line), none twice; non-empty unless the default is empty.
  void number_list(const std::string& path, std::vector<double>& ref, const std::string& unit, const std::string& doc);
  void add(Field f);
  /// Sets the command-line flag of the last key added.
  FieldRegistry& flag_name(const std::string& cli);

  const Field* find(const std::string& path) const;
  /// True when some key lives under prefix + ".".
  bool is_section(const std::string& prefix) const;
  /// The registered path closest to `path` by edit distance, "" if none is
  /// reasonably close.
  std::string nearest(const std::string& path) const;
  const std::vector<Field>& fields() const { return fields_; }

 private:
  std::vector<Field> fields_;
};

/// One number key of a params struct P: its path, member, unit and meaning.
template <class P>
struct NumberKey {
  const char* path;
  double P::*member;
  const char* unit;
  const char* doc;
};

/// Registers a table of number keys of p.
template <class P>
void register_numbers(FieldRegistry& r, P& p, std::initializer_list<NumberKey<P>> keys) {
  for (const auto& k : keys) r.number(k.path, p.*k.member, k.unit, k.doc);
}

/// Levenshtein distance (for "did you mean").
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace raisc
