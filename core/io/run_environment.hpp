#pragma once
// Facts about the run recorded in provenance: the UTC time and the host.
#include <string>

namespace raisc {

/// UTC time as ISO 8601, e.g. 2026-12-13T18:30:00Z.
std::string utc_now();
/// This machine's host name.
std::string host_name();
/// The running executable's identity, computed once: its GNU build ID (the
/// linker's SHA-1 of the linked file; the build links with
/// -Wl,--build-id=sha1, core/CMakeLists.txt), or, for an executable linked
/// without one, FNV-1a 64 of its bytes (/proc/self/exe, ~30 ms for the CLI).
/// Two builds that differ in any byte have different identities; a journal
/// written by one is not resumed by the other.
const std::string& binary_identity();

}  // namespace raisc
