#pragma once
// A workflow's options section (a study stage's `tune:`, `fit:`,
// `classifier:`, `tables:`; the same keys as the subcommand's flags) read
// through the FieldRegistry its options struct fills: unknown keys, wrong
// types and broken rules are errors at the key's file:line:column.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/config/field_registry.hpp"

namespace raisc {

/// One given key: its field and the value to set it to.
struct GivenValue {
  const Field* field;
  YAML::Node value;
};

/// Sets every given value, then runs `validate` once on the final values (a
/// rule between two keys must not depend on the order they are given in).
/// `fail(i, message)` must throw: for a value of the wrong type (at the value
/// i), and for a broken rule, which is replayed value by value from the
/// values before so it is reported at the first value i after which it
/// holds (i = given.size() when none does).
void set_then_validate(const std::vector<GivenValue>& given, const std::function<std::string()>& validate,
                       const std::function<void(std::size_t, const std::string&)>& fail);

/// Sets every key of the mapping `section` (keys relative to `name`, e.g.
/// "swarm" of "tune") through `reg`, then runs `validate` after each one:
/// the first rule broken is reported at the key just set, as
/// "file:line:column: name.key: rule". Throws ConfigError.
void read_option_section(const YAML::Node& section, const std::string& file, const std::string& name,
                         const FieldRegistry& reg, const std::function<std::string()>& validate);

}  // namespace raisc
