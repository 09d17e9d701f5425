#include "core/config/option_section.hpp"

#include "core/config/allowed_keys.hpp"
#include "core/config/config_error.hpp"
#include "core/config/yaml_input.hpp"

namespace raisc {

void read_option_section(const YAML::Node& section, const std::string& file, const std::string& name,
                         const FieldRegistry& reg, const std::function<std::string()>& validate) {
  std::vector<std::string> keys;
  for (const auto& f : reg.fields()) keys.push_back(f.path);
  check_allowed_keys(section, file, name + ".", keys);
  for (const auto& f : reg.fields()) {
    const YAML::Node v = section[f.path];
    if (!v) continue;
    try {
      f.set(v);
    } catch (const ConfigError& e) {
      yaml_fail(v, file, name + "." + f.path + ": " + e.what());
    }
    if (auto e = validate(); !e.empty()) yaml_fail(v, file, name + "." + f.path + ": " + e);
  }
}

}  // namespace raisc
