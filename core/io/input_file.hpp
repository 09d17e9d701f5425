#pragma once
// Reading a file a user named (a configuration, a study, a model, a CSV):
// the checks every loader needs, in one place, before any parsing.
//
// Errors are ConfigError naming the path and the reason (the errno text for
// a file that cannot be opened, "is a directory", or the size limit of
// core/config/work_limits.hpp with the size found), so that no loader can
// be handed a directory, a device or a file too large to hold in memory.
#include <cstddef>
#include <string>

namespace raisc {

/// The whole file as bytes. Throws ConfigError when the path does not name
/// a readable regular file or the file is larger than `max_bytes`.
std::string read_input_file(const std::string& path, std::size_t max_bytes);

/// Bytes that stand in for a file in read_input_file (the MPI ranks other
/// than the root get an earlier stage's outputs this way, so that they never
/// open the output directory; docs/scaling.md). Thread-safe.
void set_input_overlay(const std::string& path, std::string bytes);
void clear_input_overlay();

/// The reason of the last failed system call (strerror(errno)), for messages.
std::string last_os_error();

}  // namespace raisc
