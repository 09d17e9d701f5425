#include "studies/cli/paper_reference.hpp"

#include <cstdlib>

#include "core/config/config_error.hpp"

namespace raisc::cli {

std::string paper_tables_path() {
  if (const char* env = std::getenv("RAISC_PAPER_TABLES")) return env;
  return RAISC_SOURCE_DIR "/studies/reference/paper_tables.yaml";
}

std::optional<double> paper_value(std::initializer_list<std::string> keys) {
  static const YAML::Node root = [] {
    try {
      return YAML::LoadFile(paper_tables_path());
    } catch (const YAML::Exception& e) {
      throw ConfigError(paper_tables_path() + ": cannot read the paper's reference tables: " + e.what());
    }
  }();
  YAML::Node n = root;
  for (const auto& k : keys) {
    if (!n.IsMap() || !n[k]) return std::nullopt;
    YAML::Node next = n[k];
    n.reset(next);
  }
  if (!n.IsScalar()) return std::nullopt;
  return n.as<double>();
}

}  // namespace raisc::cli
