#pragma once
// One `raisc run` per output directory: DIR/.lock is held with flock(2) for
// the whole run, so a second run on the same directory stops at once with
// a message naming the first one's process, instead of interleaving
// journals and tables. The lock goes with the process (also on a kill).
#include <string>

namespace raisc {

class OutputLock {
 public:
  /// Takes the lock or throws ConfigError naming the directory and the
  /// holder's pid.
  explicit OutputLock(const std::string& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace raisc
