#pragma once
// Strict YAML configuration: files, `--set path=value` overrides and the
// resolved-configuration dump, all through ScenarioConfig::registry().
//
// Every error is a ConfigError whose message starts with where the value
// came from (file:line:column, 1-based, or "--set"), then the dotted path
// and the rule broken, and for an unknown key the nearest valid key.
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/config/config_error.hpp"
#include "core/scenario/scenario_config.hpp"

namespace raisc {

/// Where each value was last set, by dotted path (for error messages and
/// provenance).
struct ConfigSources {
  std::map<std::string, SourceMark> marks;
  /// A fitted actuator file's top-level `weak:` list (raisc fit-actuator):
  /// the actuator parameters its record did not determine, with where the
  /// list was read. Provenance of the file, not a setting: front ends print it.
  std::vector<std::string> weak_actuator_parameters;
  SourceMark weak_mark;
  /// "file:line:col: " for the path a validation message starts with, or "".
  std::string locate(const std::string& message) const;
};

/// Applies a parsed YAML mapping (the top level of a config file). A
/// top-level `weak:` (a list of alpha, C_tp, Cd_w) is read into
/// ConfigSources::weak_actuator_parameters.
/// `controller.type` is applied first so the design's keys are known.
void apply_yaml(const YAML::Node& root, const std::string& file, ScenarioConfig& cfg,
                ConfigSources& src);

/// Loads a YAML file (throws ConfigError for a missing file or bad YAML).
void load_yaml_file(const std::string& file, ScenarioConfig& cfg, ConfigSources& src);

/// Applies "dotted.path=value" (the value is parsed as YAML: numbers, text,
/// lists). `origin` names the source in errors, e.g. "--set".
void apply_assignment(const std::string& assignment, ScenarioConfig& cfg, ConfigSources& src,
                      const std::string& origin = "--set");

/// The keys that decide which other keys exist (controller.type: the
/// design's keys; vehicle.layout: the vehicle's): a file or a stage's set
/// applies them before the rest.
const std::vector<std::string>& keys_applied_first();
/// Whether `path` is one of keys_applied_first().
bool applied_first(const std::string& path);

/// Sets one dotted path from a YAML value.
void apply_value(const std::string& path, const YAML::Node& value, const SourceMark& where,
                 ScenarioConfig& cfg, ConfigSources& src);

/// Runs ScenarioConfig::validate() and throws the first violation with the
/// location of the offending value.
void check_valid(const ScenarioConfig& cfg, const ConfigSources& src);

/// The fully resolved configuration as YAML (every key, current values).
YAML::Node resolved_yaml(ScenarioConfig& cfg);

}  // namespace raisc
