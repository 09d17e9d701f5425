#pragma once
// Provenance recorded with every result file: tool version and commit, the
// command line, time, machine, thread count.
#include <string>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "core/io/atomic_file.hpp"
#include "core/io/run_environment.hpp"

namespace raisc::cli {

/// Set by main() before any command runs.
void set_command_line(int argc, char** argv);
const std::string& command_line();

/// version, commit, command, time, host, threads.
YAML::Node provenance_node(int threads);

/// Adds FILE.json beside every file of the set (a JSON object: version,
/// commit, binary identity, command line, time, host, threads, the file),
/// then commits them all: every file a command writes has its provenance.
/// `extra`'s fields are added to every sidecar (a run's resolved
/// configuration and seeds).
void commit_with_provenance(AtomicFileSet& files, int threads,
                            const nlohmann::ordered_json& extra = nlohmann::ordered_json::object());

/// One table: to stdout when `path` is "-", else the file with its provenance.
void write_table(const std::string& path, const std::string& text, int threads);

}  // namespace raisc::cli
