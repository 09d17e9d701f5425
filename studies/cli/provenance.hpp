#pragma once
// Provenance recorded with every result file: tool version and commit, the
// command line, time, machine, thread count.
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/io/run_environment.hpp"

namespace raisc::cli {

/// Set by main() before any command runs.
void set_command_line(int argc, char** argv);
const std::string& command_line();

/// version, commit, command, time, host, threads.
YAML::Node provenance_node(int threads);

}  // namespace raisc::cli
