#pragma once
// Loading a YAML input (configuration, study, controller database,
// classifier model) the same way for every loader:
//   - the file is read by read_input_file (no directories, a size limit);
//   - parse errors, including nesting beyond yaml-cpp's own guard, become
//     ConfigError "file:line:column: invalid YAML: ...";
//   - the tree is checked before any loader walks it: nesting depth
//     <= kMaxYamlDepth, at most kMaxYamlNodes nodes visited with aliases
//     expanded (so a recursive or exponential alias is refused instead of
//     overflowing the stack), and no mapping with the same key twice
//     (YAML 1.2 forbids it; yaml-cpp would keep both silently).
// Typed reads (yaml_as) turn yaml-cpp's bare "bad conversion" into a
// ConfigError with file:line:column, the key and the expected type.
#include <string>
#include <type_traits>

#include <yaml-cpp/yaml.h>

#include "core/config/config_error.hpp"

namespace raisc {

/// Reads, parses and checks a YAML file.
YAML::Node load_yaml_input(const std::string& file);

/// Parses and checks YAML text; `file` names it in errors.
YAML::Node parse_yaml_text(const std::string& text, const std::string& file);

/// Depth, size and duplicate-key checks of an already parsed tree.
void check_yaml_tree(const YAML::Node& root, const std::string& file);

/// 1-based location of a node.
SourceMark yaml_mark(const YAML::Node& n, const std::string& file);

/// Throws ConfigError "file:line:column: msg".
[[noreturn]] void yaml_fail(const YAML::Node& n, const std::string& file, const std::string& msg);

/// n.as<T>() into `out`; false when n does not convert. An unsigned T
/// refuses a leading '-' (yaml-cpp would wrap -1 around to 2^64 - 1).
template <class T>
bool yaml_convert(const YAML::Node& n, T& out) {
  if (!n.IsScalar() && !n.IsSequence()) return false;
  if constexpr (std::is_unsigned_v<T>)
    if (!n.Scalar().empty() && n.Scalar()[0] == '-') return false;
  try {
    out = n.as<T>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

/// n.as<T>(), or ConfigError "file:line:column: key: expected <expected>, got <value>".
template <class T>
T yaml_as(const YAML::Node& n, const std::string& file, const std::string& key, const std::string& expected) {
  T v{};
  if (!yaml_convert(n, v)) {
    const std::string got = n.IsScalar() ? shown_value(n.Scalar()) : n.IsMap() ? "a mapping" : n.IsSequence() ? "a list" : "nothing";
    yaml_fail(n, file, key + ": expected " + expected + ", got " + got);
  }
  return v;
}

}  // namespace raisc
