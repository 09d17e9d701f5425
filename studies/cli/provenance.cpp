#include "studies/cli/provenance.hpp"

#include "core/config/build_info.hpp"
#include "core/io/run_environment.hpp"
#include "core/parallel/ranks.hpp"

#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>


namespace raisc::cli {

namespace {
std::string& command_storage() {
  static std::string s;
  return s;
}
}  // namespace

void set_command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  command_storage() = s;
}

const std::string& command_line() { return command_storage(); }

YAML::Node provenance_node(int threads) {
  YAML::Node n;
  n["raisc_version"] = raisc_version();
  n["git_commit"] = raisc_git_commit();
  n["command"] = command_line();
  n["time_utc"] = utc_now();
  n["host"] = host_name();
  n["math_library"] = math_library_identity();
  n["threads"] = threads;
  n["mpi_ranks"] = Ranks::world().size();
  return n;
}

void commit_with_provenance(AtomicFileSet& files, int threads, const nlohmann::ordered_json& extra) {
  for (const auto& path : files.targets()) {
    nlohmann::ordered_json j;
    for (const auto& kv : provenance_node(threads)) j[kv.first.Scalar()] = kv.second.Scalar();  // one list of fields
    j["threads"] = threads;
    j["binary"] = binary_identity();
    j["file"] = std::filesystem::path(path).filename().string();
    for (const auto& [k, v] : extra.items()) j[k] = v;
    files.add(path + ".json", j.dump(2) + "\n");
  }
  files.commit();
}

void write_table(const std::string& path, const std::string& text, int threads) {
  if (path == "-") {
    std::cout << text;
    return;
  }
  AtomicFileSet files;
  files.add(path, text);
  commit_with_provenance(files, threads);
}

}  // namespace raisc::cli
