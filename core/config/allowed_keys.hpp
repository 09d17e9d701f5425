#pragma once
// Strict key checking for YAML mappings whose keys are a fixed list (study
// files, controller databases): an unknown key is a ConfigError at its
// file:line:column, naming the nearest allowed key or listing them all.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace raisc {

/// `where` prefixes the key in the message (e.g. "sweep."). Throws when
/// `map` is not a mapping or holds a key outside `allowed`.
void check_allowed_keys(const YAML::Node& map, const std::string& file, const std::string& where,
                        const std::vector<std::string>& allowed);

}  // namespace raisc
