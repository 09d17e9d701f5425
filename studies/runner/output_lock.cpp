#include "studies/runner/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/config/config_error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/input_file.hpp"

namespace raisc {

OutputLock::OutputLock(const std::string& dir) {
  const std::string path = dir + "/.lock";
  // A link or a FIFO there is a refused input (ConfigError, exit 2); a
  // directory that cannot be written is a failed write (exit 1, as for
  // every output).
  try {
    fd_ = open_own_file(path, O_RDWR | O_CREAT);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string(e.what()) + " (the output lock)");
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) + " (the output lock: the output directory is not writable)");
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char buf[32] = {0};
    const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
    ::close(fd_);
    fd_ = -1;
    std::string holder = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string("?");
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    if (err == EWOULDBLOCK)
      throw ConfigError(dir + ": another raisc run (pid " + holder +
                        ") is writing this output directory; wait for it to finish or choose another --out");
    throw ConfigError(path + ": cannot lock the output directory: " + std::string(std::strerror(err)));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size()))
    throw ConfigError(path + ": cannot write the output lock: " + last_os_error());
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace raisc
