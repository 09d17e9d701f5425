#pragma once
// A workflow's options section (a study stage's `tune:`, `fit:`,
// `classifier:`, `tables:`; the same keys as the subcommand's flags) read
// through the FieldRegistry its options struct fills: unknown keys, wrong
// types and broken rules are errors at the key's file:line:column.
#include <functional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/config/field_registry.hpp"

namespace raisc {

/// Sets every key of the mapping `section` (keys relative to `name`, e.g.
/// "swarm" of "tune") through `reg`, then runs `validate` after each one:
/// the first rule broken is reported at the key just set, as
/// "file:line:column: name.key: rule". Throws ConfigError.
void read_option_section(const YAML::Node& section, const std::string& file, const std::string& name,
                         const FieldRegistry& reg, const std::function<std::string()>& validate);

}  // namespace raisc
