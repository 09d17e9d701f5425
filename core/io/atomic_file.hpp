#pragma once
// Results are written atomically: into a temporary file beside the target,
// flushed, then renamed over it. A crash or Ctrl-C leaves either the old
// file or the new one, never half of one. A command that writes several
// files writes them as an AtomicFileSet: all of them or none. A temporary
// is NAME.tmp.XXXXXX, its suffix random and the file created exclusively,
// so a link planted at a predictable name is never written through.
#include <sys/types.h>

#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace raisc {

/// Opens `path` (flags as ::open's) for a file raisc keeps for itself (a
/// stage journal, the output lock): never through a symbolic link, never a
/// FIFO (which would block the open) or a device: ConfigError naming the
/// path. Other failures are std::runtime_error with the errno text.
int open_own_file(const std::string& path, int flags, mode_t mode = 0644);

/// Removes the temporaries a killed run left in `dir` (NAME.tmp.XXXXXX, and
/// NAME.tmp.PID of earlier versions; regular files only), for a caller that
/// holds the directory's output lock. Returns what it removed.
std::vector<std::string> remove_leftover_temporaries(const std::string& dir);

/// Whether two output paths name one file (each made absolute and
/// canonical as far as it exists): the rule of AtomicFileSet::add and of a
/// command's check of its outputs before its work.
bool same_output_file(const std::string& a, const std::string& b);

/// Calls write(stream) on a temporary file and renames it to `path`.
/// Throws std::runtime_error naming the path and the reason (errno text)
/// when the file cannot be written; the temporary is removed on failure.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Several output files committed together: add() renders each into its
/// temporary at once (so a full disk or an unwritable directory shows
/// before anything is replaced); commit() renames them all into place. A
/// set destroyed without commit() removes its temporaries, so a command
/// that fails half-way leaves none of its new files.
class AtomicFileSet {
 public:
  AtomicFileSet() = default;
  ~AtomicFileSet();
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;

  void add(const std::string& path, const std::string& content);
  /// The target paths added so far, in order.
  std::vector<std::string> targets() const;
  void commit();

 private:
  std::vector<std::pair<std::string, std::string>> staged_;  ///< (temporary, target)
};

}  // namespace raisc
