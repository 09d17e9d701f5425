#pragma once
// Scratch directories for tests: one per test process and name under the
// system temp dir, removed when the process exits.
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <system_error>
#include <unistd.h>

namespace raisc::test {

/// The scratch directories this process made, removed when it exits (its
/// test passed or failed), so a test run leaves nothing in the temp dir;
/// RAISC_KEEP_TEST_DIRS=1 keeps them for a look.
class ScratchDirs {
 public:
  static ScratchDirs& get() {
    static ScratchDirs dirs;
    return dirs;
  }
  void add(const std::filesystem::path& d) {
    const std::lock_guard<std::mutex> lock(m_);
    dirs_.insert(d);
  }
  ScratchDirs(const ScratchDirs&) = delete;
  ScratchDirs& operator=(const ScratchDirs&) = delete;
  ~ScratchDirs() {
    // (a forked child that exits normally must not take its parent's)
    if (std::getenv("RAISC_KEEP_TEST_DIRS") || ::getpid() != owner_) return;
    std::error_code ec;  // (nothing to throw from here)
    for (const auto& d : dirs_) std::filesystem::remove_all(d, ec);
  }

 private:
  ScratchDirs() = default;
  pid_t owner_ = ::getpid();
  std::mutex m_;
  std::set<std::filesystem::path> dirs_;
};

/// A directory of this process's own under the system temp dir (CTest
/// runs test cases as parallel processes: no two share one), removed at exit.
inline std::filesystem::path scratch(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("raisc_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  ScratchDirs::get().add(d);
  return d;
}

}  // namespace raisc::test
