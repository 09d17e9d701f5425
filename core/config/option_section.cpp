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
  std::vector<GivenValue> given;
  for (const auto& f : reg.fields())
    if (const YAML::Node v = section[f.path]) given.push_back({&f, v});
  set_then_validate(given, validate, [&](std::size_t i, const std::string& message) {
    if (i == given.size()) yaml_fail(section, file, name + ": " + message);
    yaml_fail(given[i].value, file, name + "." + given[i].field->path + ": " + message);
  });
}

void set_then_validate(const std::vector<GivenValue>& given, const std::function<std::string()>& validate,
                       const std::function<void(std::size_t, const std::string&)>& fail) {
  std::vector<YAML::Node> before;
  for (const auto& g : given) before.push_back(YAML::Clone(g.field->get()));
  for (std::size_t i = 0; i < given.size(); ++i) {
    try {
      given[i].field->set(given[i].value);
    } catch (const ConfigError& e) {
      fail(i, e.what());
    }
  }
  if (validate().empty()) return;
  for (std::size_t i = 0; i < given.size(); ++i) given[i].field->set(before[i]);
  for (std::size_t i = 0; i < given.size(); ++i) {
    given[i].field->set(given[i].value);
    if (auto e = validate(); !e.empty()) fail(i, e);
  }
  fail(given.size(), validate());
}

}  // namespace raisc
