#include "core/config/yaml_input.hpp"

#include <set>
#include <vector>

#include <yaml-cpp/depthguard.h>

#include "core/config/work_limits.hpp"
#include "core/io/input_file.hpp"

namespace raisc {
namespace {

void walk(const YAML::Node& n, const std::string& file, int depth, std::size_t& visited) {
  if (++visited > kMaxYamlNodes)
    yaml_fail(n, file, "more than " + std::to_string(kMaxYamlNodes) +
                           " YAML nodes with aliases expanded (an alias that refers to itself, or an alias bomb?)");
  if (depth > kMaxYamlDepth)
    yaml_fail(n, file, "nested deeper than " + std::to_string(kMaxYamlDepth) +
                           " levels (an alias that refers to itself?)");
  if (n.IsMap()) {
    std::set<std::string> keys;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) yaml_fail(kv.first, file, "mapping keys must be plain names");
      if (!keys.insert(kv.first.Scalar()).second)
        yaml_fail(kv.first, file, "key " + shown_value(kv.first.Scalar()) + " appears twice in this mapping");
      walk(kv.second, file, depth + 1, visited);
    }
  } else if (n.IsSequence()) {
    for (const auto& x : n) walk(x, file, depth + 1, visited);
  }
}

}  // namespace

SourceMark yaml_mark(const YAML::Node& n, const std::string& file) {
  return {file, n.Mark().line + 1, n.Mark().column + 1};
}

void yaml_fail(const YAML::Node& n, const std::string& file, const std::string& msg) {
  throw ConfigError(yaml_mark(n, file).str() + ": " + msg);
}

void check_yaml_tree(const YAML::Node& root, const std::string& file) {
  std::size_t visited = 0;
  walk(root, file, 0, visited);
}

YAML::Node parse_yaml_text(const std::string& text, const std::string& file) {
  YAML::Node n;
  try {
    const std::vector<YAML::Node> docs = YAML::LoadAll(text);
    if (docs.size() > 1) {  // yaml-cpp's Load would keep the first and drop the rest unsaid
      const YAML::Mark m = docs[1].Mark();
      throw ConfigError(SourceMark{file, m.line + 1, m.column + 1}.str() +
                        ": a second YAML document ('---'): the input holds one document");
    }
    if (!docs.empty()) n = docs.front();
  } catch (const YAML::DeepRecursion& e) {
    throw ConfigError(SourceMark{file, e.mark.line + 1, e.mark.column + 1}.str() +
                      ": invalid YAML: nested too deeply for the parser");
  } catch (const YAML::Exception& e) {
    throw ConfigError(SourceMark{file, e.mark.line + 1, e.mark.column + 1}.str() + ": invalid YAML: " + e.msg);
  }
  check_yaml_tree(n, file);
  return n;
}

YAML::Node load_yaml_input(const std::string& file) { return parse_yaml_text(read_input_file(file, kMaxYamlBytes), file); }

}  // namespace raisc
