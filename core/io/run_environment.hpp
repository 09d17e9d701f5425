#pragma once
// Facts about the run recorded in provenance: the UTC time and the host.
#include <string>

namespace raisc {

/// UTC time as ISO 8601, e.g. 2026-12-13T18:30:00Z.
std::string utc_now();
/// This machine's host name.
std::string host_name();
/// The running executable's identity: FNV-1a 64 of its bytes
/// (/proc/self/exe), computed once. Two builds that differ in any byte have
/// different identities; a journal written by one is not resumed by the other.
const std::string& binary_identity();

}  // namespace raisc
