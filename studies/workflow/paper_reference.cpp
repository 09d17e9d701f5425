#include "studies/workflow/paper_reference.hpp"

#include <cstdlib>
#include <map>

#include <yaml-cpp/yaml.h>

#include "core/config/config_error.hpp"

namespace raisc {

std::string paper_tables_path() {
  if (const char* env = std::getenv("RAISC_PAPER_TABLES")) return env;
  return RAISC_SOURCE_DIR "/studies/reference/paper_tables.yaml";
}

namespace {

constexpr char kKeyEnd = '\x1f';  // ends each key of a path (no key in the file holds it)

/// Every scalar of the tree under its path of keys (each ended by kKeyEnd).
void flatten(const YAML::Node& n, const std::string& path, std::map<std::string, std::string>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n)
      if (kv.first.IsScalar()) flatten(kv.second, path + kv.first.Scalar() + kKeyEnd, out);
  } else if (n.IsScalar()) {
    out.emplace(path, n.Scalar());
  }
}

/// The file's scalars by path, read once. A plain map, read-only after its
/// (thread-safe) initialisation: yaml-cpp's nodes are not safe to read from
/// several threads (a map lookup through a non-const Node writes to the
/// tree), and roads tuned side by side print their gains tables at once.
const std::map<std::string, std::string>& paper_scalars() {
  static const std::map<std::string, std::string> scalars = [] {
    YAML::Node root;
    try {
      root = YAML::LoadFile(paper_tables_path());
    } catch (const YAML::Exception& e) {
      throw ConfigError(paper_tables_path() + ": cannot read the paper's reference tables: " + e.what());
    }
    std::map<std::string, std::string> out;
    flatten(root, "", out);
    return out;
  }();
  return scalars;
}

}  // namespace

std::string paper_text(std::initializer_list<std::string> keys) {
  std::string path;
  for (const auto& k : keys) path += k + kKeyEnd;
  const auto& scalars = paper_scalars();
  const auto it = scalars.find(path);
  return it == scalars.end() ? "" : it->second;
}

std::optional<double> paper_value(std::initializer_list<std::string> keys) {
  const std::string t = paper_text(keys);
  if (t.empty()) return std::nullopt;
  try {
    return std::stod(t);
  } catch (const std::exception&) {
    throw ConfigError(paper_tables_path() + ": '" + t + "' is not a number");
  }
}

}  // namespace raisc
