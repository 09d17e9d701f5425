#pragma once
// Facts about the run recorded in provenance: the UTC time, the host, the
// executable's identity and the C library's math functions'.
#include <string>

namespace raisc {

/// UTC time as ISO 8601, e.g. 2026-12-13T18:30:00Z.
std::string utc_now();
/// This machine's host name.
std::string host_name();
/// The identity of the file raisc's code runs from (the raisc executable,
/// or the Python package's module inside an interpreter), computed once:
/// its GNU build ID (the linker's SHA-1 of the linked file; the build links
/// with -Wl,--build-id=sha1, core/CMakeLists.txt), or, for a file linked
/// without one, FNV-1a 64 of the executable's bytes (/proc/self/exe).
/// Two builds that differ in any byte have different identities; a journal
/// written by one is not resumed by the other.
const std::string& binary_identity();
/// The C library's math functions on this machine, computed once: its name
/// and version and FNV-1a 64 of the bits that exp, log, pow, sin, cos, tan,
/// atan2 and log10 give on 4096 fixed arguments each, e.g.
/// "glibc-2.36/3f1c...". glibc picks each function's variant for the CPU it
/// runs on (with FMA or without: about 7 results in 10 000 differ in their
/// last bit, docs/hardening.md), and the roads, the sensors' filters and the
/// classifier read those functions, so two machines whose identities differ
/// can give results that differ in their last bits (and, through an
/// optimiser's comparisons, more). Recorded in provenance, part of a study
/// stage's key (so of its journal's header too), and required equal on
/// every MPI rank.
const std::string& math_library_identity();

}  // namespace raisc
