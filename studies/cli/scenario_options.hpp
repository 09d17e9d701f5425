#pragma once
// Options shared by every command that configures a closed-loop scenario:
// --config, --set and the shortcuts --road, --speed, --duration, --seed,
// --controller, --gains. They are applied in this order (later wins):
// defaults, the config file, --controller, --gains, the road/time
// shortcuts, then each --set in order.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/scenario/yaml_config.hpp"

namespace raisc::cli {

struct ScenarioOptions {
  std::string config_file;
  std::vector<std::string> sets;
  std::string road;
  std::optional<double> speed_kmh;
  std::optional<double> duration;
  /// As given: the registry's seed rule reads it (the same words as a file's
  /// simulation.seed; CLI11's own unsigned parse turned -1 into 2^64 - 1).
  std::optional<std::string> seed;
  std::string controller;
  std::string gains;  ///< controller database FILE or FILE:SET

  /// Which shortcuts a command takes (--config and --set always): a
  /// command offers only the flags it uses, so none is silently ignored.
  enum Shortcut : unsigned { kRoad = 1, kSpeed = 2, kDuration = 4, kSeed = 8, kController = 16, kGains = 32, kAll = 63 };
  void add_to(CLI::App& cmd, unsigned shortcuts = kAll);
  /// Builds and validates the configuration; throws ConfigError.
  ScenarioConfig resolve(ConfigSources& src) const;
};

}  // namespace raisc::cli
