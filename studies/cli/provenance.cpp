#include "studies/cli/provenance.hpp"

#include "core/config/build_info.hpp"

#include <ctime>
#include <unistd.h>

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

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

YAML::Node provenance_node(int threads) {
  YAML::Node n;
  n["raisc_version"] = raisc_version();
  n["git_commit"] = raisc_git_commit();
  n["command"] = command_line();
  n["time_utc"] = utc_now();
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  n["host"] = std::string(host);
  n["threads"] = threads;
  return n;
}

}  // namespace raisc::cli
