#include "studies/runner/stage_journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/config/config_error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/content_hash.hpp"
#include "core/io/input_file.hpp"
#include "core/io/run_environment.hpp"

namespace raisc {
namespace {

void write_all(int fd, const std::string& text, const std::string& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(path + ": journal write failed: " + last_os_error());
    done += static_cast<std::size_t>(n);
  }
}

bool parse_size(std::string_view s, std::size_t& v) {
  if (s.empty() || s.size() > 19) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

std::string StageJournal::row(std::size_t index, const std::string& payload) {
  return std::to_string(index) + '\t' + std::to_string(payload.size()) + '\t' + content_hash(payload) + '\t' + payload +
         '\n';
}

StageJournal::StageJournal(std::string path, const std::string& stage, const std::string& key, bool resume,
                           std::size_t case_count)
    : path_(std::move(path)),
      header_("raisc-journal 2 stage=" + stage + " key=" + key + " binary=" + binary_identity() + "\n") {
  namespace fs = std::filesystem;
  fs::create_directories(fs::path(path_).parent_path());
  std::size_t keep = 0;  // bytes of the file that stay
  // A journal that is a FIFO, a device or a link is refused before it is
  // read or opened (a FIFO would block either).
  {
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(path_, ec);
    if (!ec && fs::exists(st) && !fs::is_regular_file(st))
      throw ConfigError(path_ + ": the stage journal's place holds " +
                        (fs::is_symlink(st) ? std::string("a symbolic link") : std::string("a FIFO, a device or a directory")) +
                        ", not a regular file: remove it");
  }
  if (resume && fs::exists(path_)) {
    std::string text;
    try {
      text = read_input_file(path_, std::size_t(1) << 32);
    } catch (const std::exception& e) {
      notice_ = std::string("journal unreadable (") + e.what() + "), starting the stage afresh";
    }
    if (notice_.empty() && text.compare(0, header_.size(), header_) != 0) {
      notice_ = text.rfind("raisc-journal ", 0) == 0
                    ? "journal written for another version of this stage (changed study, profile, inputs, binary or C math "
                      "library); "
                      "its rows are discarded and the stage starts afresh"
                    : "journal has no valid header; its rows are discarded and the stage starts afresh";
    } else if (notice_.empty()) {
      std::size_t pos = header_.size(), bad = 0;
      keep = pos;
      while (pos < text.size()) {
        const std::size_t nl = text.find('\n', pos);
        if (nl == std::string::npos) {
          bad = text.size() - pos;
          break;
        }
        const std::string_view line(text.data() + pos, nl - pos);
        const auto t1 = line.find('\t'), t2 = t1 == line.npos ? line.npos : line.find('\t', t1 + 1),
                   t3 = t2 == line.npos ? line.npos : line.find('\t', t2 + 1);
        std::size_t index = 0, length = 0;
        const bool ok = t3 != line.npos && parse_size(line.substr(0, t1), index) &&
                        parse_size(line.substr(t1 + 1, t2 - t1 - 1), length) && index < case_count &&
                        !rows_.count(index) && length == line.size() - t3 - 1 &&
                        line.substr(t2 + 1, t3 - t2 - 1) == content_hash(line.substr(t3 + 1));
        if (!ok) {
          bad = text.size() - pos;
          break;
        }
        rows_[index] = std::string(line.substr(t3 + 1));
        pos = nl + 1;
        keep = pos;
      }
      if (bad > 0)
        notice_ = "journal: dropped a damaged or cut-off tail of " + std::to_string(bad) + " bytes after " +
                  std::to_string(rows_.size()) + " good rows (those cases run again)";
    }
  }
  if (keep == 0) {
    rows_.clear();
    fd_ = open_own_file(path_, O_WRONLY | O_CREAT | O_TRUNC);
    write_all(fd_, header_, path_);
  } else {
    fd_ = open_own_file(path_, O_WRONLY);
    if (::ftruncate(fd_, static_cast<off_t>(keep)) != 0 || ::lseek(fd_, 0, SEEK_END) < 0)
      throw std::runtime_error(path_ + ": cannot cut the journal's torn tail: " + last_os_error());
  }
}

StageJournal::~StageJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void StageJournal::append(std::size_t index, const std::string& payload) {
  write_all(fd_, row(index, payload), path_);
}

void StageJournal::remove() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace raisc
