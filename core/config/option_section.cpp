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
  // Accepted or refused on the final values (a rule between two keys must
  // not depend on their order); a refusal is replayed key by key from the
  // values before, so it is reported at the key that broke the rule.
  std::vector<std::pair<const Field*, YAML::Node>> before;
  for (const auto& f : reg.fields())
    if (section[f.path]) before.emplace_back(&f, YAML::Clone(f.get()));
  for (const auto& f : reg.fields()) {
    const YAML::Node v = section[f.path];
    if (!v) continue;
    try {
      f.set(v);
    } catch (const ConfigError& e) {
      yaml_fail(v, file, name + "." + f.path + ": " + e.what());
    }
  }
  if (validate().empty()) return;
  for (const auto& [f, v] : before) f->set(v);
  for (const auto& f : reg.fields()) {
    const YAML::Node v = section[f.path];
    if (!v) continue;
    f.set(v);
    if (auto e = validate(); !e.empty()) yaml_fail(v, file, name + "." + f.path + ": " + e);
  }
  yaml_fail(section, file, name + ": " + validate());
}

}  // namespace raisc
