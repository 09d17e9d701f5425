#include "studies/workflow/paper_reference.hpp"

#include <cstdlib>

#include <yaml-cpp/yaml.h>

#include "core/config/config_error.hpp"

namespace raisc {

std::string paper_tables_path() {
  if (const char* env = std::getenv("RAISC_PAPER_TABLES")) return env;
  return RAISC_SOURCE_DIR "/studies/reference/paper_tables.yaml";
}

std::string paper_text(std::initializer_list<std::string> keys) {
  static const YAML::Node root = [] {
    try {
      return YAML::LoadFile(paper_tables_path());
    } catch (const YAML::Exception& e) {
      throw ConfigError(paper_tables_path() + ": cannot read the paper's reference tables: " + e.what());
    }
  }();
  YAML::Node n = root;
  for (const auto& k : keys) {
    if (!n.IsMap() || !n[k]) return "";
    YAML::Node next = n[k];
    n.reset(next);
  }
  return n.IsScalar() ? n.Scalar() : "";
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
