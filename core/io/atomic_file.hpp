#pragma once
// Results are written atomically: into a temporary file beside the target,
// flushed, then renamed over it. A crash or Ctrl-C leaves either the old
// file or the new one, never half of one.
#include <functional>
#include <ostream>
#include <string>

namespace raisc {

/// Calls write(stream) on a temporary file and renames it to `path`.
/// Throws std::runtime_error (naming the path) when the file cannot be
/// written; the temporary is removed on failure.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace raisc
