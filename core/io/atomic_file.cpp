#include "core/io/atomic_file.hpp"

#include "core/config/config_error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace raisc {
namespace {

namespace fs = std::filesystem;

std::string temporary_of(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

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

void write_temporary(const std::string& path, const std::string& tmp, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
  write(out);
  out.flush();
  if (!out) throw std::runtime_error(path + ": write failed: " + std::strerror(errno));
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed on close: " + std::strerror(errno));
}

void rename_into_place(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot replace the file: " + ec.message());
}

}  // namespace

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  make_parent(path);
  const std::string tmp = temporary_of(path);
  try {
    write_temporary(path, tmp, write);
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
  std::error_code ec;
  const fs::path key = fs::weakly_canonical(fs::absolute(path, ec), ec);
  for (const auto& [tmp, target] : staged_) {
    std::error_code e2;
    if (fs::weakly_canonical(fs::absolute(target, e2), e2) == key)
      throw ConfigError(path + ": given for two outputs of one command (also " + target +
                        "; a table's sidecar is TABLE.json): each output needs its own file");
  }
  make_parent(path);
  const std::string tmp = temporary_of(path);
  staged_.emplace_back(tmp, path);
  write_temporary(path, tmp, [&](std::ostream& o) { o << content; });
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
