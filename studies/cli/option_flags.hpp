#pragma once
// A workflow's option keys as flags: one flag per key of the registry its
// options struct fills (cli_flag(): "--" + the key with '-' for '_', or the
// name the key registers), so a study stage's section and the subcommand
// read the same keys with the same rules. Help text shows unit and default.
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include <CLI/CLI.hpp>

#include "core/config/field_registry.hpp"

namespace raisc::cli {

class OptionFlags {
 public:
  /// `reg` binds the options struct (which must outlive the command);
  /// `validate` is that struct's validate().
  static std::shared_ptr<OptionFlags> add(CLI::App& cmd, FieldRegistry reg, std::function<std::string()> validate);
  /// Sets each given flag through its key (a list flag takes A,B,C), then
  /// checks the options' rules. Throws ConfigError "--flag value: rule".
  void apply() const;

 private:
  FieldRegistry reg_;
  std::function<std::string()> validate_;
  std::map<std::string, std::string> given_;  ///< flag -> value text (stable addresses for CLI11)
  std::map<std::string, CLI::Option*> options_;
};

/// A command's output files (flag, path as parsed or at its default),
/// refused before any work when two of them are one file or one is
/// another's sidecar (TABLE.json): ConfigError naming both flags (exit 2).
/// '' (not requested) and '-' (a standard stream) are not files.
void check_outputs_apart(std::initializer_list<std::pair<std::string, std::string>> outputs);

}  // namespace raisc::cli
