#pragma once
// Provenance recorded with every result file: tool version and commit, the
// command line, time, machine, thread count.
#include <string>

#include <yaml-cpp/yaml.h>

namespace raisc::cli {

/// Set by main() before any command runs.
void set_command_line(int argc, char** argv);
const std::string& command_line();

/// UTC time as ISO 8601, e.g. 2026-12-13T18:30:00Z.
std::string utc_now();

/// version, commit, command, time, host, threads.
YAML::Node provenance_node(int threads);

}  // namespace raisc::cli
