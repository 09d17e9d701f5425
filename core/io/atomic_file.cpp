#include "core/io/atomic_file.hpp"

#include "core/config/config_error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <ext/stdio_filebuf.h>
#include <fcntl.h>
#include <regex>
#include <sys/stat.h>
#include <unistd.h>

namespace raisc {
namespace {

namespace fs = std::filesystem;

/// The process's file-creation mask, read once (umask() sets it as it reads).
mode_t creation_mask() {
  static const mode_t m = [] {
    const mode_t old = ::umask(022);
    ::umask(old);
    return old;
  }();
  return m;
}

/// A new temporary beside `path`, `path.tmp.XXXXXX` with a random suffix,
/// created exclusively (mkstemp: O_CREAT | O_EXCL, so no existing file or
/// symbolic link is opened through), with a regular file's permissions.
/// Returns its descriptor and fills `tmp`.
int create_temporary(const std::string& path, std::string& tmp) {
  std::string name = path + ".tmp.XXXXXX";
  const int fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
  ::fchmod(fd, 0666 & ~creation_mask());
  tmp = name;
  return fd;
}

void make_parent(const std::string& path) {
  if (path.empty()) throw ConfigError("an output path is empty: give a file name");
  // A device or a FIFO given as an output would be replaced by the rename
  // (as root, /dev/null became a regular file): refused, nothing written.
  std::error_code sec;
  const fs::file_status st = fs::status(path, sec);
  if (!sec && fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st))
    throw ConfigError(path + ": is a " + (fs::is_character_file(st) ? std::string("character device") :
                                          fs::is_fifo(st) ? std::string("FIFO") : fs::is_block_file(st) ? std::string("block device") :
                                          std::string("special file")) +
                      ", not a regular file: raisc writes its outputs as files, replaced whole (for the standard output "
                      "give -, e.g. --metrics - > " + path + ")");
  const fs::path target(path);
  if (!target.has_parent_path()) return;
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) throw std::runtime_error(path + ": cannot create the directory " + target.parent_path().string() + ": " + ec.message());
}

/// Writes through the temporary's descriptor (which it closes).
void write_temporary(const std::string& path, int fd, const std::function<void(std::ostream&)>& write) {
  __gnu_cxx::stdio_filebuf<char> buf(fd, std::ios::out | std::ios::binary);
  std::ostream out(&buf);
  write(out);
  out.flush();
  if (!out) throw std::runtime_error(path + ": write failed: " + std::strerror(errno));
  if (!buf.close()) throw std::runtime_error(path + ": write failed on close: " + std::strerror(errno));
}

void rename_into_place(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot replace the file: " + ec.message());
}

}  // namespace

bool same_output_file(const std::string& a, const std::string& b) {
  std::error_code ea, eb;
  return fs::weakly_canonical(fs::absolute(a, ea), ea) == fs::weakly_canonical(fs::absolute(b, eb), eb);
}

int open_own_file(const std::string& path, int flags, mode_t mode) {
  const int fd = ::open(path.c_str(), flags | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, mode);
  if (fd < 0) {
    const int err = errno;
    if (err == ELOOP)
      throw ConfigError(path + ": is a symbolic link: raisc writes its own files only, never through a link");
    throw std::runtime_error(path + ": cannot open: " + std::strerror(err));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw ConfigError(path + ": is not a regular file (a FIFO, a device or a directory): raisc keeps its own files there");
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);  // O_NONBLOCK only so that a FIFO cannot block the open
  return fd;
}

std::vector<std::string> remove_leftover_temporaries(const std::string& dir) {
  // write_file_atomically's and AtomicFileSet's names (and the PID-named
  // ones of earlier versions).
  static const std::regex leftover(R"(.+\.tmp\.([A-Za-z0-9]{6}|[0-9]+))");
  std::vector<std::string> removed;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code e2;
    if (!it->is_regular_file(e2) || it->is_symlink(e2)) continue;
    if (!std::regex_match(it->path().filename().string(), leftover)) continue;
    if (fs::remove(it->path(), e2)) removed.push_back(it->path().string());
  }
  return removed;
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  make_parent(path);
  std::string tmp;
  const int fd = create_temporary(path, tmp);
  try {
    write_temporary(path, fd, write);
    rename_into_place(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

AtomicFileSet::~AtomicFileSet() {
  for (const auto& [tmp, path] : staged_) {
    std::error_code ec;
    fs::remove(tmp, ec);
  }
}

std::vector<std::string> AtomicFileSet::targets() const {
  std::vector<std::string> v;
  for (const auto& [tmp, path] : staged_) v.push_back(path);
  return v;
}

void AtomicFileSet::add(const std::string& path, const std::string& content) {
  // Two outputs on one file (--metrics m.csv --trace m.csv, or an output on
  // another's sidecar name): refused before anything is committed.
  for (const auto& [tmp, target] : staged_) {
    if (same_output_file(path, target))
      throw ConfigError(path + ": given for two outputs of one command (also " + target +
                        "; a table's sidecar is TABLE.json): each output needs its own file");
  }
  make_parent(path);
  std::string tmp;
  const int fd = create_temporary(path, tmp);
  staged_.emplace_back(tmp, path);
  write_temporary(path, fd, [&](std::ostream& o) { o << content; });
}

void AtomicFileSet::commit() {
  // A rename fails on a target that is a directory: refused before any
  // file is replaced, so the set stays all or none.
  for (const auto& [tmp, path] : staged_) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw std::runtime_error(path + ": cannot replace the file: it is a directory");
  }
  for (const auto& [tmp, path] : staged_) rename_into_place(tmp, path);
  staged_.clear();
}

}  // namespace raisc
