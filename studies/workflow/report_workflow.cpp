#include "studies/workflow/report_workflow.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/config/config_error.hpp"

extern char** environ;

namespace raisc {

namespace {

// Where this build's Python package is (studies/CMakeLists.txt): the build
// tree's, else the installed one; empty for a build without it.
#ifndef RAISC_PYTHON_EXECUTABLE
#define RAISC_PYTHON_EXECUTABLE ""
#define RAISC_PYTHON_PACKAGE_BUILT ""
#define RAISC_PYTHON_PACKAGE_INSTALLED ""
#endif

std::string package_dir() {
  namespace fs = std::filesystem;
  for (const char* d : {RAISC_PYTHON_PACKAGE_BUILT, RAISC_PYTHON_PACKAGE_INSTALLED}) {
    std::error_code ec;
    if (*d && fs::exists(fs::path(d) / "raisc" / "report.py", ec)) return d;
  }
  return {};
}

}  // namespace

std::string report_unavailable() {
  if (!*RAISC_PYTHON_EXECUTABLE)
    return "this raisc was built without the Python package (pybind11-dev, python3-dev: scripts/setup.sh installs "
           "them; then reconfigure), which makes the reports";
  if (package_dir().empty())
    return std::string("the Python package is not at ") + RAISC_PYTHON_PACKAGE_BUILT + " or " + RAISC_PYTHON_PACKAGE_INSTALLED +
           " (build the target _raisc, or cmake --install)";
  return {};
}

int run_report(const std::string& dir, const std::string& out) {
  if (auto why = report_unavailable(); !why.empty()) throw ConfigError("report: " + why);
  std::string path = "PYTHONPATH=" + package_dir();
  if (const char* old = std::getenv("PYTHONPATH"); old && *old) path += std::string(":") + old;
  std::vector<std::string> env_text = {path, "PYTHONDONTWRITEBYTECODE=1"};
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "PYTHONPATH=", 11) != 0 && std::strncmp(*e, "PYTHONDONTWRITEBYTECODE=", 24) != 0)
      env_text.emplace_back(*e);
  std::vector<char*> envp;
  for (auto& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::vector<std::string> args = {RAISC_PYTHON_EXECUTABLE, "-m", "raisc.report", dir};
  if (!out.empty()) args.insert(args.end(), {"--out", out});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (const int e = posix_spawn(&pid, RAISC_PYTHON_EXECUTABLE, nullptr, nullptr, argv.data(), envp.data()); e != 0)
    throw std::runtime_error(std::string("report: cannot start ") + RAISC_PYTHON_EXECUTABLE + ": " + std::strerror(e));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("report: waiting for the report: ") + std::strerror(errno));
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 1;  // killed by a signal
}

}  // namespace raisc
