#pragma once
// Results are written atomically: into a temporary file beside the target,
// flushed, then renamed over it. A crash or Ctrl-C leaves either the old
// file or the new one, never half of one. A command that writes several
// files writes them as an AtomicFileSet: all of them or none.
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace raisc {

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
