#pragma once
// Running the raisc binary from a test as a user would: exit code and the
// combined output, in a scratch directory of this test process (scratch_dir.hpp).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/support/scratch_dir.hpp"

namespace raisc::test {

inline std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void put(const std::string& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

struct CliRun {
  int code;         ///< exit code, -1 for a signal (a crash)
  std::string out;  ///< stdout and stderr
};

/// Runs `raisc ARGS` in `cwd` (the shell's `cd`), output captured. A
/// command that runs longer than RAISC_TEST_TIMEOUT seconds (default 300)
/// is killed and reported as exit 124: unbounded work fails the test
/// instead of hanging the suite.
inline CliRun raisc_cli(const std::string& args, const std::string& cwd = ".") {
  static int counter = 0;
  const std::string out = (scratch("cli_out") / ("o" + std::to_string(counter++) + ".txt")).string();
  const char* limit = std::getenv("RAISC_TEST_TIMEOUT");
  const std::string cmd = "cd '" + cwd + "' && timeout " + std::string(limit ? limit : "300") + " " +
                          std::string(RAISC_BINARY) + " " + args + " > '" + out + "' 2>&1";
  const int st = std::system(cmd.c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(out)};
}

}  // namespace raisc::test
